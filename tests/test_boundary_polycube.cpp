// The boundary polycube, hb_mesh_blocks' fallback when no method turns the field's singularity
// graph into blocks: its pieces one by one (the labelling, the refinement, the parametric
// untangling, the padding layer), then whole domains that only it meshes (a hole at 45
// degrees; HexMe's cube with a hemisphere, dodecahedron and crossed cylinders, from
// ../shared, skipped when absent). Every mesh is checked by tests/support/hex_checks, not by
// the engine's own measures.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/structure/block_topology.h"
#include "blocks/hexing/boundary_padding.h"
#include "blocks/methods/polycube/param_untangle.h"
#include "blocks/methods/boundary_polycube/polycube_charts.h"
#include "blocks/methods/boundary_polycube/polycube_refine.h"
#include "field/frame_field.h"
#include "hex_checks.h"
#include "pipeline_run.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

double signed_volume(const std::vector<Vec3> &x, const std::array<Index, 4> &t) {
  return (x[size_t(t[1])] - x[size_t(t[0])]).cross(x[size_t(t[2])] - x[size_t(t[0])]).dot(x[size_t(t[3])] - x[size_t(t[0])]) / 6.0;
}

// Per axis, the classes of nodes joined through the boundary triangles of that axis's charts
// (written here, not taken from the engine): what the polycube map gives one u_k.
struct AxisClasses {
  std::vector<std::array<int, 3>> cls;  // -1: on no chart of that axis
};
AxisClasses axis_classes(const TetMesh &mesh, const std::vector<Index> &tri_chart, const std::vector<int> &chart_axis) {
  const size_t n = mesh.points.size();
  AxisClasses a{std::vector<std::array<int, 3>>(n, std::array<int, 3>{{-1, -1, -1}})};
  for (int k = 0; k < 3; ++k) {
    std::vector<std::vector<Index>> adj(n);
    for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
      if (chart_axis[size_t(tri_chart[b])] != k) continue;
      const auto &t = mesh.boundary_tris[b];
      for (int i = 0; i < 3; ++i) adj[size_t(t[size_t(i)])].push_back(t[size_t((i + 1) % 3)]), adj[size_t(t[size_t((i + 1) % 3)])].push_back(t[size_t(i)]);
    }
    int next = 0;
    for (size_t s = 0; s < n; ++s) {
      if (adj[s].empty() || a.cls[s][size_t(k)] >= 0) continue;
      std::vector<Index> stack{Index(s)};
      a.cls[s][size_t(k)] = next;
      while (!stack.empty()) {
        const Index v = stack.back();
        stack.pop_back();
        for (Index w : adj[size_t(v)])
          if (a.cls[size_t(w)][size_t(k)] < 0) a.cls[size_t(w)][size_t(k)] = next, stack.push_back(w);
      }
      ++next;
    }
  }
  return a;
}

struct Labelled {
  TetMesh mesh;
  PolycubeCharts charts;
};
Labelled label_shape(const char *shape, double h) {
  Labelled l;
  const Params params;
  l.mesh = build_tet_mesh(mesh_shape(shape, h), params, Progress());
  l.charts = label_polycube_charts(l.mesh, init_field(l.mesh, params, Progress()), h);
  return l;
}

// The fallback forced: in auto mode the tet split competes with it, and on these shapes wins.
Params fallback_forced() {
  Params p;
  p.block_method = int(BlockMethod::BoundaryPolycube);
  return p;
}

// A pipeline run that only the fallback meshes, with the independent checks printed and
// asserted: a valid, conforming block structure of positive hexes on the boundary.
HexMeshReport check_fallback(const char *name, double h, const PipelineRun &r, double max_volume_error) {
  if (r.status != Status::Ok) std::printf("  %s h %.3f: status %d: %s\n", name, h, int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  assert_int_equal(int(r.blocks.method), int(BlockMethod::BoundaryPolycube));
  const HexMeshReport c = check_hex_mesh(r.blocks, r.mesh);
  std::printf("  %-12s h %.3f  tets %d  blocks %d  corners %zu  hexes %zu  SJ min %.4f mean %.4f  volume error %.2e  "
              "boundary distance %.1e\n",
              name, h, r.mesh.num_tets(), r.blocks.num_blocks, r.blocks.topology.vertices.size(), r.blocks.hexes.size(),
              c.min_sj, c.mean_sj, c.volume_error, c.boundary_distance);
  if (!c.conformity.empty()) std::printf("  conformity: %s\n", c.conformity.c_str());
  if (!c.blocks.empty()) std::printf("  blocks: %s\n", c.blocks.c_str());
  assert_true(c.conformity.empty());
  assert_true(c.blocks.empty());
  assert_int_equal(c.class_mismatches, 0);
  assert_true(c.min_sj > 0);
  assert_true(std::abs(c.min_sj - r.blocks.min_scaled_jacobian) < 1e-9);
  assert_true(c.boundary_distance < 1e-3);
  assert_true(c.volume_error < max_volume_error);
  return c;
}

MeshInput hexme(const char *model, double h) {
  const std::string geo = shared_dir() + "/data/hexme/" + model + ".geo";
  const MeshInput in = mesh_geo_file(geo, h);
  if (in.xyz.empty()) print_message("skipped HexMe %s: %s not found\n", model, geo.c_str());
  return in;
}

}  // namespace

// A sphere: every triangle faces its label's direction, no node touches +k and -k, and the
// sphere's six caps are six charts, two per axis.
static void sphere_is_six_charts(void **) {
  const Labelled l = label_shape("sphere", 0.15);
  const PolycubeCharts &c = l.charts;
  std::printf("  sphere: %zu boundary triangles, %zu charts, %.0f%% of the area within 20 degrees of its label\n",
              l.mesh.boundary_tris.size(), c.chart_axis.size(), 100 * c.aligned_fraction);
  assert_int_equal(c.chart_axis.size(), 6);
  std::array<int, 3> per_axis{{0, 0, 0}};
  for (int k : c.chart_axis) ++per_axis[size_t(k)];
  for (int k = 0; k < 3; ++k) assert_int_equal(per_axis[size_t(k)], 2);
  for (size_t b = 0; b < l.mesh.boundary_tris.size(); ++b) {
    const auto &t = l.mesh.boundary_tris[b];
    const Vec3 n = (l.mesh.points[size_t(t[1])] - l.mesh.points[size_t(t[0])])
                       .cross(l.mesh.points[size_t(t[2])] - l.mesh.points[size_t(t[0])])
                       .normalized();
    const int label = c.tri_label[b];
    const Vec3 d = c.frame.col(label / 2) * (label % 2 == 0 ? 1.0 : -1.0);
    assert_true(n.dot(d) > 0);
    assert_int_equal(c.chart_axis[size_t(c.tri_chart[b])], label / 2);
  }
  for (Index v = 0; v < l.mesh.num_nodes(); ++v) {
    std::array<int, 6> seen{};
    for (Index i = l.mesh.node_btri_offsets[size_t(v)]; i < l.mesh.node_btri_offsets[size_t(v) + 1]; ++i)
      seen[size_t(c.tri_label[size_t(l.mesh.node_btris[size_t(i)])])] = 1;
    for (int k = 0; k < 3; ++k) assert_false(seen[size_t(2 * k)] && seen[size_t(2 * k + 1)]);
  }
}

// After the refinement no inner edge joins two nodes that one axis's charts flatten together,
// every tet is positive and the volume is unchanged (only midpoints of inner edges and
// centroids of boundary triangles were added), and each split triangle added two. The shapes
// have both kinds: a coarse sphere's caps span chords, the slanted hole's wall crosses
// polycube corners.
static void refinement_leaves_no_flattened_chord(void **) {
  int chords_seen = 0, corners_seen = 0;
  for (const auto &shape : {std::make_pair("sphere", 0.3), std::make_pair("slanted_hole", 0.12)}) {
    const Labelled l = label_shape(shape.first, shape.second);
    const PolycubeRefinement r = refine_for_polycube(l.mesh, l.charts.tri_chart, l.charts.chart_axis);
    const AxisClasses before = axis_classes(l.mesh, l.charts.tri_chart, l.charts.chart_axis);
    const AxisClasses after = axis_classes(r.mesh, r.tri_chart, l.charts.chart_axis);
    auto chords = [](const TetMesh &m, const AxisClasses &a) {
      int n = 0;
      for (size_t e = 0; e < m.edges.size(); ++e) {
        if (m.edge_boundary_tris[e][0] >= 0) continue;
        const auto &cu = a.cls[size_t(m.edges[e][0])], &cv = a.cls[size_t(m.edges[e][1])];
        for (int k = 0; k < 3; ++k)
          if (cu[size_t(k)] >= 0 && cu[size_t(k)] == cv[size_t(k)]) {
            ++n;
            break;
          }
      }
      return n;
    };
    double vol0 = 0, vol1 = 0;
    for (const auto &t : l.mesh.tets) vol0 += signed_volume(l.mesh.points, t);
    for (const auto &t : r.mesh.tets) {
      const double v = signed_volume(r.mesh.points, t);
      assert_true(v > 0);
      vol1 += v;
    }
    const int c0 = chords(l.mesh, before), c1 = chords(r.mesh, after);
    std::printf("  %s h %.2f: %d chords, %d corner triangles split; after: %d chords, %zu -> %zu boundary "
                "triangles, volume %.6f -> %.6f\n",
                shape.first, shape.second, c0, int(r.num_corner_triangles), c1, l.mesh.boundary_tris.size(),
                r.mesh.boundary_tris.size(), vol0, vol1);
    assert_int_equal(r.num_chords, c0);
    assert_int_equal(c1, 0);
    assert_int_equal(r.mesh.boundary_tris.size(), l.mesh.boundary_tris.size() + 2 * size_t(r.num_corner_triangles));
    assert_true(std::abs(vol1 - vol0) < 1e-12 * vol0);
    chords_seen += c0;
    corners_seen += int(r.num_corner_triangles);
  }
  assert_true(chords_seen > 0);
  assert_true(corners_seen > 0);
}

// An inner edge asked for (as where a map still folds) is split at its midpoint: one node
// more, every tet around the edge in two, the volume and the boundary unchanged.
static void refinement_splits_edges_asked_for(void **) {
  const TetMesh mesh = build_tet_mesh(structured_box_mesh(3, 3, 3, 3.0, 3.0, 3.0), Params(), Progress());
  const std::vector<Index> tri_chart(mesh.boundary_tris.size(), 0);
  const std::vector<int> chart_axis{-1};  // one unconstrained chart: no chord, no corner triangle
  const Index a = 1 + 4 * (1 + 4 * 1), b = 2 + 4 * (2 + 4 * 2);  // nodes (1,1,1), (2,2,2): a Kuhn diagonal
  int around = 0;
  for (const auto &t : mesh.tets)
    around += std::count(t.begin(), t.end(), a) && std::count(t.begin(), t.end(), b);
  const PolycubeRefinement r = refine_for_polycube(mesh, tri_chart, chart_axis, {{{a, b}}});
  double vol0 = 0, vol1 = 0;
  for (const auto &t : mesh.tets) vol0 += signed_volume(mesh.points, t);
  for (const auto &t : r.mesh.tets) {
    const double v = signed_volume(r.mesh.points, t);
    assert_true(v > 0);
    vol1 += v;
  }
  std::printf("  edge (1,1,1)-(2,2,2): %d tets around it; %zu -> %zu tets\n", around, mesh.tets.size(), r.mesh.tets.size());
  assert_int_equal(around, 6);
  assert_int_equal(r.num_chords, 1);
  assert_int_equal(r.mesh.num_nodes(), mesh.num_nodes() + 1);
  assert_int_equal(r.mesh.tets.size(), mesh.tets.size() + size_t(around));
  assert_int_equal(r.mesh.boundary_tris.size(), mesh.boundary_tris.size());
  assert_true(std::abs(vol1 - vol0) < 1e-12 * vol0);
}

// A node of a grid pushed through its neighbours folds the tets around it; the untangling
// turns them right side up with the boundary fixed (every triangle's axis -1), and a map with
// no fold is left exactly as it was.
static void untangling_unfolds_a_pushed_node(void **) {
  const TetMesh mesh = build_tet_mesh(structured_box_mesh(4, 4, 4, 4.0, 4.0, 4.0), Params(), Progress());
  std::vector<Vec3> uvw = mesh.points;
  const std::vector<int> fixed(mesh.boundary_tris.size(), -1);
  const std::vector<Vec3> untouched = uvw;
  assert_int_equal(untangle_param_map(mesh, fixed, uvw), 0);
  assert_true(uvw == untouched);

  const Index centre = 2 + 5 * (2 + 5 * 2);
  uvw[size_t(centre)] += Vec3(1.6, 1.3, 0.0);
  int folded = 0;
  for (const auto &t : mesh.tets) folded += signed_volume(uvw, t) <= 0;
  const Index left = untangle_param_map(mesh, fixed, uvw);
  int after = 0;
  for (const auto &t : mesh.tets) after += signed_volume(uvw, t) <= 0;
  std::printf("  grid 4^3 cells: %d tets folded by the push, %d after untangling (reported %d); node at (%.3f %.3f %.3f)\n",
              folded, after, int(left), uvw[size_t(centre)].x(), uvw[size_t(centre)].y(), uvw[size_t(centre)].z());
  assert_true(folded > 0);
  assert_int_equal(after, 0);
  assert_int_equal(left, 0);
  for (const auto &t : mesh.boundary_tris)
    for (Index v : t) assert_true(uvw[size_t(v)] == untouched[size_t(v)]);
}

// A structured box's one block padded: 6 padding blocks (one per boundary face), a layer of
// 2 (nx ny + ny nz + nz nx) hexes, every hex positive, a valid structure (block_topology and the
// independent check_blocks), and the boundary where it was.
static void padding_adds_a_block_per_boundary_face(void **) {
  Params p;
  p.hex_size = 0.25;
  const PipelineRun r = run_pipeline(structured_box_mesh(4, 4, 4, 1.0, 1.0, 1.0), p);
  assert_int_equal(int(r.status), int(Status::Ok));
  assert_int_equal(r.blocks.num_blocks, 1);
  const size_t hexes = r.blocks.hexes.size();  // 4 x 4 x 4
  assert_int_equal(hexes, 64);
  BlockMeshResult padded = r.blocks;
  pad_boundary(padded, 0.1);
  const HexMeshReport c = check_hex_mesh(padded, r.mesh);
  const BlockTopology topo = block_topology(padded);
  std::printf("  box 4^3 padded: %d blocks, %zu hexes, %zu block faces (%d inner), SJ min %.4f mean %.4f, volume "
              "error %.1e\n",
              padded.num_blocks, padded.hexes.size(), topo.face_corners.size(), topo.num_inner_faces(), c.min_sj,
              c.mean_sj, c.volume_error);
  assert_int_equal(padded.num_blocks, 7);
  assert_int_equal(padded.hexes.size(), hexes + 6 * 16);
  assert_true(c.conformity.empty());
  assert_true(c.blocks.empty());
  assert_int_equal(c.class_mismatches, 0);
  assert_true(c.min_sj > 0.5);  // the corner hexes of the layer: 45-degree edges
  assert_true(c.volume_error < 1e-12);
  assert_int_equal(topo.face_corners.size(), 7 * 6 - (6 + 4 * 6 / 2));  // 6 inner faces, 12 between padding blocks
  assert_int_equal(topo.num_inner_faces(), 6 + 12);
  assert_int_equal(padded.num_inner_block_faces, 18);
  assert_int_equal(padded.num_boundary_block_faces, 6);
  for (size_t v = 0; v < r.blocks.nodes.size(); ++v)
    if (int(r.blocks.node_class[v]) >= int(HexNodeClass::Surface)) assert_true(padded.nodes[v] == r.blocks.nodes[v]);
}

// The cube with a hole at 45 degrees from its top face to a side face: no sweep, no stepped
// extrusion, no cell complex (test_sweep_blocks says why): the fallback meshes it.
static void slanted_hole_is_a_boundary_polycube(void **) {
  const double h = 0.12;
  check_fallback("slanted_hole", h, run_pipeline(mesh_shape("slanted_hole", h), fallback_forced()), 0.01);
}

// HexMe s05, a hemisphere on a cube, whose graph has lines turning from valence 3 to 5 inside
// the volume: 10 blocks (the cube's 3 x 3 under the hemisphere's box) at h and at 2h/3.
static void hexme_cube_sphere_is_ten_blocks(void **) {
  for (double h : {0.15, 0.1}) {
    const MeshInput in = hexme("s05o_cube_sphere", h);
    if (in.xyz.empty()) skip();
    const PipelineRun r = run_pipeline(in, fallback_forced());
    check_fallback("s05", h, r, 0.01);
    assert_int_equal(r.blocks.num_blocks, 10);
  }
}

// HexMe s06, a dodecahedron (6 valence-5 lines bounding no cell): one block at h 0.25 and
// 0.12, the cube flattened onto it (at 0.12 its plain polycube map folds at the vertices, and
// three rounds as rigid as possible spread the bending). Its volume error is larger than a sweep's: its edges lie inside
// block faces (two faces per chart), which the hexes cut.
static void hexme_dodecahedron_is_one_block(void **) {
  for (double h : {0.25, 0.12}) {
    const MeshInput in = hexme("s06o_dodecahedron", h);
    if (in.xyz.empty()) skip();
    const PipelineRun r = run_pipeline(in, fallback_forced());
    check_fallback("s06", h, r, 0.02);
    assert_int_equal(r.blocks.num_blocks, 1);
  }
}

// HexMe s08, two crossed cylinders of radii 0.2 and 0.1: 11 blocks at h 0.075 and 0.05. The
// thin cylinder is 4 hexes around there, whose chords cut 2-3% of its volume.
static void hexme_crossed_cylinders_is_eleven_blocks(void **) {
  for (double h : {0.075, 0.05}) {
    const MeshInput in = hexme("s08o_cross_cyls_dr", h);
    if (in.xyz.empty()) skip();
    const PipelineRun r = run_pipeline(in, fallback_forced());
    check_fallback("s08", h, r, 0.04);
    assert_int_equal(r.blocks.num_blocks, 11);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sphere_is_six_charts),
      cmocka_unit_test(refinement_leaves_no_flattened_chord),
      cmocka_unit_test(refinement_splits_edges_asked_for),
      cmocka_unit_test(untangling_unfolds_a_pushed_node),
      cmocka_unit_test(padding_adds_a_block_per_boundary_face),
      cmocka_unit_test(slanted_hole_is_a_boundary_polycube),
      cmocka_unit_test(hexme_cube_sphere_is_ten_blocks),
      cmocka_unit_test(hexme_dodecahedron_is_one_block),
      cmocka_unit_test(hexme_crossed_cylinders_is_eleven_blocks),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
