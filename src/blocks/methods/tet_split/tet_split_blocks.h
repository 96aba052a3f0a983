// The general route's method: the tet split layout (tet_split_structure.h) meshed by the one
// hex mesher of block structures (hexing/mesh_block_structure.h). It never refuses a valid tet
// mesh: its blocks are convex, so the only failures are a hex size that asks for more nodes
// than the machine holds and cancellation.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// hex_size > 0: the hex edge length asked for (the tets' half edges set the finest).
BlockMeshResult mesh_tet_split_blocks(const TetMesh &mesh, double hex_size, const Progress &progress);

}  // namespace hb
