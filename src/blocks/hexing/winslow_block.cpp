#include "blocks/hexing/winslow_block.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/hexing/hex_quality.h"
#include "blocks/structure/hex_topology.h"
#include "blocks/hexing/winslow_grid.h"

namespace hb {

double grid_min_quality(const Grid3 &g) {
  double worst = std::numeric_limits<double>::max();
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        std::array<Vec3, 8> c;
        for (int q = 0; q < 8; ++q) c[size_t(q)] = g.at(i + kHexCorner[q][0], j + kHexCorner[q][1], k + kHexCorner[q][2]);
        worst = std::min(worst, hex_scaled_jacobian(c));
      }
  return worst;
}

int winslow_smooth(Grid3 &g, int max_iterations, double tol) {
  if (g.n[0] < 2 || g.n[1] < 2 || g.n[2] < 2) return 0;  // no inner node
  const double size = bounding_diagonal(g.x);
  int it = 0;
  while (it < max_iterations) {
    ++it;
    double largest = 0;
    for (int k = 1; k < g.n[2]; ++k)
      for (int j = 1; j < g.n[1]; ++j)
        for (int i = 1; i < g.n[0]; ++i) {
          const std::array<int, 3> p{{i, j, k}};
          auto at = [&](int da, int a, int db, int b) {  // the node p + da e_a + db e_b
            std::array<int, 3> q = p;
            q[size_t(a)] += da;
            q[size_t(b)] += db;
            return g.at(q[0], q[1], q[2]);
          };
          Mat3 d;  // columns: x_xi_a by central differences
          for (int a = 0; a < 3; ++a) d.col(a) = 0.5 * (at(1, a, 0, a) - at(-1, a, 0, a));
          const Mat3 metric = d.transpose() * d;
          Mat3 cof;  // the cofactor matrix of the (symmetric) metric: adj(g)
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
              const int a1 = (a + 1) % 3, a2 = (a + 2) % 3, b1 = (b + 1) % 3, b2 = (b + 2) % 3;
              cof(a, b) = metric(a1, b1) * metric(a2, b2) - metric(a1, b2) * metric(a2, b1);
            }
          Vec3 sum = Vec3::Zero();
          double w = 0;
          for (int a = 0; a < 3; ++a) {
            sum += cof(a, a) * (at(1, a, 0, a) + at(-1, a, 0, a));
            w += 2.0 * cof(a, a);
            for (int b = a + 1; b < 3; ++b)
              sum += 0.5 * cof(a, b) * (at(1, a, 1, b) - at(1, a, -1, b) - at(-1, a, 1, b) + at(-1, a, -1, b));
          }
          if (!(w > 0)) continue;  // a degenerate neighbourhood: nothing to weigh
          const Vec3 x = sum / w;
          largest = std::max(largest, (x - g.at(i, j, k)).norm());
          g.at(i, j, k) = x;
        }
    if (largest <= tol * size) break;
  }
  return it;
}

bool winslow_where_folded(Grid3 &g) {
  // As in 2D: of the order of the squared grid diameter in sweeps, capped lower (a sweep costs
  // a layer of nodes more).
  const int span = g.n[0] + g.n[1] + g.n[2];
  return winslow_if_better(g, std::clamp(2 * span * span, 200, 5000));
}

}  // namespace hb
