// Stepped straight extrusions (stepped_extrusion.h): the overlay's 2D blocks
// (stepped_overlay.h) quad-meshed once and extruded slab by slab, each quad through the slabs
// whose section holds it; the nodes on the step levels are shared by the slabs on both sides.
// One block per 2D block and slab. Anything else throws Status::NotImplemented saying why.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_stepped_blocks(const TetMesh &mesh, const Params &params, double hex_size,
                                    const Progress &progress);

}  // namespace hb
