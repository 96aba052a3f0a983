// Stage 1 (hb_init_field): boundary frames and the advancing front on shapes whose answer is
// known: boxes and prisms take the box axes exactly, a cylinder's lateral frames are radial and
// axial, and the advancing front beats the nearest-boundary initialization on a cylinder.
#include <cmath>
#include <cstdio>

#include "field/frame_field.h"
#include "mesh/tet_mesh.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"

using namespace hb;

static TetMesh make(const MeshInput &in, const Params &p = Params()) { return build_tet_mesh(in, p, Progress()); }

static double max_distance_to(const FrameField &f, const Quat &q) {
  double worst = 0;
  for (const Quat &x : f) worst = std::max(worst, frame_distance(x, q));
  return worst;
}

// Every frame equivalent to the axes, energy 0, for an axis-aligned polyhedral prism.
static void check_axis_aligned(const char *shape, double h) {
  const TetMesh mesh = make(hbtest::mesh_shape(shape, h));
  const FrameField f = init_field(mesh, Params(), Progress());
  const double d = max_distance_to(f, Quat::Identity());
  const double e = field_energy(mesh, f, 1);
  std::printf("  %-12s nodes %d  max frame distance to the axes %.3g  energy %.3g\n", shape, mesh.num_nodes(), d, e);
  assert_true(d < 1e-9);
  assert_true(e < 1e-12);
}

static void box_frames_are_the_axes(void **) { check_axis_aligned("box", 0.2); }
static void l_prism_frames_are_the_axes(void **) { check_axis_aligned("l_prism", 0.15); }
static void t_prism_frames_are_the_axes(void **) { check_axis_aligned("t_prism", 0.15); }

static void structured_box_without_classification(void **) {
  const TetMesh mesh = make(hbtest::structured_box_mesh(5, 4, 3, 1.0, 0.8, 0.6));
  assert_int_equal(mesh.num_surfaces, 6);
  const FrameField f = init_field(mesh, Params(), Progress());
  assert_true(max_distance_to(f, Quat::Identity()) < 1e-9);
  assert_true(field_energy(mesh, f, 2) < 1e-12);
}

static void rotated_box_frames_follow_the_box(void **) {
  const TetMesh mesh = make(hbtest::mesh_shape("rotated_box", 0.2));
  const FrameField f = init_field(mesh, Params(), Progress());
  // The box's own axes: the tangents of its edges at curve nodes (any curve node will do).
  Index c = 0;
  while (mesh.node_kind[c] != NodeKind::Curve) ++c;
  const double d = max_distance_to(f, f[c]);
  const double e = field_energy(mesh, f, 1);
  std::printf("  rotated_box  max frame distance %.3g  energy %.3g\n", d, e);
  assert_true(d < 1e-9);
  assert_true(e < 1e-12);
  // And that frame has an axis on a face normal.
  const Mat3 m = to_matrix(f[c]);
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    if (mesh.node_kind[v] != NodeKind::Surface) continue;
    double best = 0;
    for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(m.col(k).dot(mesh.node_normal[v])));
    assert_true(best > 1.0 - 1e-9);
  }
}

static void cylinder_frames_are_radial_and_axial(void **) {
  const TetMesh mesh = make(hbtest::mesh_shape("cylinder", 0.1));
  Params af;
  const FrameField f = init_field(mesh, af, Progress());
  int lateral = 0, caps = 0;
  double worst_radial = 0, worst_axial = 0;
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    if (mesh.node_kind[v] != NodeKind::Surface) continue;
    const Mat3 m = to_matrix(f[v]);
    auto best = [&](const Vec3 &dir) {
      double b = 0;
      for (int k = 0; k < 3; ++k) b = std::max(b, std::abs(m.col(k).dot(dir)));
      return 1.0 - b;
    };
    const Vec3 &n = mesh.node_normal[v];
    if (std::abs(n.z()) > 0.99) {  // a cap
      ++caps;
      worst_axial = std::max(worst_axial, best(Vec3::UnitZ()));
    } else {
      ++lateral;
      const Vec3 p = mesh.points[v];
      const Vec3 radial = Vec3(p.x(), p.y(), 0).normalized();
      worst_radial = std::max(worst_radial, best(radial));
      worst_axial = std::max(worst_axial, best(Vec3::UnitZ()));
    }
  }
  std::printf("  cylinder: %d lateral, %d cap nodes; worst 1-|axis.radial| %.2g, 1-|axis.z| %.2g\n", lateral,
              caps, worst_radial, worst_axial);
  assert_true(lateral > 50 && caps > 20);
  // The exact radial direction differs from the discrete node normal (area-weighted over an
  // unstructured faceted cylinder) by O(h^2): allow 3 degrees radially, 1 degree axially.
  assert_true(worst_radial < 1.0 - std::cos(3.0 * M_PI / 180));
  assert_true(worst_axial < 1.0 - std::cos(1.0 * M_PI / 180));

  Params nb;
  nb.init_method = InitMethod::NearestBoundary;
  const FrameField g = init_field(mesh, nb, Progress());
  const double e_af = field_energy(mesh, f, 1), e_nb = field_energy(mesh, g, 1);
  std::printf("  cylinder energy after init: advancing front %.4f, nearest boundary %.4f (%d edges)\n", e_af, e_nb,
              mesh.num_edges());
  assert_true(e_af < e_nb);
}

static void quadratic_reference_matches_on_a_box(void **) {
  const TetMesh mesh = make(hbtest::mesh_shape("box", 0.25));
  Params q;
  q.init_method = InitMethod::AdvancingFrontQuadratic;
  const FrameField f = init_field(mesh, q, Progress());
  assert_true(max_distance_to(f, Quat::Identity()) < 1e-9);
}

static void init_is_deterministic(void **) {
  const TetMesh mesh = make(hbtest::mesh_shape("sphere", 0.15));
  const FrameField a = init_field(mesh, Params(), Progress());
  const FrameField b = init_field(mesh, Params(), Progress());
  for (size_t i = 0; i < a.size(); ++i) assert_true(a[i].coeffs() == b[i].coeffs());
  // Every surface frame has an axis exactly on the normal.
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    if (mesh.node_kind[v] != NodeKind::Surface) continue;
    const Mat3 m = to_matrix(a[v]);
    double best = 0;
    for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(m.col(k).dot(mesh.node_normal[v])));
    assert_true(best > 1.0 - 1e-12);
  }
}

static void cancellation_stops_the_front(void **) {
  const TetMesh mesh = make(hbtest::mesh_shape("cylinder", 0.1));
  int calls = 0;
  Progress stop([&](int, double, const char *) { return ++calls < 2; }, 2);
  bool cancelled = false;
  try {
    init_field(mesh, Params(), stop);
  } catch (const Error &e) {
    cancelled = e.status() == Status::Cancelled;
  }
  assert_true(cancelled);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_frames_are_the_axes),
      cmocka_unit_test(l_prism_frames_are_the_axes),
      cmocka_unit_test(t_prism_frames_are_the_axes),
      cmocka_unit_test(structured_box_without_classification),
      cmocka_unit_test(rotated_box_frames_follow_the_box),
      cmocka_unit_test(cylinder_frames_are_radial_and_axial),
      cmocka_unit_test(quadratic_reference_matches_on_a_box),
      cmocka_unit_test(init_is_deterministic),
      cmocka_unit_test(cancellation_stops_the_front),
  };
  return cmocka_run_group_tests_name("field", tests, NULL, NULL);
}
