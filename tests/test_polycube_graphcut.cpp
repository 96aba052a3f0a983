// The graph-cut labelling (polycube_graphcut.h) and the labelling it leads to after the
// cleaning and the repair (polycube_charts.h, GraphCut): the expansion moves lower the energy
// below the nearest-direction labels', and the labellings of a sphere, an L-shaped prism, a
// cube with a hole at 45 degrees and a plate with two holes pass the validity checker (the
// plate's and the slanted hole's charts around a hole are annuli, the only fault allowed).
#include <array>
#include <cstdio>
#include <vector>

#include "blocks/methods/boundary_polycube/polycube_charts.h"
#include "blocks/methods/boundary_polycube/polycube_graphcut.h"
#include "blocks/methods/boundary_polycube/polycube_validity.h"
#include "field/frame_field.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

TetMesh shape(const char *name, double h) { return build_tet_mesh(mesh_shape(name, h), Params(), Progress()); }

// Per triangle the label of the nearest direction of frame.
std::vector<int> nearest_labels(const TetMesh &mesh, const Mat3 &frame) {
  std::vector<int> label(mesh.boundary_tris.size(), 0);
  for (size_t b = 0; b < label.size(); ++b) {
    const auto &t = mesh.boundary_tris[b];
    const Vec3 n = (mesh.points[size_t(t[1])] - mesh.points[size_t(t[0])]).cross(mesh.points[size_t(t[2])] - mesh.points[size_t(t[0])]).normalized();
    double best = -2;
    for (int l = 0; l < 6; ++l) {
      const double nd = n.dot(frame.col(l / 2)) * (l % 2 == 0 ? 1 : -1);
      if (nd > best) best = nd, label[b] = l;
    }
  }
  return label;
}

}  // namespace

// A coarse sphere in the identity frame: the nearest labels have ragged borders between the
// caps; the expansion moves make them shorter (lower energy), and the caps stay six charts.
static void expansion_lowers_the_energy(void **) {
  const double h = 0.12;
  const TetMesh mesh = shape("sphere", h);
  const Mat3 frame = Mat3::Identity();
  const std::vector<int> nearest = nearest_labels(mesh, frame);
  const std::vector<int> cut = graphcut_labels(mesh, frame, h);
  const GraphCutWeights w;
  const double e_nearest = graphcut_energy(mesh, frame, h, w, nearest), e_cut = graphcut_energy(mesh, frame, h, w, cut);
  std::vector<Index> tri_chart;
  const Index charts = label_charts(mesh, cut, tri_chart);
  std::printf("  sphere h %.2f: %zu triangles, energy %.5f (nearest) -> %.5f (graph cut), %d charts\n", h,
              mesh.boundary_tris.size(), e_nearest, e_cut, int(charts));
  assert_true(e_cut < e_nearest);
  assert_int_equal(charts, 6);
  assert_true(check_polycube_labelling(mesh, cut).valid());
}

// The labellings the fallback uses, by the independent checker.
static void labellings_are_valid(void **) {
  struct Case {
    const char *name;
    double h;
    int annuli;  // charts with a hole through the part
  };
  for (const Case &c : {Case{"sphere", 0.2, 0}, Case{"l_prism", 0.15, 0}, Case{"slanted_hole", 0.12, 2},
                        Case{"plate_holes", 0.12, 2}}) {
    const TetMesh mesh = shape(c.name, c.h);
    const Params params;
    const PolycubeCharts charts = label_polycube_charts(mesh, init_field(mesh, params, Progress()), c.h, ChartLabelling::GraphCut);
    const std::vector<LabellingFault> faults = labelling_faults(mesh, charts.tri_label);
    int annuli = 0;
    for (const auto &f : faults) {
      std::printf("    %s\n", f.message.c_str());
      assert_int_equal(int(f.criterion), int(LabellingCriterion::ChartNotDisc));
      assert_true(f.node < 0 && f.euler <= 0);
      annuli += 1;
    }
    std::printf("  %-12s h %.2f: %zu triangles, %zu charts, %d with holes, %.0f%% of the area within 20 degrees\n", c.name,
                c.h, mesh.boundary_tris.size(), charts.chart_axis.size(), annuli, 100 * charts.aligned_fraction);
    assert_true(annuli <= c.annuli);
  }
}

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(expansion_lowers_the_energy),
      cmocka_unit_test(labellings_are_valid),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
