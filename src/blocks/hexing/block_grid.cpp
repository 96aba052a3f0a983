#include "blocks/hexing/block_grid.h"

#include <cmath>
#include <string>

#include "core/checked_size.h"
#include "core/error.h"

namespace hb {

BlockGrid build_block_grid(const std::array<std::vector<double>, 3> &planes, const ParamLocator &locator,
                           double param_volume) {
  BlockGrid g;
  g.planes = planes;
  const int n0 = g.slabs(0), n1 = g.slabs(1), n2 = g.slabs(2);
  g.block.assign(checked_size({n0, n1, n2}, sizeof(int32_t), "the block grid's boxes",
                              "the parametrization has too many distinct block planes"),
                 -1);
  double covered = 0;
  for (int l = 0; l < n2; ++l)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const Vec3 lo(planes[0][i], planes[1][j], planes[2][l]);
        const Vec3 hi(planes[0][i + 1], planes[1][j + 1], planes[2][l + 1]);
        const ParamLocation loc = locator.locate(0.5 * (lo + hi));
        // The centre of a grid box is half a slab away from any boundary plane: inside, some
        // tet holds it (up to round-off, as it may sit on an inner tet face); outside, none
        // comes close. The volume check below catches anything in between.
        if (loc.tet < 0 || loc.min_bary < -1e-9) continue;
        g.block[size_t((int64_t(l) * n1 + j) * n0 + i)] = g.num_blocks++;
        covered += (hi - lo).prod();
      }
  // The blocks must fill the parametric image exactly (every boundary face on a grid plane).
  if (!(std::abs(covered - param_volume) <= 1e-6 * param_volume))
    fail(Status::Internal, "mesh_blocks: the blocks cover a parameter volume of " + std::to_string(covered) +
                               " instead of " + std::to_string(param_volume));
  // Face census: each face of a block is shared with the neighbouring box or on the boundary.
  for (int l = 0; l < n2; ++l)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        if (g.block_at(i, j, l) < 0) continue;
        const int nb[6] = {g.block_at(i - 1, j, l), g.block_at(i + 1, j, l), g.block_at(i, j - 1, l),
                           g.block_at(i, j + 1, l), g.block_at(i, j, l - 1), g.block_at(i, j, l + 1)};
        for (int f = 0; f < 6; ++f) {
          if (nb[f] < 0) ++g.num_boundary_faces;
          else if (f % 2 == 1) ++g.num_inner_faces;  // counted once, from the lower block
        }
      }
  return g;
}

}  // namespace hb
