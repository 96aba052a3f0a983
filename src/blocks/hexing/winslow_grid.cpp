#include "blocks/hexing/winslow_grid.h"

#include <algorithm>
#include <cmath>

namespace hb {

double grid_min_quality(const Grid2 &g) {
  double worst = 1.0;
  for (int j = 0; j < g.m; ++j)
    for (int i = 0; i < g.n; ++i) {
      const Vec2 c[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
      for (int k = 0; k < 4; ++k) {
        const Vec2 a = c[(k + 1) % 4] - c[k], b = c[(k + 3) % 4] - c[k];
        const double la = a.norm(), lb = b.norm();
        if (!(la > 0 && lb > 0)) return -1.0;  // a collapsed edge: as bad as a fold
        worst = std::min(worst, (a.x() * b.y() - a.y() * b.x()) / (la * lb));
      }
    }
  return worst;
}

int winslow_smooth(Grid2 &g, int max_iterations, double tol) {
  if (g.n < 2 || g.m < 2) return 0;  // no inner node
  const double size = bounding_diagonal(g.x);
  int it = 0;
  while (it < max_iterations) {
    ++it;
    double largest = 0;
    for (int j = 1; j < g.m; ++j)
      for (int i = 1; i < g.n; ++i) {
        const Vec2 xi = 0.5 * (g.at(i + 1, j) - g.at(i - 1, j));
        const Vec2 eta = 0.5 * (g.at(i, j + 1) - g.at(i, j - 1));
        const double alpha = eta.squaredNorm(), beta = xi.dot(eta), gamma = xi.squaredNorm();
        const double w = 2.0 * (alpha + gamma);
        if (!(w > 0)) continue;  // all four neighbours on one point: nothing to weigh
        const Vec2 cross = g.at(i + 1, j + 1) - g.at(i + 1, j - 1) - g.at(i - 1, j + 1) + g.at(i - 1, j - 1);
        const Vec2 p = (alpha * (g.at(i + 1, j) + g.at(i - 1, j)) + gamma * (g.at(i, j + 1) + g.at(i, j - 1)) -
                        0.5 * beta * cross) /
                       w;
        largest = std::max(largest, (p - g.at(i, j)).norm());
        g.at(i, j) = p;
      }
    if (largest <= tol * size) break;
  }
  return it;
}

bool winslow_where_folded(Grid2 &g) {
  // Gauss-Seidel needs of the order of (n + m)^2 sweeps to carry the boundary across the grid;
  // the cap keeps a degenerate boundary (no converged solution) from running long.
  return winslow_if_better(g, std::clamp(4 * (g.n + g.m) * (g.n + g.m), 200, 20000));
}

}  // namespace hb
