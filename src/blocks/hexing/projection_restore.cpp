#include "blocks/hexing/projection_restore.h"

#include <array>

#include "blocks/hexing/hex_quality.h"

namespace hb {

int restore_folding_projections(const std::vector<Vec3> &unprojected, BlockMeshResult &out) {
  int restored = 0;
  for (int round = 0; round < 3; ++round) {
    int changed = 0;
    for (const auto &h : out.hexes) {
      std::array<Vec3, 8> x;
      for (int c = 0; c < 8; ++c) x[size_t(c)] = out.nodes[size_t(h[size_t(c)])];
      if (hex_scaled_jacobian(x) > 0) continue;
      for (Index v : h)
        if (out.nodes[size_t(v)] != unprojected[size_t(v)]) {
          out.nodes[size_t(v)] = unprojected[size_t(v)];
          ++changed;
        }
    }
    restored += changed;
    if (changed == 0) break;
  }
  return restored;
}

}  // namespace hb
