// Stepped extrusions, step 4: the overlay's 2D blocks times the slabs whose section holds them
// as the BlockStructure the shared hex mesher meshes (hexing/mesh_block_structure.h). A corner
// per 2D block corner and level it is used at, a block per 2D block and slab, the 2D blocks'
// curved or multi-segment sides as edge paths at their levels, with the interval counts of the
// cap's quad mesh (sweep_quads.h: opposite sides, the outline as fine as the tets, its turning);
// the vertical edges are straight, their counts the slab's layers. The boundary is named from
// where the blocks end (hexing/structure_boundary.h).
#pragma once
#include "blocks/methods/stepped/stepped_extrusion.h"
#include "blocks/methods/stepped/stepped_overlay.h"
#include "blocks/planar/sweep_quads.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// hex_size: the slabs' layers are their heights over it; tol: the distance within which a
// corner is a CAD corner. The structure has a placement map (BlockStructure::placement): the
// quad mesh extruded, so that the counts are the quad mesh's and the layers'.
BlockStructure stepped_structure(const TetMesh &mesh, const SteppedExtrusion &ex, const SteppedLayout &lay,
                                 const CapQuadMesh &quads, double hex_size, double tol);

}  // namespace hb
