// The polycube labelling validity checker (polycube_validity.h) on a 4 x 4 x 4 box of unit
// cells: the box's own labelling (each side its normal's label) is valid, and hand-made
// labellings that break one criterion each are rejected with that criterion and its place.
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "blocks/methods/boundary_polycube/polycube_repair.h"
#include "blocks/methods/boundary_polycube/polycube_validity.h"
#include "mesh/tet_mesh.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

constexpr int kCells = 4;

TetMesh box() {
  return build_tet_mesh(structured_box_mesh(kCells, kCells, kCells, kCells, kCells, kCells), Params(), Progress());
}

Index node_at(int i, int j, int k) { return Index(i + (kCells + 1) * (j + (kCells + 1) * k)); }

// Each triangle labelled with its normal's direction (the box's faces are axis-aligned).
std::vector<int> normal_labels(const TetMesh &mesh) {
  std::vector<int> label(mesh.boundary_tris.size());
  for (size_t b = 0; b < label.size(); ++b) {
    const auto &t = mesh.boundary_tris[b];
    const Vec3 n = (mesh.points[size_t(t[1])] - mesh.points[size_t(t[0])]).cross(mesh.points[size_t(t[2])] - mesh.points[size_t(t[0])]);
    int k = 0;
    for (int d = 1; d < 3; ++d)
      if (std::abs(n[d]) > std::abs(n[k])) k = d;
    label[b] = 2 * k + (n[k] > 0 ? 0 : 1);
  }
  return label;
}

// The first boundary triangle whose corners all satisfy `keep`.
Index find_triangle(const TetMesh &mesh, const std::function<bool(const Vec3 &)> &keep,
                    const std::function<bool(const std::array<Index, 3> &)> &also) {
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
    bool all = true;
    for (Index v : mesh.boundary_tris[b]) all = all && keep(mesh.points[size_t(v)]);
    if (all && also(mesh.boundary_tris[b])) return Index(b);
  }
  return -1;
}

// A triangle of the side x = 4 with one edge on the box edge y = 4 (between z = 1 and 3) and
// its third corner inside the side.
Index triangle_on_side_edge(const TetMesh &mesh) {
  const Index b = find_triangle(
      mesh, [](const Vec3 &p) { return p.x() == kCells && p.y() >= kCells - 1 && p.z() >= 1 && p.z() <= 3; },
      [&](const std::array<Index, 3> &t) {
        int on_edge = 0;
        for (Index v : t) on_edge += mesh.points[size_t(v)].y() == kCells;
        return on_edge == 2;
      });
  assert_true(b >= 0);
  return b;
}

// The box's labels with the top split in quadrants: (x > 2, y > 2) labelled +X, (x < 2, y < 2)
// labelled -X, the other two left +Z.
std::vector<int> quadrant_labels(const TetMesh &mesh) {
  std::vector<int> label = normal_labels(mesh);
  for (size_t b = 0; b < label.size(); ++b) {
    Vec3 c = Vec3::Zero();
    for (Index v : mesh.boundary_tris[b]) c += mesh.points[size_t(v)] / 3.0;
    if (c.z() != kCells) continue;
    if (c.x() > 2 && c.y() > 2) label[b] = 0;
    if (c.x() < 2 && c.y() < 2) label[b] = 1;
  }
  return label;
}

Index chart_of(const TetMesh &mesh, const std::vector<int> &label, Index tri) {
  std::vector<Index> tri_chart;
  label_charts(mesh, label, tri_chart);
  return tri_chart[size_t(tri)];
}

void expect(const LabellingFault &f, LabellingCriterion c) {
  std::printf("  %s\n", f.message.c_str());
  assert_int_equal(int(f.criterion), int(c));
  assert_false(f.valid());
}

}  // namespace

// The box's own labelling: six charts, valid; so is it after a rotation of the labels' names
// that keeps opposite pairs (the checker looks at the labels' adjacency only).
static void box_labelling_is_valid(void **) {
  const TetMesh mesh = box();
  std::vector<int> label = normal_labels(mesh);
  std::vector<Index> tri_chart;
  assert_int_equal(label_charts(mesh, label, tri_chart), 6);
  const LabellingFault f = check_polycube_labelling(mesh, label);
  assert_true(f.valid());
  assert_true(f.message.empty());
  for (int &l : label) l = (l + 2) % 6;
  assert_true(check_polycube_labelling(mesh, label).valid());
}

// A +Y triangle inside the side x = 4 makes the +X chart an annulus.
static void island_makes_an_annulus(void **) {
  const TetMesh mesh = box();
  std::vector<int> label = normal_labels(mesh);
  const Index island = find_triangle(
      mesh, [](const Vec3 &p) { return p.x() == kCells && p.y() > 0 && p.y() < kCells && p.z() > 0 && p.z() < kCells; },
      [](const std::array<Index, 3> &) { return true; });
  assert_true(island >= 0);
  label[size_t(island)] = 2;
  const LabellingFault f = check_polycube_labelling(mesh, label);
  expect(f, LabellingCriterion::ChartNotDisc);
  std::vector<Index> tri_chart;
  label_charts(mesh, label, tri_chart);
  Index plus_x = -1;
  for (size_t b = 0; b < label.size(); ++b)
    if (label[b] == 0) plus_x = tri_chart[b];
  assert_int_equal(f.chart, plus_x);
  assert_int_equal(f.node, -1);  // an annulus, not a pinch: Euler characteristic 0
}

// The top's cells (1,2) and (2,1) labelled +Y: the +Z cells (1,1) and (2,2) meet at node
// (2,2,4) only there, so the +Z chart touches itself at that node.
static void pinched_chart_is_no_disc(void **) {
  const TetMesh mesh = box();
  std::vector<int> label = normal_labels(mesh);
  for (size_t b = 0; b < label.size(); ++b) {
    Vec3 c = Vec3::Zero();
    for (Index v : mesh.boundary_tris[b]) c += mesh.points[size_t(v)] / 3.0;
    if (c.z() == kCells && ((c.x() > 1 && c.x() < 2 && c.y() > 2 && c.y() < 3) || (c.x() > 2 && c.x() < 3 && c.y() > 1 && c.y() < 2)))
      label[b] = 2;
  }
  const LabellingFault f = check_polycube_labelling(mesh, label);
  expect(f, LabellingCriterion::ChartNotDisc);
  assert_int_equal(f.node, node_at(2, 2, kCells));
}

// The +X side's triangle on the box edge y = 4 labelled -X borders the +X chart.
static void opposite_charts_are_rejected(void **) {
  const TetMesh mesh = box();
  std::vector<int> label = normal_labels(mesh);
  const Index t = triangle_on_side_edge(mesh);
  label[size_t(t)] = 1;
  const LabellingFault f = check_polycube_labelling(mesh, label);
  expect(f, LabellingCriterion::OppositeNeighbours);
  const Index small = chart_of(mesh, label, t);
  Index plus_x = -1;
  for (size_t b = 0; b < label.size(); ++b)
    if (label[b] == 0) plus_x = chart_of(mesh, label, Index(b));
  assert_true((f.chart == small && f.other == plus_x) || (f.chart == plus_x && f.other == small));
}

// The top split in quadrants: (x > 2, y > 2) joins +X, (x < 2, y < 2) joins -X, the other two
// stay +Z. Every chart is a disc and no opposite charts share an edge, but four charts meet at
// the top's centre.
static void valence_four_corner_is_rejected(void **) {
  const TetMesh mesh = box();
  const std::vector<int> label = quadrant_labels(mesh);
  const LabellingFault f = check_polycube_labelling(mesh, label);
  expect(f, LabellingCriterion::CornerNotValence3);
  assert_int_equal(f.node, node_at(2, 2, kCells));
  // The two +Z quadrants also have three neighbours each (+X, -X and one side): listed after.
  const std::vector<LabellingFault> all = labelling_faults(mesh, label);
  int corners = 0, few = 0;
  for (const auto &g : all) {
    corners += g.criterion == LabellingCriterion::CornerNotValence3;
    few += g.criterion == LabellingCriterion::TooFewNeighbours;
  }
  assert_int_equal(corners, 1);
  assert_int_equal(few, 2);
}

// The same triangle labelled +Z: a disc with two neighbours (+X, +Y), whose corners are valid.
static void chart_with_two_neighbours_is_rejected(void **) {
  const TetMesh mesh = box();
  std::vector<int> label = normal_labels(mesh);
  const Index t = triangle_on_side_edge(mesh);
  label[size_t(t)] = 4;
  const LabellingFault f = check_polycube_labelling(mesh, label);
  expect(f, LabellingCriterion::TooFewNeighbours);
  assert_int_equal(f.chart, chart_of(mesh, label, t));
  assert_int_equal(labelling_faults(mesh, label).size(), 1);
}

// Each hand-made fault above, repaired round by round (at most 10): valid, with only the
// triangles near the fault relabelled (the box's six sides keep most of their labels).
static void repair_fixes_each_fault(void **) {
  const TetMesh mesh = box();
  const std::vector<int> good = normal_labels(mesh);
  std::vector<std::vector<int>> broken;
  {
    std::vector<int> l = good;
    l[size_t(triangle_on_side_edge(mesh))] = 1;  // opposite
    broken.push_back(l);
    l[size_t(triangle_on_side_edge(mesh))] = 4;  // two neighbours
    broken.push_back(l);
  }
  broken.push_back(quadrant_labels(mesh));  // valence 4 at the top's centre
  for (auto &l : broken) {
    assert_false(check_polycube_labelling(mesh, l).valid());
    int rounds = 0;
    while (rounds < 10 && repair_round(mesh, Mat3::Identity(), 0.0, l)) ++rounds;
    const LabellingFault f = check_polycube_labelling(mesh, l);
    size_t changed = 0;
    for (size_t b = 0; b < l.size(); ++b) changed += l[b] != good[b];
    std::printf("  repaired in %d rounds: %s, %zu of %zu triangles differ from the box's own labels\n", rounds,
                f.valid() ? "valid" : f.message.c_str(), changed, l.size());
    assert_true(f.valid());
    assert_true(changed <= 16);
  }
}

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_labelling_is_valid),
      cmocka_unit_test(island_makes_an_annulus),
      cmocka_unit_test(pinched_chart_is_no_disc),
      cmocka_unit_test(opposite_charts_are_rejected),
      cmocka_unit_test(valence_four_corner_is_rejected),
      cmocka_unit_test(chart_with_two_neighbours_is_rejected),
      cmocka_unit_test(repair_fixes_each_fault),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
