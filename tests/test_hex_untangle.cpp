// Untangling (src/blocks/hex_untangle.h), in isolation: structured hex grids of a cube built
// here, nodes displaced by hand, the scaled Jacobian recomputed here from its definition
// (Verdict: the smallest determinant of the three unit edge vectors at a corner).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "blocks/hexing/hex_untangle.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

namespace {

// Independent of the engine: corner c's +u, +v, +w neighbours in Gmsh order.
double scaled_jacobian(const std::array<Vec3, 8> &x) {
  static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double worst = 1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec3 a = (x[nb[c][0]] - x[c]).normalized(), b = (x[nb[c][1]] - x[c]).normalized(),
               d = (x[nb[c][2]] - x[c]).normalized();
    worst = std::min(worst, a.dot(b.cross(d)));
  }
  return worst;
}

struct Quality {
  double min = 1e300;
  int inverted = 0;
};

Quality quality(const BlockMeshResult &m) {
  Quality q;
  for (const auto &h : m.hexes) {
    std::array<Vec3, 8> x;
    for (int c = 0; c < 8; ++c) x[size_t(c)] = m.nodes[size_t(h[size_t(c)])];
    const double s = scaled_jacobian(x);
    q.min = std::min(q.min, s);
    q.inverted += s <= 0;
  }
  return q;
}

// n x n x n unit hexes of the cube [0, n]^3; nodes inside the cube are BlockInterior, the
// others on the boundary (Surface, Curve, Corner by how many coordinates are extreme).
BlockMeshResult cube_grid(int n) {
  BlockMeshResult m;
  auto id = [&](int i, int j, int k) { return Index(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        m.nodes.emplace_back(i, j, k);
        const int ext = (i == 0 || i == n) + (j == 0 || j == n) + (k == 0 || k == n);
        m.node_class.push_back(ext == 0   ? HexNodeClass::BlockInterior
                               : ext == 1 ? HexNodeClass::Surface
                               : ext == 2 ? HexNodeClass::Curve
                                          : HexNodeClass::Corner);
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        m.hex_block.push_back(0);
      }
  m.node_param = m.nodes;
  return m;
}

bool boundary_unchanged(const BlockMeshResult &a, const BlockMeshResult &b) {
  for (size_t v = 0; v < a.nodes.size(); ++v)
    if (a.node_class[v] != HexNodeClass::BlockInterior && a.nodes[v] != b.nodes[v]) return false;
  return true;
}

}  // namespace

// One inner node pushed past its neighbour: 8 hexes around it, some inverted. Moving it (and
// only inner nodes) turns them right side up; the boundary stays bit for bit.
static void one_node_pushed_through_is_untangled(void **) {
  BlockMeshResult m = cube_grid(4);
  const Index v = Index(2 + 5 * (2 + 5 * 2));  // the centre node (2, 2, 2)
  m.nodes[size_t(v)] += Vec3(1.3, 0.4, 0.0);
  const BlockMeshResult before = m;
  const Quality q0 = quality(m);
  assert_true(q0.inverted > 0);
  const UntangleReport r = untangle_hex_mesh(m);
  const Quality q1 = quality(m);
  print_message("pushed node: %d inverted (SJ min %.3f) -> %d (SJ min %.3f), %d nodes moved\n", q0.inverted, q0.min,
                q1.inverted, q1.min, r.nodes_moved);
  assert_int_equal(r.inverted_before, q0.inverted);
  assert_int_equal(r.inverted_after, 0);
  assert_int_equal(q1.inverted, 0);
  assert_true(q1.min > 0.2);
  assert_true(boundary_unchanged(before, m));
}

// A cluster of inner nodes scrambled (a fixed pseudo-random sequence: the same every run).
static void scrambled_cluster_is_untangled(void **) {
  BlockMeshResult m = cube_grid(6);
  uint32_t seed = 12345;
  auto rnd = [&]() {
    seed = seed * 1664525u + 1013904223u;
    return double(seed >> 8) / double(1u << 24) * 2.0 - 1.0;  // [-1, 1)
  };
  for (int k = 2; k <= 4; ++k)
    for (int j = 2; j <= 4; ++j)
      for (int i = 2; i <= 4; ++i) m.nodes[size_t(i + 7 * (j + 7 * k))] += 0.7 * Vec3(rnd(), rnd(), rnd());
  const BlockMeshResult before = m;
  const Quality q0 = quality(m);
  assert_true(q0.inverted > 0);
  BlockMeshResult again = m;
  const UntangleReport r = untangle_hex_mesh(m);
  const Quality q1 = quality(m);
  print_message("scrambled cluster: %d inverted (SJ min %.3f) -> %d (SJ min %.3f), %d nodes moved\n", q0.inverted,
                q0.min, q1.inverted, q1.min, r.nodes_moved);
  assert_int_equal(q1.inverted, 0);
  assert_true(q1.min > q0.min);
  assert_true(boundary_unchanged(before, m));
  // Deterministic: the same input gives the same nodes, bit for bit.
  untangle_hex_mesh(again);
  for (size_t v = 0; v < m.nodes.size(); ++v) assert_true(m.nodes[v] == again.nodes[v]);
}

// A valid mesh, however skewed, is not touched.
static void valid_mesh_is_not_touched(void **) {
  BlockMeshResult m = cube_grid(3);
  for (Vec3 &p : m.nodes) p += Vec3(0.3 * p.z(), 0.1 * p.x() * p.x(), 0.0);  // sheared, curved: still valid
  const BlockMeshResult before = m;
  assert_int_equal(quality(m).inverted, 0);
  const UntangleReport r = untangle_hex_mesh(m);
  assert_int_equal(r.inverted_before, 0);
  assert_int_equal(r.nodes_moved, 0);
  for (size_t v = 0; v < m.nodes.size(); ++v) assert_true(m.nodes[v] == before.nodes[v]);
}

// An inversion only the boundary could undo (a corner of a single hex pushed through the
// opposite face): nothing inside may move, so the hex stays inverted and is reported as such
// (the method then refuses the mesh, HB_ERR_BLOCKS).
static void boundary_inversion_is_left_and_reported(void **) {
  BlockMeshResult m = cube_grid(1);
  m.nodes[0] = Vec3(0.5, 0.5, 1.5);
  const BlockMeshResult before = m;
  const UntangleReport r = untangle_hex_mesh(m);
  assert_int_equal(r.inverted_before, 1);
  assert_int_equal(r.inverted_after, 1);
  assert_int_equal(r.nodes_moved, 0);
  for (size_t v = 0; v < m.nodes.size(); ++v) assert_true(m.nodes[v] == before.nodes[v]);
}

// The minimum never falls: on a grid with both an inverted region and a poor but valid hex
// elsewhere, the global minimum after is at least the one before, and measure_and_untangle
// reports the minimum before.
static void minimum_never_falls(void **) {
  BlockMeshResult m = cube_grid(5);
  m.nodes[size_t(1 + 6 * (1 + 6 * 1))] += Vec3(0.45, 0.45, 0.45);  // poor, valid
  m.nodes[size_t(3 + 6 * (3 + 6 * 3))] += Vec3(-1.2, 0.0, 0.3);    // inverted
  const Quality q0 = quality(m);
  assert_true(q0.inverted > 0);
  const double reported = measure_and_untangle(m);
  const Quality q1 = quality(m);
  print_message("minimum: %.4f -> %.4f (reported before %.4f, result %.4f)\n", q0.min, q1.min, reported,
                m.min_scaled_jacobian);
  assert_true(std::abs(reported - q0.min) < 1e-12);
  assert_true(std::abs(m.min_scaled_jacobian - q1.min) < 1e-12);
  assert_int_equal(q1.inverted, 0);
  assert_true(q1.min >= q0.min);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(one_node_pushed_through_is_untangled),
      cmocka_unit_test(scrambled_cluster_is_untangled),
      cmocka_unit_test(valid_mesh_is_not_touched),
      cmocka_unit_test(boundary_inversion_is_left_and_reported),
      cmocka_unit_test(minimum_never_falls),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
