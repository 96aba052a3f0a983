// The general route of last resort: every tet split into four convex hex blocks, meshed by the
// hex mesher of block structures. Checked independently (support/hex_checks.h): block and hex
// counts from the tet mesh's own counts, conformity, no inverted hex, the tets' volume, three
// boundary quads on every boundary triangle, two hex edges on every feature edge, and the
// interval counts of a finer hex size shared across every block face.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/hexing/optimize_hex_shapes.h"
#include "blocks/structure/feature_fidelity.h"
#include "blocks/methods/tet_split/tet_split_blocks.h"
#include "blocks/methods/tet_split/tet_split_structure.h"
#include "core/error.h"
#include "mesh/tet_mesh.h"
#include "hex_checks.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

TetMesh box_mesh(int n, double edge) {
  return build_tet_mesh(structured_box_mesh(n, n, n, edge, edge, edge), Params(), Progress());
}

// The quads of the hexes that lie in one hex only, with each quad's 4 nodes.
std::vector<std::array<Index, 4>> boundary_quads(const BlockMeshResult &b) {
  std::map<std::array<Index, 4>, int> count;
  for (const auto &h : b.hexes)
    for (int f = 0; f < 6; ++f) ++count[face_key(h, f)];
  std::vector<std::array<Index, 4>> quads;
  for (const auto &kv : count)
    if (kv.second == 1) quads.push_back(kv.first);
  return quads;
}

// Hex edges whose two nodes lie on one feature edge of the tet mesh (collinear with it,
// between its ends).
size_t hex_edges_on_feature_edges(const BlockMeshResult &b, const TetMesh &mesh) {
  std::set<std::array<Index, 2>> edges;
  static constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                        {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto &h : b.hexes)
    for (const auto &e : kEdges) edges.insert({std::min(h[e[0]], h[e[1]]), std::max(h[e[0]], h[e[1]])});
  size_t on = 0;
  for (const auto &e : edges) {
    const Vec3 &p = b.nodes[size_t(e[0])], &q = b.nodes[size_t(e[1])];
    for (Index f = 0; f < mesh.num_edges(); ++f) {
      if (mesh.edge_curve[size_t(f)] < 0) continue;
      const Vec3 &a = mesh.points[size_t(mesh.edges[size_t(f)][0])], &c = mesh.points[size_t(mesh.edges[size_t(f)][1])];
      const double len = (c - a).norm();
      const auto off = [&](const Vec3 &x) { return ((x - a).cross(c - a)).norm() / len; };
      const auto along = [&](const Vec3 &x) { return (x - a).dot(c - a) / (len * len); };
      if (off(p) < 1e-12 && off(q) < 1e-12 && along(p) > -1e-12 && along(p) < 1 + 1e-12 && along(q) > -1e-12 &&
          along(q) < 1 + 1e-12) {
        ++on;
        break;
      }
    }
  }
  return on;
}

double tet_volume(const TetMesh &mesh) {
  double v = 0;
  for (const auto &t : mesh.tets) {
    const Vec3 &a = mesh.points[size_t(t[0])];
    v += (mesh.points[size_t(t[1])] - a).dot((mesh.points[size_t(t[2])] - a).cross(mesh.points[size_t(t[3])] - a)) / 6.0;
  }
  return v;
}

double mesh_volume(const BlockMeshResult &b) {
  double v = 0;
  for (const auto &h : b.hexes) v += hex_volume(b.nodes, h);
  return v;
}

size_t num_feature_edges(const TetMesh &mesh) {
  return size_t(std::count_if(mesh.edge_curve.begin(), mesh.edge_curve.end(), [](Index c) { return c >= 0; }));
}

// A conforming mesh of valid blocks, its node classes right, of the tets' volume, with its
// boundary nodes on the tets' (plane) boundary.
void assert_valid_on_planar_boundary(const HexMeshReport &c, double min_sj) {
  assert_string_equal(c.conformity.c_str(), "");
  assert_string_equal(c.blocks.c_str(), "");
  assert_int_equal(c.class_mismatches, 0);
  assert_true(c.min_sj > min_sj);
  assert_true(c.volume_error < 1e-12);
  assert_true(c.boundary_distance < 1e-12);
}

}  // namespace

// A 3^3 Kuhn box (162 tets): 4 blocks and, at the default hex size, 4 hexes per tet; every
// boundary triangle carries 3 quads, every feature edge 2 hex edges; the tets' volume.
static void box_splits_into_four_hexes_per_tet(void **) {
  const TetMesh mesh = box_mesh(3, 1.0);
  const BlockStructure s = tet_split_structure(mesh);
  assert_int_equal(s.num_blocks(), 4 * mesh.num_tets());
  assert_int_equal(s.num_corners(), mesh.num_nodes() + mesh.num_edges() + mesh.num_faces() + mesh.num_tets());
  const BlockMeshResult b = mesh_tet_split_blocks(mesh, mesh.mean_edge_length, Progress());
  const HexMeshReport c = check_hex_mesh(b, mesh);
  std::printf("  box 3^3: %d tets -> %d blocks, %zu hexes, SJ %.3f / %.3f, volume error %.1e\n", mesh.num_tets(),
              b.num_blocks, b.hexes.size(), c.min_sj, c.mean_sj, c.volume_error);
  assert_int_equal(int(b.method), int(BlockMethod::TetSplit));
  assert_int_equal(b.num_blocks, 4 * mesh.num_tets());
  assert_int_equal(b.hexes.size(), size_t(4 * mesh.num_tets()));
  assert_valid_on_planar_boundary(c, 0.2);
  assert_int_equal(boundary_quads(b).size(), 3 * mesh.boundary_tris.size());
  assert_int_equal(num_feature_edges(mesh), 12 * 3);
  assert_int_equal(hex_edges_on_feature_edges(b, mesh), 2 * num_feature_edges(mesh));
  assert_int_equal(b.num_boundary_block_faces, int(3 * mesh.boundary_tris.size()));
}

// A hex size below the tets' half edges: more than one interval on some classes of block
// edges, and the block grids still conform across every block face (no duplicated node, no
// hanging one), keep the volume and the boundary.
static void finer_hex_size_keeps_the_grid_conforming(void **) {
  const TetMesh mesh = box_mesh(2, 1.0);
  Params params;
  params.hex_size = 0.12;
  const BlockMeshResult b = mesh_tet_split_blocks(mesh, params.hex_size, Progress());
  const HexMeshReport c = check_hex_mesh(b, mesh);
  std::printf("  box 2^3 at hex size %.2f: %d blocks, %zu hexes, SJ %.3f / %.3f, volume error %.1e\n",
              params.hex_size, b.num_blocks, b.hexes.size(), c.min_sj, c.mean_sj, c.volume_error);
  assert_true(b.hexes.size() > size_t(4 * 2 * mesh.num_tets()));
  assert_valid_on_planar_boundary(c, 0.1);
}

// The engine itself (below the ABI's range check) on a box of edge 1e-81: the shape energy's
// corner volumes underflow, and the hexes keep the same shape as on the unit box instead of
// losing their nodes (the shape pass once handed back an empty node list, and the next pass
// read past it).
static void tiny_box_meshes_as_the_unit_one(void **) {
  const TetMesh unit = box_mesh(1, 1.0), tiny = box_mesh(1, 1e-81);
  const BlockMeshResult a = mesh_tet_split_blocks(unit, unit.mean_edge_length, Progress());
  const BlockMeshResult b = mesh_tet_split_blocks(tiny, tiny.mean_edge_length, Progress());
  std::printf("  box of edge 1e-81: %zu hexes, SJ min %.3f (unit box %zu, %.3f)\n", b.hexes.size(),
              b.min_scaled_jacobian, a.hexes.size(), a.min_scaled_jacobian);
  assert_int_equal(b.nodes.size(), a.nodes.size());
  assert_int_equal(b.hexes.size(), a.hexes.size());
  assert_true(std::abs(b.min_scaled_jacobian - a.min_scaled_jacobian) < 1e-6);
}

// A ball (radius 0.5) inside a box, as two volumes: the tet split puts the points of the
// interface on the smooth surface through its vertices (interface_points.h), as it does on the
// boundary, so the interface's hex nodes lie far nearer the sphere than on the tets' facets, and
// they are pinned there: shared by both sides, no hex crossing the sphere.
static void curved_interface_follows_the_sphere(void **) {
  TetMesh mesh = build_tet_mesh(mesh_shape("ball_in_box", 0.25, false), Params(), Progress());
  mesh.tet_volume.assign(size_t(mesh.num_tets()), 1);
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    bool inside = true;  // the ball's tets have every vertex on or inside the sphere
    for (Index v : mesh.tets[size_t(t)]) inside = inside && mesh.points[size_t(v)].norm() < 0.5 + 1e-9;
    if (inside) mesh.tet_volume[size_t(t)] = 2;
  }
  mesh.num_volumes = 2;
  double worst[2] = {0, 0}, mean[2] = {0, 0};
  for (int lift = 0; lift < 2; ++lift) {
    BlockMeshResult out;
    mesh_block_structure(mesh, tet_split_structure(mesh, lift == 1), mesh.mean_edge_length, false, Progress(), out);
    size_t pinned = 0;
    for (size_t v = 0; v < out.nodes.size(); ++v)
      if (is_pinned(out, v)) {
        const double off = std::abs(out.nodes[v].norm() - 0.5);
        worst[lift] = std::max(worst[lift], off), mean[lift] += off, ++pinned;
      }
    mean[lift] /= double(std::max<size_t>(pinned, 1));
    std::printf("  ball in box, interface %s: %zu pinned nodes, %.2e off the sphere on average, at most %.2e, SJ "
                "min %.3f\n",
                lift ? "lifted" : "on the facets", pinned, mean[lift], worst[lift], out.min_scaled_jacobian);
    assert_true(pinned > 100);
    assert_true(out.min_scaled_jacobian > 0);
  }
  assert_true(mean[1] < 0.2 * mean[0]);  // measured 9.2e-4 against 1.1e-2
  assert_true(worst[1] < 0.5 * worst[0]);  // 1.0e-2 against 3.0e-2
}

// A box inside a box, as two volumes: the interface's faces are planar and meet at creases,
// which the smooth surface must not round off: every interface node stays on the inner box's
// faces (an edge's midpoint near a crease would otherwise be lifted by about its length / 16).
static void creased_interface_stays_planar(void **) {
  TetMesh mesh = build_tet_mesh(mesh_shape("box_in_box", 0.3, false), Params(), Progress());
  mesh.tet_volume.assign(size_t(mesh.num_tets()), 1);
  for (Index t = 0; t < mesh.num_tets(); ++t) {
    bool inside = true;
    for (Index v : mesh.tets[size_t(t)]) inside = inside && mesh.points[size_t(v)].cwiseAbs().maxCoeff() < 0.5 + 1e-9;
    if (inside) mesh.tet_volume[size_t(t)] = 2;
  }
  mesh.num_volumes = 2;
  BlockMeshResult out;
  mesh_block_structure(mesh, tet_split_structure(mesh, true), mesh.mean_edge_length, false, Progress(), out);
  size_t pinned = 0;
  double worst = 0;
  for (size_t v = 0; v < out.nodes.size(); ++v)
    if (is_pinned(out, v)) worst = std::max(worst, std::abs(out.nodes[v].cwiseAbs().maxCoeff() - 0.5)), ++pinned;
  std::printf("  box in box: %zu pinned nodes, at most %.1e off the inner box, SJ min %.3f\n", pinned, worst,
              out.min_scaled_jacobian);
  assert_true(pinned > 100);
  assert_true(worst < 1e-12);
  assert_true(out.min_scaled_jacobian > 0);
}

// A hex size that would ask for about 1e18 nodes is refused before anything is allocated.
static void huge_request_is_refused(void **) {
  const TetMesh mesh = box_mesh(1, 1.0);
  Params params;
  params.hex_size = 1e-6;
  try {
    (void)mesh_tet_split_blocks(mesh, params.hex_size, Progress());
    assert_true(false);  // no refusal
  } catch (const Error &e) {
    std::printf("  hex size 1e-6: %s\n", e.what());
    assert_int_equal(int(e.status()), int(Status::OutOfMemory));
    assert_true(std::string(e.what()).find("hex nodes") != std::string::npos);
  }
}

// A CAD shape with holes and curved surfaces (Gmsh, with its classification): every surface
// of the CAD carries hex faces, the volume is the tets', and the mesh is valid.
static void box_with_hole_keeps_every_surface(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("box_hole", 0.2), Params(), Progress());
  const BlockMeshResult b = mesh_tet_split_blocks(mesh, mesh.mean_edge_length, Progress());
  const HexMeshReport c = check_hex_mesh(b, mesh);
  std::printf("  box with a hole at 0.2: %d tets, %d surfaces -> %zu hexes, SJ %.3f / %.3f (before smoothing %.3f), "
              "volume error %.1e\n",
              mesh.num_tets(), mesh.num_surfaces, b.hexes.size(), c.min_sj, c.mean_sj,
              b.min_scaled_jacobian_unsmoothed, c.volume_error);
  assert_string_equal(c.conformity.c_str(), "");
  assert_int_equal(c.class_mismatches, 0);
  assert_true(c.min_sj > 0);
  assert_true(b.min_scaled_jacobian >= b.min_scaled_jacobian_unsmoothed);
  // The boundary points lie on the smooth surface through the nodes, nearer the CAD than the
  // facets: the hexes' volume is nearer the CAD's (1 - pi/16) than the tets'.
  const double cad = 1.0 - M_PI / 16.0, tets = tet_volume(mesh), hexes = mesh_volume(b);
  std::printf("  volume: CAD %.5f, tets %.5f, hexes %.5f\n", cad, tets, hexes);
  assert_true(std::abs(hexes - cad) < std::abs(tets - cad));
  assert_true(std::abs(hexes - cad) < 0.01 * cad);
  // Each boundary quad lies on (or, once its nodes slid, near) one boundary triangle: the
  // triangle nearest its centre says its surface.
  std::vector<int> quads_on_surface(size_t(mesh.num_surfaces), 0);
  for (const auto &q : boundary_quads(b)) {
    Vec3 centre = Vec3::Zero();
    for (Index v : q) centre += b.nodes[size_t(v)] / 4.0;
    double best = 1e300;
    Index surface = -1;
    for (size_t t = 0; t < mesh.boundary_tris.size(); ++t) {
      const auto &tri = mesh.boundary_tris[t];
      const double d = point_triangle_distance(centre, mesh.points[size_t(tri[0])], mesh.points[size_t(tri[1])],
                                               mesh.points[size_t(tri[2])]);
      if (d < best) best = d, surface = mesh.boundary_tri_surface[t];
    }
    // Off the facets by at most the sagitta of a quad on the curved hole (r 0.25, quads up to
    // a tet edge across).
    assert_true(best < 0.1 * mesh.mean_edge_length);
    ++quads_on_surface[size_t(surface)];
  }
  for (int s = 0; s < mesh.num_surfaces; ++s) assert_true(quads_on_surface[size_t(s)] > 0);
}

// The shape energy's gradient against central differences, on a split box whose inner nodes are
// moved off their places; and its value on a mesh of cubes, 3 per corner.
static void shape_energy_gradient_matches_differences(void **) {
  const TetMesh mesh = box_mesh(1, 1.0);
  BlockMeshResult b = mesh_tet_split_blocks(mesh, mesh.mean_edge_length, Progress());
  std::vector<Vec3> x = b.nodes;
  for (size_t v = 0; v < x.size(); ++v) x[v] += 0.01 * Vec3(std::sin(3.0 * double(v)), std::cos(5.0 * double(v)), std::sin(7.0 * double(v)));
  const double eps = 1e-4;
  std::vector<Vec3> grad;
  hex_shape_energy(b, x, eps, &grad);
  double worst = 0;
  for (size_t v = 0; v < x.size(); v += 7)
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      std::vector<Vec3> xp = x, xm = x;
      xp[v][k] += h, xm[v][k] -= h;
      const double fd = (hex_shape_energy(b, xp, eps, nullptr) - hex_shape_energy(b, xm, eps, nullptr)) / (2 * h);
      worst = std::max(worst, std::abs(fd - grad[v][k]) / std::max(1.0, std::abs(fd)));
    }
  std::printf("  shape energy: worst relative gradient error %.1e\n", worst);
  assert_true(worst < 1e-6);
  BlockMeshResult cube;
  cube.nodes = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0), Vec3(0, 0, 2), Vec3(2, 0, 2), Vec3(2, 2, 2), Vec3(0, 2, 2)};
  cube.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  assert_true(std::abs(hex_shape_energy(cube, cube.nodes, 1e-9, nullptr) - 24.0) < 1e-9);
}

// The feature count the dispatcher compares results by: the split of a box keeps its 8 corners
// and 36 feature edges; with the hex node on one corner moved a tenth of the box inwards, that
// corner and the feature edges beside it are lost.
static void feature_fidelity_counts_corners_and_curves(void **) {
  const TetMesh mesh = box_mesh(3, 1.0);
  BlockMeshResult b = mesh_tet_split_blocks(mesh, mesh.mean_edge_length, Progress());
  const FeatureFidelity kept = feature_fidelity(mesh, b);
  std::printf("  box split: corners %d/%d, feature edges %d/%d\n", kept.corners_kept, kept.corners,
              kept.feature_edges_kept, kept.feature_edges);
  assert_int_equal(kept.corners, 8);
  assert_int_equal(kept.feature_edges, 36);
  assert_true(kept.all_kept());
  for (Vec3 &x : b.nodes)
    if (x.norm() < 1e-12) x = Vec3(0.1, 0.1, 0.1);
  const FeatureFidelity moved = feature_fidelity(mesh, b);
  std::printf("  one corner moved: corners %d/%d, feature edges %d/%d\n", moved.corners_kept, moved.corners,
              moved.feature_edges_kept, moved.feature_edges);
  assert_int_equal(moved.corners_kept, 7);
  assert_true(moved.feature_edges_kept < 36);
  assert_false(moved.all_kept());
}

// A hex size a third of the tets': the grid nodes inside the boundary block edges and faces go
// onto the smooth surface and curves, not onto the chords and Coons patches between the block
// corners. On the cylinder (r = 0.5) at h = 0.25 the chords lie up to about h^2/(8r) = 0.016
// inside the side; the flat split (every point on the facets, as on a fold) is the baseline.
// The nodes on the circles stay on them (within the Hermite segments' error), though the
// worst-hex pass slides them along.
static void finer_grid_follows_the_curved_boundary(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("cylinder", 0.25), Params(), Progress());
  const double hex_size = mesh.mean_edge_length / 3;
  double worst[2] = {0, 0}, curve_off[2] = {0, 0};
  int side_nodes = 0, curve_nodes = 0;
  for (const bool lift : {true, false}) {
    BlockMeshResult b;
    mesh_block_structure(mesh, tet_split_structure(mesh, lift), hex_size, lift, Progress(), b);
    const HexMeshReport c = check_hex_mesh(b, mesh);
    assert_string_equal(c.conformity.c_str(), "");
    assert_true(c.min_sj > 0);
    side_nodes = 0;
    for (size_t v = 0; v < b.nodes.size(); ++v) {
      const Vec3 &x = b.nodes[v];
      const double r = std::hypot(x[0], x[1]);
      if (b.node_class[v] == HexNodeClass::Curve && r > 0.4) {  // on a circle, though it may slide
        curve_off[lift ? 0 : 1] = std::max({curve_off[lift ? 0 : 1], std::abs(r - 0.5), std::min(std::abs(x[2]), std::abs(x[2] - 1))});
        ++curve_nodes;
      }
      if (b.node_class[v] < HexNodeClass::Surface || r < 0.4 || x[2] < 1e-9 || x[2] > 1 - 1e-9) continue;
      worst[lift ? 0 : 1] = std::max(worst[lift ? 0 : 1], std::abs(r - 0.5));
      ++side_nodes;
    }
    std::printf("  cylinder at %.3f, hexes %.3f, %s: %zu hexes, SJ %.3f / %.3f, %d side nodes, largest |r - 0.5| %.2e\n",
                mesh.mean_edge_length, hex_size, lift ? "on the smooth boundary" : "on the facets", b.hexes.size(),
                c.min_sj, c.mean_sj, side_nodes, worst[lift ? 0 : 1]);
  }
  std::printf("  circle nodes: %d, largest distance off the circles %.2e (on the facets %.2e)\n", curve_nodes / 2,
              curve_off[0], curve_off[1]);
  assert_true(side_nodes > 500);
  assert_true(worst[1] > 5e-3);
  assert_true(worst[0] < 0.2 * worst[1]);
  assert_true(curve_nodes > 100);
  assert_true(curve_off[0] < 0.2 * worst[1]);
}

// The quarter bend (tube radii 0.15 < r < 0.3 about a quarter circle of radius 1) at h = 0.35:
// so coarse that the smooth boundary folds a block. The split then takes the points around the
// fold back onto the facets and keeps the rest lifted: valid, and its volume nearer the CAD's
// (pi^2/2 (0.3^2 - 0.15^2)) than the split with every point on the facets.
static void fold_goes_flat_only_around_it(void **) {
  const TetMesh mesh = build_tet_mesh(mesh_shape("quarter_bend", 0.35), Params(), Progress());
  BlockMeshResult lifted;
  bool folds = false;
  try {
    mesh_block_structure(mesh, tet_split_structure(mesh, true), mesh.mean_edge_length, true, Progress(), lifted);
  } catch (const Error &e) {
    folds = e.status() == Status::Blocks;
  }
  assert_true(folds);
  const BlockMeshResult b = mesh_tet_split_blocks(mesh, mesh.mean_edge_length, Progress());
  BlockMeshResult flat;
  mesh_block_structure(mesh, tet_split_structure(mesh, false), mesh.mean_edge_length, false, Progress(), flat);
  const HexMeshReport c = check_hex_mesh(b, mesh);
  const double cad = M_PI * M_PI / 2 * (0.09 - 0.0225), v = mesh_volume(b), v_flat = mesh_volume(flat);
  std::printf("  quarter bend at 0.35: %d tets, SJ %.3f / %.3f, volume %.5f (all on the facets %.5f, CAD %.5f)\n",
              mesh.num_tets(), c.min_sj, c.mean_sj, v, v_flat, cad);
  assert_string_equal(c.conformity.c_str(), "");
  assert_true(c.min_sj > 0);
  assert_true(std::abs(v - cad) < 0.8 * std::abs(v_flat - cad));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_splits_into_four_hexes_per_tet),
      cmocka_unit_test(finer_hex_size_keeps_the_grid_conforming),
      cmocka_unit_test(huge_request_is_refused),
      cmocka_unit_test(tiny_box_meshes_as_the_unit_one),
      cmocka_unit_test(curved_interface_follows_the_sphere),
      cmocka_unit_test(creased_interface_stays_planar),
      cmocka_unit_test(shape_energy_gradient_matches_differences),
      cmocka_unit_test(feature_fidelity_counts_corners_and_curves),
      cmocka_unit_test(box_with_hole_keeps_every_surface),
      cmocka_unit_test(finer_grid_follows_the_curved_boundary),
      cmocka_unit_test(fold_goes_flat_only_around_it),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
