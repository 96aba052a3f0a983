// Step 3: the block structure. The block planes of the three parameter axes cut the bounding
// box of the parameter domain into a grid of boxes; the boxes inside the domain (their centre
// lies in the image of the tet mesh) are the blocks. Because every boundary surface lies on a
// plane of the grid, the domain is exactly a union of grid boxes: blocks meet face to face,
// with no T-junction, by construction.
#pragma once
#include <array>
#include <vector>

#include "blocks/hexing/param_locator.h"

namespace hb {

struct BlockGrid {
  std::array<std::vector<double>, 3> planes;  // sorted plane values per axis
  std::vector<int32_t> block;                 // per grid box (x fastest): block id, -1 outside
  int num_blocks = 0;
  int num_inner_faces = 0;     // block faces shared by two blocks
  int num_boundary_faces = 0;  // block faces on the domain boundary

  int slabs(int k) const { return int(planes[k].size()) - 1; }
  // Block id of grid box (i, j, l), -1 outside the domain or out of range.
  int32_t block_at(int i, int j, int l) const {
    if (i < 0 || j < 0 || l < 0 || i >= slabs(0) || j >= slabs(1) || l >= slabs(2)) return -1;
    return block[size_t((int64_t(l) * slabs(1) + j) * slabs(0) + i)];
  }
};

// param_volume: total parametric volume of the tets. Throws Error(Internal) when the blocks
// do not cover exactly that volume (the domain would not be a union of grid boxes).
BlockGrid build_block_grid(const std::array<std::vector<double>, 3> &planes, const ParamLocator &locator,
                           double param_volume);

}  // namespace hb
