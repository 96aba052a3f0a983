// Stepped straight extrusions (stepped_extrusion.h): the overlay's 2D blocks
// (stepped_overlay.h) quad-meshed once, one block per 2D block and slab whose section holds it
// (stepped_structure.h), meshed by the shared hex mesher (hexing/mesh_block_structure.h) with
// the quad mesh extruded slab by slab; the nodes on the step levels are shared by the slabs on
// both sides. Anything else throws Status::NotImplemented saying why.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_stepped_blocks(const TetMesh &mesh, const Params &params, double hex_size,
                                    const Progress &progress);

}  // namespace hb
