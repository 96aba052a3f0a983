// Stage 3 (hb_extract_graph) on shapes whose singularities are known (issue: singularity graph):
// none for boxes and axis-aligned prisms, four valence-3 lines for a cylinder (the O-grid), one
// valence-3 line for a triangular prism, one valence-5 line for a pentagonal prism, a valence-5
// and a valence-3 line for the notch (HexMe s07), eight valence-3 surface points for a ball.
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

// Box [-0.5, 0.5] x [-0.5, 0.5] x [0, 1] minus the cylinder of radius 0.5 about the edge
// y = 0.5, z = 0 for x >= 0.1 (HexMe s07 and the test shape "notch"). Index theory on the
// boundary faces, for a field aligned with them: the face x = 0.5 (a square minus a quarter disc:
// five right-angle corners and a concave arc that turns the boundary by -90 degrees) holds index
// -1/4, a valence-5 point; the groove's end wall x = 0.1 (a quarter disc: three right-angle
// corners and a convex arc, +90 degrees) holds +1/4, a valence-3 point; every other face holds 0.
// So two singular lines must start there, one of valence 5 and one of valence 3, and they
// cannot end at each other in a hex mesh (no hex vertex has one 3-edge, one 5-edge and four
// regular edges). The smoothed field joins them at a turning point behind the end wall.
static void check_notch(const Run &r, const char *what) {
  const auto lines = inner_lines(r.graph);
  std::printf("  %s: %d tets, %zu inner lines, %lld turning points\n", what, r.mesh.num_tets(), lines.size(),
              (long long)r.graph.num_turning_points);
  for (const auto *l : lines) {
    const Vec3 a = l->polyline.front(), b = l->polyline.back();
    std::printf("    valence %d: (%.3f %.3f %.3f) -> (%.3f %.3f %.3f)\n", l->valence, a.x(), a.y(), a.z(), b.x(), b.y(),
                b.z());
  }
  assert_int_equal(lines.size(), 2);
  assert_int_equal(r.graph.dangling_ends.size(), 0);
  assert_int_equal(r.graph.num_improper_faces, 0);
  const GraphLine *five = lines[0]->valence == 5 ? lines[0] : lines[1];
  const GraphLine *three = five == lines[0] ? lines[1] : lines[0];
  assert_int_equal(five->valence, 5);
  assert_int_equal(three->valence, 3);
  // Each has one end on its face (a boundary point of its valence) ...
  auto boundary_end = [&](const GraphLine &l, double x) {
    for (int k = 0; k < 2; ++k) {
      if (l.end[k] < 0) continue;
      const GraphPoint &p = r.graph.points[l.end[k]];
      if (p.kind == PointKind::Boundary && p.valence == l.valence && std::abs(p.position.x() - x) < 1e-6) return true;
    }
    return false;
  };
  assert_true(boundary_end(*five, 0.5));
  assert_true(boundary_end(*three, 0.1));
  // ... on the face's part that is not the groove: outside the cylinder on x = 0.5, inside the
  // end wall's quarter disc on x = 0.1.
  for (const GraphLine *l : {five, three})
    for (int k = 0; k < 2; ++k) {
      const GraphPoint &p = r.graph.points[l->end[k]];
      if (p.kind != PointKind::Boundary) continue;
      const double rad = std::hypot(p.position.y() - 0.5, p.position.z());
      assert_true(l == five ? rad > 0.5 : rad < 0.5);
    }
  // ... and the other at the same inner point, a turning point (the valence changes there).
  assert_int_equal(r.graph.num_turning_points, 1);
  int64_t shared = -1;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      if (five->end[x] >= 0 && five->end[x] == three->end[y]) shared = five->end[x];
  assert_true(shared >= 0);
  assert_int_equal(int(r.graph.points[shared].kind), int(PointKind::Inner));
  // The valence-5 line runs along the groove: from x = 0.5 past its end wall at x = 0.1.
  const double x0 = std::min(five->polyline.front().x(), five->polyline.back().x());
  const double x1 = std::max(five->polyline.front().x(), five->polyline.back().x());
  assert_true(x1 > 0.5 - 1e-6 && x0 < 0.1);
}

static void notch_has_a_valence5_and_a_valence3_line(void **) {
  check_notch(run_pipeline(hbtest::mesh_shape("notch", 0.08)), "notch h=0.08");
  // The same on HexMe's own model, at HexMe's size (skipped without the shared data).
  const std::string geo = hbtest::shared_dir() + "/data/hexme/s07o_notch.geo";
  const MeshInput in = hbtest::mesh_geo_file(geo, 0.08);
  if (in.xyz.empty()) {
    print_message("skipped HexMe s07: %s not found\n", geo.c_str());
    return;
  }
  check_notch(run_pipeline(in), "HexMe s07 h=0.08");
}

// A ball: the boundary cross field has index 2 (Poincare-Hopf on the sphere), so 8 valence-3
// points on the surface, each the end of a valence-3 line. The faces whose holonomy is not a
// quarter turn lie inside singular points (where lines meet and cross a face together), none
// along a line.
static void sphere_has_no_improper_face_outside_its_points(void **) {
  const Run r = run_pipeline(hbtest::mesh_shape("sphere", 0.06));
  const auto lines = inner_lines(r.graph);
  int boundary3 = 0, boundary_other = 0;
  for (const auto &p : r.graph.points)
    if (p.kind == PointKind::Boundary) (p.valence == 3 ? boundary3 : boundary_other)++;
  int valence3 = 0;
  for (const auto *l : lines) valence3 += l->valence == 3;
  std::printf("  sphere h=0.06: %d tets, %lld singular faces, %lld improper (+%lld inside points), %lld inner points, "
              "%zu inner lines (%d of valence 3), %d + %d boundary points\n",
              r.mesh.num_tets(), (long long)r.graph.num_singular_faces, (long long)r.graph.num_improper_faces,
              (long long)r.graph.num_improper_faces_in_points, (long long)r.graph.num_inner_points, lines.size(), valence3,
              boundary3, boundary_other);
  assert_int_equal(r.graph.num_improper_faces, 0);
  assert_int_equal(boundary3, 8);
  assert_int_equal(boundary_other, 0);
  assert_int_equal(valence3, int(lines.size()));
  assert_int_equal(r.graph.dangling_ends.size(), 0);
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
      cmocka_unit_test(notch_has_a_valence5_and_a_valence3_line),
      cmocka_unit_test(sphere_has_no_improper_face_outside_its_points),
      cmocka_unit_test(graph_is_deterministic),
  };
  return cmocka_run_group_tests_name("graph", tests, NULL, NULL);
}
