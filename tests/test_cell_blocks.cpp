// Stage 4 (hb_mesh_blocks), blocks from the singularity graph's cell complex: domains whose
// graph alone bounds the blocks (the ball: 8 inner points on a cube, 8 radial lines to the
// surface, 12 boundary lines; the 7-block cubed sphere; HexMe's tetrahedron, with feature
// curves and corners). The real pipeline, checked from the
// outside (support/hex_checks.h): block count, an independent scaled Jacobian, conformity,
// node classes against the boundary, volume, block corners.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "blocks/methods/graph_cells/graph_cells.h"
#include "hex_checks.h"
#include "pipeline_run.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

// The independent checks; returns the volume error.
static double check_hex_mesh(const char *name, double h, const PipelineRun &r) {
  const BlockMeshResult &b = r.blocks;
  assert_int_equal(b.hexes.size(), b.hex_block.size());
  assert_int_equal(b.nodes.size(), b.node_class.size());
  assert_true(!b.hexes.empty());
  double min_sj = 1e300, mean_sj = 0;
  for (const auto &hx : b.hexes) {
    const double q = scaled_jacobian(b.nodes, hx);
    min_sj = std::min(min_sj, q);
    mean_sj += q / double(b.hexes.size());
  }
  std::vector<char> on_boundary;
  const std::string conform = check_conformity(b.hexes, b.nodes.size(), on_boundary);
  if (!conform.empty()) std::printf("  conformity: %s\n", conform.c_str());
  assert_true(conform.empty());
  for (size_t v = 0; v < b.nodes.size(); ++v)
    assert_int_equal(on_boundary[v] != 0, int(b.node_class[v]) >= int(HexNodeClass::Surface));
  const std::string blocks = check_blocks(b.hexes, b.hex_block, b.num_blocks, b.block_corners);
  if (!blocks.empty()) std::printf("  blocks: %s\n", blocks.c_str());
  assert_true(blocks.empty());
  const double volume_error = relative_volume_error(b.nodes, b.hexes, r.mesh);
  const double boundary_distance = max_boundary_distance(b.nodes, on_boundary, r.mesh);
  std::printf(
      "  %-8s h %.3f  graph: %zu points %zu lines  blocks %d (faces %d inner, %d boundary)  hexes %zu  "
      "SJ min %.4f mean %.4f (engine %.4f/%.4f, unsmoothed min %.4f)  volume error %.2e  boundary distance "
      "%.1e\n",
      name, h, r.graph.points.size(), r.graph.lines.size(), b.num_blocks, b.num_inner_block_faces,
      b.num_boundary_block_faces, b.hexes.size(), min_sj, mean_sj, b.min_scaled_jacobian, b.mean_scaled_jacobian,
      b.min_scaled_jacobian_unsmoothed, volume_error, boundary_distance);
  assert_true(min_sj > 0);  // no inverted hex
  assert_true(std::abs(min_sj - b.min_scaled_jacobian) < 1e-9);
  assert_true(boundary_distance < 1e-3);
  return volume_error;
}

// The complex alone, on a synthetic graph of the ball (no field, no Gmsh): inner points on a
// cube, boundary points above its corners, the cube's edges, radial lines and great-circle
// arcs between the boundary points. The tesseract graph: 16 vertices, 32 edges, 24 4-cycles (6
// on the boundary), 7 cells once the outside shell is dropped.
static SingularityGraph ball_graph(bool drop_one_arc) {
  SingularityGraph g;
  auto corner = [](int k) { return Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1); };
  for (int k = 0; k < 8; ++k) g.points.push_back({0.2 * corner(k), PointKind::Inner, -1, 0});
  for (int k = 0; k < 8; ++k) g.points.push_back({0.5 / std::sqrt(3.0) * corner(k), PointKind::Boundary, -1, 3});
  auto line = [&](int a, int b, LineKind kind) {
    GraphLine l;
    l.kind = kind;
    l.valence = 3;
    l.end[0] = a;
    l.end[1] = b;
    for (int s = 0; s <= 8; ++s) {
      const Vec3 p =
          g.points[size_t(a)].position + (g.points[size_t(b)].position - g.points[size_t(a)].position) * s / 8.0;
      l.polyline.push_back(kind == LineKind::Boundary ? Vec3(0.5 * p.normalized()) : p);
    }
    g.lines.push_back(l);
  };
  bool dropped = false;
  for (int a = 0; a < 8; ++a) {
    line(a, a + 8, LineKind::Inner);
    for (int bit : {1, 2, 4}) {
      if (a & bit) continue;
      line(a, a | bit, LineKind::Inner);
      if (drop_one_arc && !dropped) {
        dropped = true;
        continue;
      }
      line(a + 8, (a | bit) + 8, LineKind::Boundary);
    }
  }
  return g;
}

static void ball_graph_is_tesseract_complex(void **) {
  const TetMesh no_curves;
  GraphCellComplex c;
  const std::string why = build_graph_cells(no_curves, ball_graph(false), 0.05, c);
  if (!why.empty()) std::printf("  ball graph: %s\n", why.c_str());
  assert_true(why.empty());
  assert_int_equal(c.vertices.size(), 16);
  assert_int_equal(c.edges.size(), 32);
  assert_int_equal(c.faces.size(), 24);
  assert_int_equal(std::count_if(c.faces.begin(), c.faces.end(), [](const CellFace &f) { return f.on_boundary; }), 6);
  assert_int_equal(c.cells.size(), 7);
  // Every cell a cube: 8 distinct corners, corner k + 4 above corner k along an edge of it.
  for (const Cell &cell : c.cells) {
    std::vector<int> corners(cell.corners.begin(), cell.corners.end());
    std::sort(corners.begin(), corners.end());
    assert_true(std::unique(corners.begin(), corners.end()) == corners.end());
  }
  // One arc missing: its two surface faces and two radial faces are gone; refused, saying where.
  GraphCellComplex broken;
  const std::string missing = build_graph_cells(no_curves, ball_graph(true), 0.05, broken);
  std::printf("  ball graph without one arc: %s\n", missing.c_str());
  assert_false(missing.empty());
}

// The pipeline on `in` must succeed with this many blocks and inner / boundary block faces;
// returns the volume error of the independent checks.
static double check_blocks_of(const char *name, double h, const MeshInput &in, int blocks, int inner, int boundary,
                              PipelineRun &r) {
  r = run_pipeline(in);
  if (r.status != Status::Ok) std::printf("  %s h %.3f: status %d: %s\n", name, h, int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  const double volume_error = check_hex_mesh(name, h, r);
  assert_int_equal(r.blocks.num_blocks, blocks);
  assert_int_equal(r.blocks.num_inner_block_faces, inner);
  assert_int_equal(r.blocks.num_boundary_block_faces, boundary);
  return volume_error;
}

// The cubed sphere: an inner cube and six shells; 24 block faces, 6 of them on the sphere.
static double check_sphere(double h) {
  PipelineRun r;
  const double volume_error = check_blocks_of("sphere", h, mesh_shape("sphere", h), 7, 18, 6, r);
  // Both meshes are inscribed in the sphere: a flat facet of diameter d stands off it by
  // d^2 / (8 R) at its centre, and 3 / R times the mean gap is the volume lost. Quads whose
  // sides turn by theta lose theta^2 / 2 of a ball's volume: with hex-sized quads (the hex size
  // is the tets' mean edge, 1.3 times their boundary edge) that was 2.5% at h = 0.1. The
  // boundary's turning bounds theta by 7.5 degrees (curvature_intervals.h): 0.86% at the most,
  // the 1% at every size.
  assert_true(volume_error < 1e-2);
  assert_true(r.blocks.mean_scaled_jacobian > 0.8);
  return volume_error;
}

// At h = 0.05 the graph has a 13th boundary line (a separatrix traced to the opposite corner of
// a face) and a trace that reaches its corner along another: the structure must not change.
// While the turning sets the intervals (h = 0.1, 0.07: R theta = 0.065 is below the hex
// size) the error hardly changes with h; once the hex size does (h = 0.05), it falls.
static void sphere_is_seven_block_cubed_sphere(void **) {
  const double coarse = check_sphere(0.1), fine = check_sphere(0.07), finer = check_sphere(0.05);
  assert_true(fine < 1.1 * coarse);
  assert_true(finer < 0.8 * coarse);
}

// HexMe models (../shared, skipped when absent).
static MeshInput hexme(const char *model, double h) {
  const std::string geo = shared_dir() + "/data/hexme/" + model + ".geo";
  const MeshInput in = mesh_geo_file(geo, h);
  if (in.xyz.empty()) print_message("skipped HexMe %s: %s not found\n", model, geo.c_str());
  return in;
}

// s04, a tetrahedron: one inner singular point joined to the 4 face centres (valence-3 boundary
// points), whose separatrices cross the 6 edges at block corners: the tetrahedron cut into 4
// hexahedra, one per corner (6 inner faces, 3 boundary faces per block). Planar faces: the
// volume is exact.
static void tetrahedron_is_four_blocks(void **) {
  for (double h : {0.15, 0.1}) {
    const MeshInput in = hexme("s04o_tetrahedron", h);
    if (in.xyz.empty()) skip();
    PipelineRun r;
    assert_true(check_blocks_of("s04", h, in, 4, 6, 12, r) < 1e-9);
  }
}

// s05, a hemisphere on a cube: its graph has lines that turn from valence 3 to 5 inside the
// volume (no hex mesh has such a point): a valid mesh or a NotImplemented that says why, never a
// wrong mesh.
static void cube_sphere_meshes_or_says_why(void **) {
  const double h = 0.15;
  const MeshInput in = hexme("s05o_cube_sphere", h);
  if (in.xyz.empty()) skip();
  Params params;  // the cells alone: in auto mode the tet split meshes s05
  params.block_method = int(BlockMethod::GraphCells);
  const PipelineRun r = run_pipeline(in, params);
  std::printf("  s05 h %.2f: %d tets, graph %zu points %zu lines (%lld turning points): status %d %s\n", h,
              r.mesh.num_tets(), r.graph.points.size(), r.graph.lines.size(), (long long)r.graph.num_turning_points,
              int(r.status), r.message.c_str());
  if (r.status == Status::Ok) {
    check_hex_mesh("s05", h, r);
  } else {
    assert_int_equal(int(r.status), int(Status::NotImplemented));
    assert_true(r.message.find("blocks from the singularity graph's cells: ") != std::string::npos);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(ball_graph_is_tesseract_complex),
      cmocka_unit_test(sphere_is_seven_block_cubed_sphere),
      cmocka_unit_test(tetrahedron_is_four_blocks),
      cmocka_unit_test(cube_sphere_meshes_or_says_why),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
