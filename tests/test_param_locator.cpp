// Point location in parameter space (src/blocks/param_locator.h), in isolation: one tet or a
// cube of six, physical positions chosen here, their parameter images computed here by the
// affine map that defines them, and the barycentric coordinates expected from that map. The
// degenerate boxes are those whose bucket grid, sized for one tet per cell, would ask for
// more cells than an int counts (a needle) or than memory holds (a slab).
#include <array>
#include <cmath>
#include <vector>

#include "blocks/hexing/param_locator.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

namespace {

// The reference tet in physical space; its parameter image scales axis k by scale[k] (an
// affine map, so a point's barycentric coordinates are the same in both spaces).
struct ScaledTet {
  TetMesh mesh;
  std::vector<Vec3> uvw;
  Vec3 scale;
};

ScaledTet scaled_tet(const Vec3 &scale) {
  ScaledTet s;
  s.scale = scale;
  s.mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  s.mesh.tets = {{{0, 1, 2, 3}}};
  for (const Vec3 &x : s.mesh.points) s.uvw.push_back(x.cwiseProduct(scale));
  return s;
}

// Locates the image of physical point x (inside the reference tet) and checks the answer
// against x's own barycentric coordinates (1 - x - y - z, x, y, z) and x itself.
void expect_located(const ScaledTet &s, const Vec3 &x) {
  const ParamLocator locator(s.mesh, s.uvw);
  const ParamLocation loc = locator.locate(x.cwiseProduct(s.scale));
  assert_int_equal(loc.tet, 0);
  const std::array<double, 4> want{{1 - x.sum(), x.x(), x.y(), x.z()}};
  for (int i = 0; i < 4; ++i) assert_true(std::abs(loc.bary[size_t(i)] - want[size_t(i)]) < 1e-9);
  assert_true((locator.to_physical(loc) - x).norm() < 1e-9);
}

// A needle 1e15 long and 1e-6 thick: one tet per cell of side 10 would be 1e14 cells along it,
// beyond an int (the count's conversion was undefined behaviour; x86 made it one cell, and
// every point past the first cell was lost).
void needle_box_locates_its_points(void **) {
  const ScaledTet s = scaled_tet(Vec3(1e15, 1e-6, 1e-6));
  expect_located(s, Vec3(0.5, 0.25, 0.125));
  expect_located(s, Vec3(0.05, 0.05, 0.85));
  expect_located(s, Vec3(0.9, 0.04, 0.03));
}

// A slab 1e9 wide and 1e-9 thick: cells of side 1000 are 1e6 x 1e6 x 1, 1e12 cells (8 TB of
// cell offsets) for one tet.
void slab_box_locates_its_points(void **) {
  const ScaledTet s = scaled_tet(Vec3(1e9, 1e9, 1e-9));
  expect_located(s, Vec3(0.1, 0.2, 0.3));
  expect_located(s, Vec3(0.7, 0.1, 0.1));
  // Inside the box, outside the tet: the tet is still the best candidate, its smallest
  // barycentric coordinate negative (1 - 0.6 - 0.6 - 0 = -0.2); five box widths away: no tet.
  const ParamLocator locator(s.mesh, s.uvw);
  const ParamLocation out = locator.locate(Vec3(0.6e9, 0.6e9, 0));
  assert_int_equal(out.tet, 0);
  assert_true(std::abs(out.min_bary + 0.2) < 1e-9);
  assert_int_equal(locator.locate(Vec3(5e9, 0.1e9, 0)).tet, -1);
}

// An ordinary box, for contrast: the unit cube's six tets around its diagonal 0-7, in
// parameter space the cube scaled by 2; each point lands in a tet that contains it and maps
// back to where it came from.
void cube_locates_its_points(void **) {
  TetMesh mesh;
  mesh.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0),
                 Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1), Vec3(1, 1, 1)};
  mesh.tets = {{{0, 1, 3, 7}}, {{0, 5, 1, 7}}, {{0, 3, 2, 7}}, {{0, 2, 6, 7}}, {{0, 4, 5, 7}}, {{0, 6, 4, 7}}};
  std::vector<Vec3> uvw;
  for (const Vec3 &x : mesh.points) uvw.push_back(2 * x);
  const ParamLocator locator(mesh, uvw);
  for (const Vec3 &x : {Vec3(0.5, 0.5, 0.5), Vec3(0.9, 0.1, 0.3), Vec3(0.2, 0.7, 0.95), Vec3(1, 1, 1)}) {
    const ParamLocation loc = locator.locate(2 * x);
    assert_true(loc.tet >= 0);
    assert_true(loc.min_bary > -1e-12);
    assert_true((locator.to_physical(loc) - x).norm() < 1e-12);
  }
  assert_int_equal(locator.locate(Vec3(10, 1, 1)).tet, -1);  // five cube widths away
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(needle_box_locates_its_points),
      cmocka_unit_test(slab_box_locates_its_points),
      cmocka_unit_test(cube_locates_its_points),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
