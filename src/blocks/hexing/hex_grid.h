// Step 4a: the conforming structured grid of the blocks in parameter space. Each slab between
// two consecutive planes of an axis gets one interval count, max(1, round(length / hex size)),
// shared by every block it crosses: neighbouring blocks then see the same grid on their common
// face, so the union is a conforming hex mesh.
#pragma once
#include "blocks/hexing/block_grid.h"
#include "blocks/block_mesh.h"

namespace hb {

// Fills out.node_param, out.node_class, out.hexes (Gmsh order, positive for a right-handed
// parameter space), out.hex_block, out.num_blocks, the block face counts, out.num_planes. out.nodes is left empty.
void build_hex_grid(const BlockGrid &grid, double hex_size, BlockMeshResult &out);

}  // namespace hb
