// The smooth boundary the hex mesher puts boundary nodes on: the PN patch of each boundary
// triangle (blocks/kernels/pn_surface.h) and the Hermite segment of each feature edge
// (blocks/kernels/hermite_curve.h). Checked against independent expectations: on a sphere its points lie far
// closer to the sphere than the facets' points; on a box (plane facets) it is the facet itself;
// and its edge midpoints and centroids are the points where the tet split placed its boundary
// nodes (smooth_boundary_points.h), so a node that slides stays on the surface it started on.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "blocks/kernels/hermite_curve.h"
#include "blocks/kernels/pn_surface.h"
#include "blocks/methods/tet_split/smooth_boundary_points.h"
#include "mesh/tet_mesh.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

const Vec3 kBary[] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.3, 0.1}, {0.1, 0.2, 0.7}, {0.5, 0.5, 0.0},
                      {0.25, 0.0, 0.75}, {0.8, 0.1, 0.1}};

Vec3 facet_point(const TetMesh &mesh, Index t, const Vec3 &bary) {
  const auto &tri = mesh.boundary_tris[size_t(t)];
  return bary[0] * mesh.points[size_t(tri[0])] + bary[1] * mesh.points[size_t(tri[1])] +
         bary[2] * mesh.points[size_t(tri[2])];
}

}  // namespace

// Sphere r = 0.5 at h = 0.15: the facets lie up to their sagitta (about h^2/(8r) = 0.0056)
// under the sphere; the cubic patch with the exact normals is off by a small fraction of that.
static void sphere_patch_is_near_the_sphere(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("sphere", 0.15), Params(), Progress());
  double facet_err = 0, patch_err = 0, patch_max = 0;
  int samples = 0;
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
    for (const Vec3 &b : kBary) {
      facet_err += std::abs(facet_point(mesh, Index(t), b).norm() - 0.5);
      const double e = std::abs(pn_surface_point(mesh, Index(t), b).norm() - 0.5);
      patch_err += e;
      patch_max = std::max(patch_max, e);
      ++samples;
    }
  facet_err /= samples, patch_err /= samples;
  std::printf("  sphere: mean |r - 0.5| facets %.3g, PN patches %.3g (max %.3g)\n", facet_err, patch_err, patch_max);
  assert_true(facet_err > 1e-3);
  assert_true(patch_err < 0.2 * facet_err);
}

// On a plane every edge point lies in the plane: the patch is the facet, at every point.
static void box_patch_is_the_facet(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("box", 0.3), Params(), Progress());
  double worst = 0;
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
    for (const Vec3 &b : kBary)
      worst = std::max(worst, (pn_surface_point(mesh, Index(t), b) - facet_point(mesh, Index(t), b)).norm());
  std::printf("  box: largest patch-facet distance %.3g\n", worst);
  assert_true(worst < 1e-12);
}

// The patch at an edge midpoint is the split's lifted midpoint of a surface edge, and at the
// centroid the split's triangle centre, on every triangle of the sphere none of whose edges is on
// a curve (the seam's neighbours take the curve's tangent there instead).
static void patch_passes_through_the_split_points(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("sphere", 0.15), Params(), Progress());
  double worst_mid = 0, worst_centre = 0;
  int checked = 0;
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t) {
    const auto &tri = mesh.boundary_tris[size_t(t)];
    std::array<Vec3, 3> mids;
    bool on_curve = false;
    for (size_t k = 0; k < 3; ++k) {
      const Index e = mesh.find_edge(tri[k], tri[(k + 1) % 3]);
      assert_true(e >= 0);
      on_curve = on_curve || mesh.edge_curve[size_t(e)] >= 0;
      mids[k] = boundary_edge_midpoint(mesh, e);
      Vec3 b = Vec3::Zero();
      b[Eigen::Index(k)] = 0.5, b[Eigen::Index((k + 1) % 3)] = 0.5;
      if (!on_curve) worst_mid = std::max(worst_mid, (pn_surface_point(mesh, Index(t), b) - mids[k]).norm());
    }
    if (on_curve) continue;
    const Vec3 centre = boundary_triangle_centre(mesh, Index(t), mids);
    worst_centre = std::max(worst_centre, (pn_surface_point(mesh, Index(t), Vec3::Constant(1.0 / 3)) - centre).norm());
    ++checked;
  }
  std::printf("  sphere: %d triangles, midpoint gap %.3g, centre gap %.3g\n", checked, worst_mid, worst_centre);
  assert_true(checked > 100);
  assert_true(worst_mid < 1e-12);
  assert_true(worst_centre < 1e-12);
}

// The notch's quarter circles (radius 0.5 about the line y = 0.5, z = 0, at x = 0.1 and 0.5,
// each between two corners) at h = 0.15, about 5 edges each: the chords lie up to about
// h^2/(8r) inside the circle; the Hermite segments with the curve's tangents, a small fraction
// of that, and each passes through its edge's ends. The edges at a corner (no tangent of its
// own there) mirror the other end's tangent, exact on a circle.
static void circle_hermite_is_near_the_circle(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("notch", 0.15), Params(), Progress());
  const auto radius = [](const Vec3 &p) { return std::hypot(p[1] - 0.5, p[2]); };
  double chord_err = 0, curve_err[2] = {0, 0}, end_gap = 0;
  int edges[2] = {0, 0};
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    if (mesh.edge_curve[size_t(e)] < 0) continue;
    const Index ia = mesh.edges[size_t(e)][0], ib = mesh.edges[size_t(e)][1];
    const Vec3 &a = mesh.points[size_t(ia)], &b = mesh.points[size_t(ib)];
    if (std::abs(radius(a) - 0.5) > 1e-6 || std::abs(radius(b) - 0.5) > 1e-6 || std::abs(a[0] - b[0]) > 1e-9) continue;
    const int at_corner = mesh.node_kind[size_t(ia)] == NodeKind::Corner || mesh.node_kind[size_t(ib)] == NodeKind::Corner;
    end_gap = std::max({end_gap, (hermite_curve_point(mesh, e, 0) - a).norm(), (hermite_curve_point(mesh, e, 1) - b).norm()});
    for (double t : {0.25, 0.5, 0.75}) {
      chord_err = std::max(chord_err, std::abs(radius(a + t * (b - a)) - 0.5));
      curve_err[at_corner] = std::max(curve_err[at_corner], std::abs(radius(hermite_curve_point(mesh, e, t)) - 0.5));
    }
    ++edges[at_corner];
  }
  std::printf("  notch arcs: %d + %d edges at a corner, largest |r - 0.5| chords %.3g, Hermite %.3g, at a corner "
              "%.3g, end gap %.1e\n", edges[0], edges[1], chord_err, curve_err[0], curve_err[1], end_gap);
  assert_true(edges[0] >= 4);
  assert_int_equal(edges[1], 4);
  assert_true(end_gap < 1e-12);
  assert_true(chord_err > 2e-3);
  assert_true(curve_err[0] < 0.1 * chord_err);
  assert_true(curve_err[1] < 0.1 * chord_err);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sphere_patch_is_near_the_sphere),
      cmocka_unit_test(box_patch_is_the_facet),
      cmocka_unit_test(patch_passes_through_the_split_points),
      cmocka_unit_test(circle_hermite_is_near_the_circle),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
