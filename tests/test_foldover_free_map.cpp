// The foldover-free map (foldover_free_map.h): its analytic gradient against central
// differences, and the untangling of maps folded by hand on structured boxes: a node pushed
// through its neighbours, and every inner node moved at random by up to 0.7 of a cell in each
// coordinate. Inversion is counted here from signed volumes, not by the code under test.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "blocks/methods/polycube/foldover_free_map.h"
#include "mesh/tet_mesh.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

double signed_volume(const std::vector<Vec3> &x, const std::array<Index, 4> &t) {
  return (x[size_t(t[1])] - x[size_t(t[0])]).cross(x[size_t(t[2])] - x[size_t(t[0])]).dot(x[size_t(t[3])] - x[size_t(t[0])]) / 6.0;
}

int inverted(const TetMesh &mesh, const std::vector<Vec3> &uvw) {
  int n = 0;
  for (const auto &t : mesh.tets) n += !(signed_volume(uvw, t) > 0);
  return n;
}

// A deterministic uniform number in [-1, 1] (a 64-bit LCG).
struct Random {
  uint64_t state = 12345;
  double next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53) * 2 - 1;
  }
};

TetMesh box(int n) { return build_tet_mesh(structured_box_mesh(n, n, n, n, n, n), Params(), Progress()); }

std::vector<std::array<char, 3>> boundary_fixed(const TetMesh &mesh) {
  return polycube_free_coordinates(mesh, std::vector<int>(mesh.boundary_tris.size(), -1));
}

}  // namespace

// On a 2^3 box whose nodes are moved at random (some tets inverted), for a large and a small
// eps: every gradient component within 1e-5 (relative to the largest) of central differences.
static void gradient_matches_finite_differences(void **) {
  const TetMesh mesh = box(2);
  Random rng;
  std::vector<Vec3> uvw = mesh.points;
  for (Vec3 &p : uvw) p += 0.4 * Vec3(rng.next(), rng.next(), rng.next());
  assert_true(inverted(mesh, uvw) > 0);
  const FoldoverFreeEnergy energy(mesh, 0.7);
  for (double eps : {0.5, 1e-2}) {
    std::vector<Vec3> grad;
    energy(uvw, eps, &grad);
    double largest = 0, worst = 0;
    for (const Vec3 &g : grad) largest = std::max(largest, g.cwiseAbs().maxCoeff());
    const double h = 1e-6;
    for (size_t v = 0; v < uvw.size(); ++v)
      for (int d = 0; d < 3; ++d) {
        std::vector<Vec3> plus = uvw, minus = uvw;
        plus[v][d] += h;
        minus[v][d] -= h;
        const double fd = (energy(plus, eps, nullptr) - energy(minus, eps, nullptr)) / (2 * h);
        worst = std::max(worst, std::abs(fd - grad[v][d]));
      }
    std::printf("  eps %g: largest gradient component %.3e, worst difference %.3e\n", eps, largest, worst);
    assert_true(largest > 0);
    assert_true(worst < 1e-5 * largest);
  }
}

// The identity map of a box is a minimum (every tet the reference shape): left where it is.
static void identity_stays(void **) {
  const TetMesh mesh = box(3);
  std::vector<Vec3> uvw = mesh.points;
  const FoldoverFreeResult r = untangle_foldover_free(mesh, boundary_fixed(mesh), uvw);
  assert_int_equal(r.inverted_before, 0);
  assert_int_equal(r.inverted_after, 0);
  double moved = 0;
  for (size_t v = 0; v < uvw.size(); ++v) moved = std::max(moved, (uvw[v] - mesh.points[v]).norm());
  std::printf("  identity: moved by at most %.2e in %d rounds\n", moved, r.rounds);
  assert_true(moved < 1e-4);
}

// The centre node of a 4^3 box pushed 1.6 and 1.3 cells through its neighbours, boundary fixed.
static void pushed_node_is_unfolded(void **) {
  const TetMesh mesh = box(4);
  std::vector<Vec3> uvw = mesh.points;
  const Index centre = 2 + 5 * (2 + 5 * 2);
  uvw[size_t(centre)] += Vec3(1.6, 1.3, 0.0);
  const int before = inverted(mesh, uvw);
  const FoldoverFreeResult r = untangle_foldover_free(mesh, boundary_fixed(mesh), uvw);
  const int after = inverted(mesh, uvw);
  std::printf("  pushed node: %d tets inverted before, %d after (reported %d -> %d, min det %.3f -> %.3f) in %d rounds\n",
              before, after, int(r.inverted_before), int(r.inverted_after), r.min_det_before, r.min_det_after, r.rounds);
  assert_true(before > 0);
  assert_int_equal(int(r.inverted_before), before);
  assert_int_equal(after, 0);
  assert_int_equal(int(r.inverted_after), 0);
  for (const auto &t : mesh.boundary_tris)
    for (Index v : t) assert_true(uvw[size_t(v)] == mesh.points[size_t(v)]);
  // The node goes back near the centre: the only fold-free position, up to smoothing.
  assert_true((uvw[size_t(centre)] - Vec3(2, 2, 2)).norm() < 0.5);
}

// Every inner node of a 5^3 box moved at random; then also the boundary nodes within their
// sides (a polycube's chart planes, tri_axis from the normals), which keep their plane.
static void random_perturbation_is_untangled(void **) {
  const TetMesh mesh = box(5);
  std::vector<int> tri_axis(mesh.boundary_tris.size());
  for (size_t b = 0; b < tri_axis.size(); ++b) {
    const auto &t = mesh.boundary_tris[b];
    const Vec3 n = (mesh.points[size_t(t[1])] - mesh.points[size_t(t[0])]).cross(mesh.points[size_t(t[2])] - mesh.points[size_t(t[0])]);
    tri_axis[b] = std::abs(n.x()) > 0 ? 0 : std::abs(n.y()) > 0 ? 1 : 2;
  }
  for (bool slide : {false, true}) {
    const std::vector<std::array<char, 3>> free = slide ? polycube_free_coordinates(mesh, tri_axis) : boundary_fixed(mesh);
    Random rng;
    std::vector<Vec3> uvw = mesh.points;
    for (size_t v = 0; v < uvw.size(); ++v)
      for (int d = 0; d < 3; ++d)
        if (free[v][size_t(d)]) uvw[v][d] += 0.7 * rng.next();
    const int before = inverted(mesh, uvw);
    const FoldoverFreeResult r = untangle_foldover_free(mesh, free, uvw);
    const int after = inverted(mesh, uvw);
    std::printf("  random, boundary %s: %d of %zu tets inverted before, %d after (min det %.3f -> %.3f) in %d rounds\n",
                slide ? "sliding" : "fixed", before, mesh.tets.size(), after, r.min_det_before, r.min_det_after, r.rounds);
    assert_true(before > 50);
    assert_int_equal(after, 0);
    for (size_t v = 0; v < uvw.size(); ++v)
      for (int d = 0; d < 3; ++d)
        if (!free[v][size_t(d)]) assert_true(uvw[v][d] == mesh.points[v][d]);
  }
}

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(gradient_matches_finite_differences),
      cmocka_unit_test(identity_stays),
      cmocka_unit_test(pushed_node_is_unfolded),
      cmocka_unit_test(random_perturbation_is_untangled),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
