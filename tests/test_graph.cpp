// Stage 3 (hb_extract_graph) on shapes whose singularities are known (issue: singularity graph):
// none for boxes and axis-aligned prisms, four valence-3 lines for a cylinder (the O-grid), one
// valence-3 line for a triangular prism, one valence-5 line for a pentagonal prism.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"

using namespace hb;

struct Run {
  TetMesh mesh;
  SingularityGraph graph;
};

static Run run_pipeline(const MeshInput &in, const Params &p = Params()) {
  Run r{build_tet_mesh(in, p, Progress()), {}};
  const FrameField f = init_field(r.mesh, p, Progress());
  const SmoothResult s = smooth_field(r.mesh, f, p, Progress());
  r.graph = extract_graph(r.mesh, s.frames, p, Progress());
  return r;
}

static std::vector<const GraphLine *> inner_lines(const SingularityGraph &g) {
  std::vector<const GraphLine *> out;
  for (const auto &l : g.lines)
    if (l.kind == LineKind::Inner) out.push_back(&l);
  return out;
}

static void no_singularity_in_boxes_and_prisms(void **) {
  for (const char *shape : {"box", "rotated_box", "l_prism", "t_prism"}) {
    const Run r = run_pipeline(hbtest::mesh_shape(shape, 0.15));
    std::printf("  %-12s %d tets: %lld singular faces, %zu lines\n", shape, r.mesh.num_tets(),
                (long long)r.graph.num_singular_faces, r.graph.lines.size());
    assert_int_equal(r.graph.num_singular_faces, 0);
    assert_int_equal(inner_lines(r.graph).size(), 0);
  }
}

static void cylinder_has_four_axial_valence3_lines_in_a_square(void **) {
  for (double h : {0.1, 0.07}) {
    const Run r = run_pipeline(hbtest::mesh_shape("cylinder", h));
    const auto lines = inner_lines(r.graph);
    std::printf("  cylinder h=%.2f: %d tets, %lld singular faces, %zu inner lines, %lld boundary lines\n", h,
                r.mesh.num_tets(), (long long)r.graph.num_singular_faces, lines.size(),
                (long long)r.graph.num_boundary_lines);
    assert_int_equal(lines.size(), 4);
    assert_int_equal(r.graph.dangling_ends.size(), 0);
    assert_int_equal(r.graph.num_improper_faces, 0);
    double radius[4], angle[4];
    for (int k = 0; k < 4; ++k) {
      const GraphLine &l = *lines[k];
      assert_int_equal(l.valence, 3);
      const Vec3 a = l.polyline.front(), b = l.polyline.back();
      // Cap to cap (z = 0 and z = 1) and within 5 degrees of the axis.
      assert_true(std::min(a.z(), b.z()) < 1e-6 && std::max(a.z(), b.z()) > 1 - 1e-6);
      const Vec3 d = (b - a).normalized();
      const double tilt = std::acos(std::abs(d.z())) * 180 / M_PI;
      const Vec3 mid = 0.5 * (a + b);
      radius[k] = std::hypot(mid.x(), mid.y());
      angle[k] = std::atan2(mid.y(), mid.x());
      std::printf("    line %d: %zu points, tilt %.2f deg, radius %.3f, angle %.1f deg\n", k, l.polyline.size(), tilt,
                  radius[k], angle[k] * 180 / M_PI);
      assert_true(tilt < 5.0);
    }
    // A common square: the same distance from the axis (within 10% of the radius 0.5) and
    // quarter turns apart.
    const double mean = (radius[0] + radius[1] + radius[2] + radius[3]) / 4;
    std::sort(angle, angle + 4);
    for (int k = 0; k < 4; ++k) {
      assert_true(std::abs(radius[k] - mean) < 0.05);
      const double gap = (k < 3 ? angle[k + 1] - angle[k] : angle[0] + 2 * M_PI - angle[3]) * 180 / M_PI;
      assert_true(std::abs(gap - 90.0) < 15.0);
    }
    // The O-grid's boundary lines: a square on each cap and four lines down the side, each
    // joining two boundary singular points.
    assert_int_equal(r.graph.num_boundary_lines, 12);
    for (const auto &l : r.graph.lines)
      if (l.kind == LineKind::Boundary) {
        assert_true(l.end[0] >= 0 && l.end[1] >= 0);
        assert_true(r.graph.points[l.end[1]].kind == PointKind::Boundary);
      }
  }
}

static void check_prism(const char *shape, int valence) {
  const Run r = run_pipeline(hbtest::mesh_shape(shape, 0.08));
  const auto lines = inner_lines(r.graph);
  std::printf("  %s: %d tets, %lld singular faces, %zu inner lines\n", shape, r.mesh.num_tets(),
              (long long)r.graph.num_singular_faces, lines.size());
  assert_int_equal(lines.size(), 1);
  assert_int_equal(lines[0]->valence, valence);
  assert_int_equal(r.graph.dangling_ends.size(), 0);
  // Along the extrusion (z), from one cap to the other.
  const Vec3 a = lines[0]->polyline.front(), b = lines[0]->polyline.back();
  assert_true(std::abs(std::abs(a.z() - b.z()) - 1.0) < 1e-6);
}

static void triangular_prism_has_one_valence3_line(void **) { check_prism("tri_prism", 3); }
static void pentagonal_prism_has_one_valence5_line(void **) { check_prism("pent_prism", 5); }

static void notch_line_follows_the_groove(void **) {
  // HexMe s07: its section across the groove has five convex corners and one concave arc, so
  // index theory asks for one valence-5 singularity in each section; the line runs along the
  // groove (x from 0.1 to 0.5).
  const Run r = run_pipeline(hbtest::mesh_shape("notch", 0.08));
  const auto lines = inner_lines(r.graph);
  std::printf("  notch: %d tets, %zu inner lines\n", r.mesh.num_tets(), lines.size());
  assert_true(lines.size() >= 1);
  assert_int_equal(r.graph.dangling_ends.size(), 0);
  int along = 0;
  for (const auto *l : lines) {
    const Vec3 a = l->polyline.front(), b = l->polyline.back();
    if (l->valence == 5 && std::abs(std::abs(a.x() - b.x()) - 0.4) < 0.05) ++along;
  }
  assert_int_equal(along, 1);
}

static void graph_is_deterministic(void **) {
  const MeshInput in = hbtest::mesh_shape("cylinder", 0.12);
  Params p;
  p.num_threads = 1;
  const Run a = run_pipeline(in, p), b = run_pipeline(in, p);
  assert_int_equal(a.graph.lines.size(), b.graph.lines.size());
  for (size_t i = 0; i < a.graph.lines.size(); ++i) {
    assert_int_equal(a.graph.lines[i].polyline.size(), b.graph.lines[i].polyline.size());
    for (size_t k = 0; k < a.graph.lines[i].polyline.size(); ++k)
      assert_true(a.graph.lines[i].polyline[k] == b.graph.lines[i].polyline[k]);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(no_singularity_in_boxes_and_prisms),
      cmocka_unit_test(cylinder_has_four_axial_valence3_lines_in_a_square),
      cmocka_unit_test(triangular_prism_has_one_valence3_line),
      cmocka_unit_test(pentagonal_prism_has_one_valence5_line),
      cmocka_unit_test(notch_line_follows_the_groove),
      cmocka_unit_test(graph_is_deterministic),
  };
  return cmocka_run_group_tests_name("graph", tests, NULL, NULL);
}
