// Winslow fallback of a block's transfinite grid (src/blocks/winslow_grid.h in 2D,
// winslow_block.h in 3D), in isolation:
// block boundaries built here, the Coons grid and the cell orientation computed here from their
// definitions (not with the engine's code).
#include <algorithm>
#include <cmath>
#include <vector>

#include "blocks/hexing/winslow_block.h"
#include "blocks/hexing/winslow_grid.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

namespace {

// count + 1 points along the polyline p, evenly spaced by arc length.
std::vector<Vec2> resample(const std::vector<Vec2> &p, int count) {
  std::vector<double> s{0.0};
  for (size_t i = 1; i < p.size(); ++i) s.push_back(s.back() + (p[i] - p[i - 1]).norm());
  std::vector<Vec2> out;
  for (int k = 0; k <= count; ++k) {
    const double t = s.back() * k / count;
    size_t i = 0;
    while (i + 2 < p.size() && s[i + 1] < t) ++i;
    const double a = std::clamp((t - s[i]) / (s[i + 1] - s[i]), 0.0, 1.0);
    out.push_back((1 - a) * p[i] + a * p[i + 1]);
  }
  return out;
}

// The Coons patch of four sides: bottom (i, 0) and top (i, m) left to right, left (0, j) and
// right (n, j) bottom to top.
Grid2 coons(const std::vector<Vec2> &bottom, const std::vector<Vec2> &top, const std::vector<Vec2> &left,
            const std::vector<Vec2> &right) {
  Grid2 g;
  g.n = int(bottom.size()) - 1;
  g.m = int(left.size()) - 1;
  g.x.resize(size_t((g.n + 1) * (g.m + 1)));
  for (int j = 0; j <= g.m; ++j)
    for (int i = 0; i <= g.n; ++i) {
      const double u = double(i) / g.n, v = double(j) / g.m;
      g.at(i, j) = (1 - v) * bottom[size_t(i)] + v * top[size_t(i)] + (1 - u) * left[size_t(j)] +
                   u * right[size_t(j)] -
                   ((1 - u) * (1 - v) * bottom[0] + u * (1 - v) * bottom.back() + (1 - u) * v * top[0] +
                    u * v * top.back());
    }
  return g;
}

// Cells whose corner (edge to the next corner x edge to the previous one) is not positive.
int folded_corners(const Grid2 &g) {
  int folded = 0;
  for (int j = 0; j < g.m; ++j)
    for (int i = 0; i < g.n; ++i) {
      const Vec2 c[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
      for (int k = 0; k < 4; ++k) {
        const Vec2 a = c[(k + 1) % 4] - c[k], b = c[(k + 3) % 4] - c[k];
        if (!(a.x() * b.y() - a.y() * b.x() > 0)) ++folded;
      }
    }
  return folded;
}

Grid2 straight_block(const Vec2 &o, const Vec2 &e, const Vec2 &f, int n, int m) {
  std::vector<Vec2> b, t, l, r;
  for (int i = 0; i <= n; ++i) b.push_back(o + e * (double(i) / n)), t.push_back(o + f + e * (double(i) / n));
  for (int j = 0; j <= m; ++j) l.push_back(o + f * (double(j) / m)), r.push_back(o + e + f * (double(j) / m));
  return coons(b, t, l, r);
}

// The unit square with a tooth standing on its bottom side: walls 0.4 apart and 0.4 high under a
// half-round top, a C-shaped (horseshoe) block around it. TFI carries the walls straight up
// into the block, and the cells beside them fold; the Winslow grid bends around the tooth.
Grid2 round_tooth_tfi(int n, int m) {
  std::vector<Vec2> tooth{{0, 0}, {0.3, 0}};
  for (int k = 0; k <= 32; ++k) {
    const double a = M_PI * (1 - k / 32.0);
    tooth.push_back(Vec2(0.5 + 0.2 * std::cos(a), 0.4 + 0.2 * std::sin(a)));
  }
  tooth.push_back({0.7, 0});
  tooth.push_back({1, 0});
  return coons(resample(tooth, n), resample({{0, 1}, {1, 1}}, n), resample({{0, 0}, {0, 1}}, m),
               resample({{1, 0}, {1, 1}}, m));
}

void tfi_folds_beside_a_round_tooth_and_winslow_unfolds_it(void **) {
  const int n = 40, m = 10;
  const Grid2 tfi = round_tooth_tfi(n, m);
  assert_true(folded_corners(tfi) > 0);
  assert_true(grid_min_quality(tfi) <= 0);
  Grid2 g = tfi;
  assert_true(winslow_where_folded(g));
  assert_int_equal(folded_corners(g), 0);
  assert_true(grid_min_quality(g) > 0);
  // The boundary does not move.
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == m) assert_true(g.at(i, j) == tfi.at(i, j));
}

// A square tooth (walls 0.7 high): its two reflex corners are no grid nodes, the chords across
// them cut into the tooth, and the discrete Winslow grid still folds beside them (2 corners
// left of TFI's 26) with a worse minimum: the fallback keeps the TFI grid (the guarded
// smoothing after it may still improve it).
void a_worse_winslow_grid_is_refused(void **) {
  const std::vector<Vec2> tooth = {{0, 0}, {0.35, 0}, {0.35, 0.7}, {0.65, 0.7}, {0.65, 0}, {1, 0}};
  const int n = 24, m = 10;
  const Grid2 tfi = coons(resample(tooth, n), resample({{0, 1}, {1, 1}}, n), resample({{0, 0}, {0, 1}}, m),
                          resample({{1, 0}, {1, 1}}, m));
  assert_true(folded_corners(tfi) > 0);
  Grid2 w = tfi;
  winslow_smooth(w, 20000, 1e-12);
  assert_true(folded_corners(w) < folded_corners(tfi));
  assert_true(grid_min_quality(w) < grid_min_quality(tfi));
  Grid2 g = tfi;
  assert_false(winslow_where_folded(g));
  assert_true(g.x == tfi.x);
}

// A uniform grid solves the Winslow equations already: the iterations leave it unchanged to
// round-off, and the fallback does not run at all.
template <class Grid>
void assert_unchanged(const Grid &uniform) {
  Grid g = uniform;
  winslow_smooth(g, 500, 0.0);
  double moved = 0;
  for (size_t v = 0; v < g.x.size(); ++v) moved = std::max(moved, (g.x[v] - uniform.x[v]).norm());
  assert_true(moved < 1e-12);
  Grid h = uniform;
  assert_false(winslow_where_folded(h));
  assert_true(h.x == uniform.x);
}

// A rectangle and a parallelogram.
void uniform_grids_are_left_unchanged(void **) {
  assert_unchanged(straight_block({0.5, -1}, {2, 0}, {0, 1}, 8, 5));
  assert_unchanged(straight_block({0, 0}, {1.5, 0.2}, {0.4, 1.1}, 7, 9));
}

// Corners of the hexes of g whose three edges (in the Gmsh order's right-handed sense) do not
// span a positive volume.
int folded_hex_corners(const Grid3 &g) {
  static const int kOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  static const int kNext[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                  {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  int folded = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        Vec3 c[8];
        for (int q = 0; q < 8; ++q) c[q] = g.at(i + kOffset[q][0], j + kOffset[q][1], k + kOffset[q][2]);
        for (int q = 0; q < 8; ++q) {
          const Vec3 a = c[kNext[q][0]] - c[q], b = c[kNext[q][1]] - c[q], e = c[kNext[q][2]] - c[q];
          if (!(a.cross(b).dot(e) > 0)) ++folded;
        }
      }
  return folded;
}

// The round tooth's block extruded 0.5 in z: its faces from the 2D Winslow grid, its inner
// nodes from the folded 2D TFI grid. An extruded 2D Winslow grid solves the 3D equations (the
// z derivatives are constant), so 3D Winslow unfolds every hex and lands on the 2D grid in
// every layer.
void winslow_unfolds_an_extruded_block_onto_the_2d_grid(void **) {
  const int n = 40, m = 10, l = 4;
  const Grid2 tfi = round_tooth_tfi(n, m);
  Grid2 flat = tfi;
  assert_true(winslow_where_folded(flat));
  Grid3 g;
  g.n = {{n, m, l}};
  g.x.resize(size_t((n + 1) * (m + 1) * (l + 1)));
  auto lifted = [&](const Grid2 &s, int i, int j, int k) { return Vec3(s.at(i, j).x(), s.at(i, j).y(), 0.5 * k / l); };
  for (int k = 0; k <= l; ++k)
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool face = k == 0 || k == l || i == 0 || j == 0 || i == n || j == m;
        g.at(i, j, k) = lifted(face ? flat : tfi, i, j, k);
      }
  assert_true(folded_hex_corners(g) > 0);
  assert_true(winslow_where_folded(g));
  assert_int_equal(folded_hex_corners(g), 0);
  double off = 0;
  for (int k = 0; k <= l; ++k)
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= n; ++i) off = std::max(off, (g.at(i, j, k) - lifted(flat, i, j, k)).norm());
  assert_true(off < 1e-6);
}

// A uniform parallelepiped grid.
void uniform_blocks_are_left_unchanged(void **) {
  Grid3 p;
  p.n = {{5, 4, 6}};
  p.x.resize(size_t(6 * 5 * 7));
  for (int k = 0; k <= 6; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 5; ++i) p.at(i, j, k) = Vec3(0.3 * i + 0.05 * j, 0.25 * j + 0.02 * k, 0.2 * k + 0.03 * i);
  assert_unchanged(p);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(tfi_folds_beside_a_round_tooth_and_winslow_unfolds_it),
      cmocka_unit_test(a_worse_winslow_grid_is_refused),
      cmocka_unit_test(uniform_grids_are_left_unchanged),
      cmocka_unit_test(winslow_unfolds_an_extruded_block_onto_the_2d_grid),
      cmocka_unit_test(uniform_blocks_are_left_unchanged),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
