// Stage 4 (hb_mesh_blocks), stepped extrusions: the real pipeline on the HexMe notch (a box
// with a groove along x ending in a wall: two slabs along x, the square and the square minus
// a quarter disc) and the stepped shaft (coaxial cylinders: a stack of O-grids), checked from
// the outside: the same blocks at two sizes, an independent
// scaled Jacobian, conformity, the block corners, volume, boundary nodes on the tet boundary.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/projection_restore.h"
#include "blocks/methods/stepped/stepped_blocks.h"
#include "core/error.h"
#include "field/frame_field.h"
#include "graph/boundary_lines.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "hex_checks.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

// Each shape here is checked at h = 0.1 by test_blocks_by_method (the same checks: method,
// blocks, SJ, mean SJ above 0.9, volume, boundary, node classes, conformity); this suite adds
// the finer size. Returns the block count. forced: the stepped method forced through the dispatcher
// (HB_PARAM_BLOCK_METHOD) on a domain that another method meshes first.
static int check_stepped(const char *shape, double h, bool forced = false) {
  Params params;
  if (forced) params.block_method = int(BlockMethod::Stepped);
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, h), params, Progress());
  const FrameField init = init_field(mesh, params, Progress());
  const SmoothResult sm = smooth_field(mesh, init, params, Progress());
  const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
  BlockMeshResult b;
  try {
    b = mesh_blocks(mesh, sm.frames, graph, params, Progress());
  } catch (const Error &e) {
    std::printf("  %s h %.3f: status %d: %s\n", shape, h, int(e.status()), e.what());
    assert_true(false);
  }
  assert_int_equal(b.hexes.size(), b.hex_block.size());
  assert_int_equal(b.nodes.size(), b.node_class.size());
  double min_sj = 1e300, mean_sj = 0;
  for (const auto &hex : b.hexes) {
    const double q = scaled_jacobian(b.nodes, hex);
    min_sj = std::min(min_sj, q);
    mean_sj += q;
  }
  mean_sj /= double(b.hexes.size());
  std::vector<char> on_boundary;
  const std::string conform = check_conformity(b.hexes, b.nodes.size(), on_boundary);
  if (!conform.empty()) std::printf("  conformity: %s\n", conform.c_str());
  assert_true(conform.empty());
  // The node classes agree with the boundary the hexes close.
  int wrong_class = 0;
  for (size_t v = 0; v < b.nodes.size(); ++v)
    wrong_class += (on_boundary[v] != 0) != (int(b.node_class[v]) >= int(HexNodeClass::Surface));
  const double volume_error = relative_volume_error(b.nodes, b.hexes, mesh);
  const double boundary_distance = max_boundary_distance(b.nodes, on_boundary, mesh);
  std::printf("  %-8s h %.3f  singular faces %lld  blocks %d (faces %d inner, %d boundary)  hexes %zu  SJ min %.4f "
              "mean %.4f  volume error %.2e  boundary distance %.1e\n",
              shape, h, (long long)graph.num_singular_faces, b.num_blocks, b.num_inner_block_faces,
              b.num_boundary_block_faces, b.hexes.size(), min_sj, mean_sj, volume_error, boundary_distance);
  assert_int_equal(wrong_class, 0);
  assert_true(min_sj > 0.5);
  assert_true(mean_sj > 0.9);
  assert_true(std::abs(min_sj - b.min_scaled_jacobian) < 1e-9);
  assert_true(volume_error < 0.01);
  assert_true(boundary_distance < 1e-3);
  const std::string blocks = check_blocks(b.hexes, b.hex_block, b.num_blocks, b.block_corners);
  if (!blocks.empty()) std::printf("  blocks: %s\n", blocks.c_str());
  assert_true(blocks.empty());
  return b.num_blocks;
}

// The overlay of the two sections: the quarter disc (3 corners: 3 quads around its centre) and
// the rest of the square (5 corners: 5 quads); 8 blocks in the full slab, 5 in the grooved one.
static void notch_is_thirteen_blocks(void **) {
  assert_int_equal(check_stepped("notch", 0.07), 13);
}

// A rectangular slot: the grooved slab's section has two concave corners, each cut along the
// continuations of its two sides to the box's sides. The polycube meshes this shape first (11
// blocks), so the stepped method is called itself. The overlay: the slot and the rest cut into
// five rectangles, 6 regions of 4 corners, each one block: 6 in the full slab, 5 in the grooved
// one, the polycube's 11.
static void slot_step_continues_concave_corners(void **) {
  assert_int_equal(check_stepped("slot_step", 0.07, true), 11);
}

// The stepped shaft (radius 0.5 for z in [0, 0.5], 0.3 above): round sections, whose two
// circles nest around one centre and get one O-grid: inside the small circle a square and 4
// blocks around it, between the circles a ring of 4. 5 blocks in the thin slab and 9 in the
// thick one, at both sizes.
static void stepped_shaft_is_a_stack_of_ogrids(void **) {
  assert_int_equal(check_stepped("stepped_shaft", 0.07), 14);
}

// The shaft's shoulder, the annulus 0.3 < r < 0.5 at z = 0.5, is closed by boundary quads of
// the hex mesh: their area is the tet mesh's boundary triangles' area there (within 1%), and
// each lies in the annulus (a quad inside the small circle would be an inner face left open).
static void stepped_shaft_shoulder_is_covered(void **) {
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape("stepped_shaft", 0.1), Params(), Progress());
  const BlockMeshResult b = mesh_stepped_blocks(mesh, Params(), effective_hex_size(mesh, Params()), Progress());
  auto on_shoulder = [](const Vec3 &p) { return std::abs(p.z() - 0.5) < 1e-9; };
  double tet_area = 0;
  for (const auto &t : mesh.boundary_tris) {
    const Vec3 &a = mesh.points[size_t(t[0])], &p = mesh.points[size_t(t[1])], &c = mesh.points[size_t(t[2])];
    if (on_shoulder(a) && on_shoulder(p) && on_shoulder(c)) tet_area += 0.5 * (p - a).cross(c - a).norm();
  }
  std::map<std::array<Index, 4>, int> count;
  for (const auto &h : b.hexes)
    for (int f = 0; f < 6; ++f) ++count[face_key(h, f)];
  double hex_area = 0, r_min = 1e300, r_max = 0;
  for (const auto &h : b.hexes)
    for (int f = 0; f < 6; ++f) {
      if (count[face_key(h, f)] != 1) continue;
      std::array<Vec3, 4> x;
      bool shoulder = true;
      for (int k = 0; k < 4; ++k) {
        x[size_t(k)] = b.nodes[size_t(h[size_t(kHexFaces[f][k])])];
        shoulder = shoulder && on_shoulder(x[size_t(k)]);
      }
      if (!shoulder) continue;
      hex_area += 0.5 * ((x[1] - x[0]).cross(x[2] - x[0]).norm() + (x[2] - x[0]).cross(x[3] - x[0]).norm());
      const Vec3 m = 0.25 * (x[0] + x[1] + x[2] + x[3]);
      r_min = std::min(r_min, std::hypot(m.x(), m.y()));
      r_max = std::max(r_max, std::hypot(m.x(), m.y()));
    }
  std::printf("  shoulder: tet area %.5f, hex boundary quads' area %.5f, their centres at r in [%.3f, %.3f]\n", tet_area,
              hex_area, r_min, r_max);
  assert_true(tet_area > 0.95 * M_PI * (0.25 - 0.09));  // the whole annulus, not a part of it
  assert_true(std::abs(hex_area - tet_area) < 0.01 * tet_area);
  assert_true(r_min > 0.3 && r_max < 0.5);
}

// Round holes inside a section, coaxial with the O-grid, are rings of it whose inside no
// section holds. The blind hole (a cube, a hole of radius 0.25 half way down from the top):
// inside the hole's circle the square and 4 blocks around it in the lower slab only, between
// the circle and the cube's sides 4 blocks (the rays at 45 degrees end at the cube's corners)
// in both: 13. The counterbore (radius 0.5, a hole of 0.15 widened to 0.3 at the top): rings
// of 4 between the circles, 0.15 to 0.3 in the lower slab, 0.3 to 0.5 in both: 12.
static void round_holes_are_rings_of_the_ogrid(void **) {
  assert_int_equal(check_stepped("blind_hole", 0.07), 13);
  assert_int_equal(check_stepped("counterbore", 0.07), 12);
}

// A round section over a square one, off its centre (the boss): the O-grid's rays aim at the
// square's corners (each within 45 degrees of its default direction, met at 30 degrees or
// more), so the ring between the circle and the square is 4 blocks, not 5-cornered regions
// split into 5 each: the cylinder's 5 blocks in both slabs and the ring in the lower one.
static void off_centre_boss_aims_at_the_corners(void **) {
  assert_int_equal(check_stepped("boss", 0.07), 14);
}

// A square boss on a round flange: the square inside the circle is the O-grid's square, its
// corners the rays' starts: the square and the ring of 4 around it in the flange's slab, the
// square alone above: 6.
static void flange_boss_is_the_ogrid_square(void **) {
  assert_int_equal(check_stepped("flange", 0.07), 6);
}

// Two round holes in one section (a plate with two blind holes): two O-grids, the rays of the
// second ending on those of the first. Their rays at 45 degrees meet the plate's long sides
// and each other, so regions of 5 and 6 corners are split at their sides' midpoints: a valid
// layout but a heavy one (100 blocks), the same at both sizes.
static void two_round_holes_are_two_ogrids(void **) {
  assert_int_equal(check_stepped("blind_holes", 0.07), 100);
}

// A hole with corners in a section (a rectangular pocket from the top of a cube): the sides
// through its corners are continued to the cube's sides, a 3 x 3 grid of regions, 9 blocks in
// the full slab and 8 around the pocket: 17, the polycube's count (which the dispatcher meshes
// first, so the stepped method is called itself).
static void pocket_is_cut_from_its_corners(void **) {
  assert_int_equal(check_stepped("pocket", 0.07, true), 17);
}

// On every test shape the stepped method itself (no field needed) either refuses, saying
// why, or gives a valid conforming mesh: never a wrong one. The stepped extrusions among them:
// the notch, the slot, the stepped shaft, the blind hole(s), the counterbore, the boss, the
// flange, the pocket, and the L- and T-prisms seen along an axis across their steps (3 and 4 blocks, as the polycube, tried first, gives them).
static void stepped_method_meshes_or_refuses_every_shape(void **) {
  int meshed = 0;
  for (const std::string &shape : hbtest::shape_names()) {
    const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, 0.12), Params(), Progress());
    try {
      const BlockMeshResult b = mesh_stepped_blocks(mesh, Params(), effective_hex_size(mesh, Params()), Progress());
      std::vector<char> on_boundary;
      const std::string conform = check_conformity(b.hexes, b.nodes.size(), on_boundary);
      double min_sj = 1e300;
      for (const auto &hex : b.hexes) min_sj = std::min(min_sj, scaled_jacobian(b.nodes, hex));
      const double volume_error = relative_volume_error(b.nodes, b.hexes, mesh);
      std::printf("  %-14s %d blocks, %zu hexes, SJ min %.3f, volume error %.1e %s\n", shape.c_str(), b.num_blocks,
                  b.hexes.size(), min_sj, volume_error, conform.c_str());
      assert_true(conform.empty());
      assert_true(min_sj > 0);
      assert_true(volume_error < 0.01);
      ++meshed;
    } catch (const Error &e) {
      std::printf("  %-14s status %d: %.160s\n", shape.c_str(), int(e.status()), e.what());
      assert_int_equal(int(e.status()), int(Status::NotImplemented));
    }
  }
  assert_int_equal(meshed, 11);
}

// The fold repair the stepped extrusion shares with the sweeps, on two unit hexes side by side
// whose side nodes were projected: the projection moved one node of the first across its
// opposite face (folded), one of the second a little outward (valid). Only the folded hex gets
// its node back; the valid one keeps its projection. (On the notch and the slot no hex
// folds.)
static void folded_projection_is_restored(void **) {
  BlockMeshResult b;
  for (int x = 0; x <= 2; ++x)
    for (int y = 0; y <= 1; ++y)
      for (int z = 0; z <= 1; ++z) b.nodes.emplace_back(x, y, z);
  auto at = [](int x, int y, int z) { return Index(4 * x + 2 * y + z); };
  for (int x0 = 0; x0 < 2; ++x0) {
    std::array<Index, 8> h;
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 2; ++c)
        for (int d = 0; d < 2; ++d) h[size_t(gmsh_corner(a, c, d))] = at(x0 + a, c, d);
    b.hexes.push_back(h);
  }
  const std::vector<Vec3> unprojected = b.nodes;
  b.nodes[size_t(at(0, 0, 0))] = Vec3(1.2, 0.5, 0.5);   // through the first hex: folded
  b.nodes[size_t(at(2, 1, 1))] = Vec3(2.05, 1.0, 1.0);  // outward: still valid
  assert_true(scaled_jacobian(b.nodes, b.hexes[0]) <= 0);
  const double valid_before = scaled_jacobian(b.nodes, b.hexes[1]);
  assert_true(valid_before > 0 && valid_before < 1);
  assert_int_equal(restore_folding_projections(unprojected, b), 1);
  assert_true(std::abs(scaled_jacobian(b.nodes, b.hexes[0]) - 1.0) < 1e-12);
  assert_true(std::abs(scaled_jacobian(b.nodes, b.hexes[1]) - valid_before) < 1e-12);
  assert_true((b.nodes[size_t(at(2, 1, 1))] - Vec3(2.05, 1.0, 1.0)).norm() == 0);
}

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(folded_projection_is_restored),
      cmocka_unit_test(notch_is_thirteen_blocks),
      cmocka_unit_test(slot_step_continues_concave_corners),
      cmocka_unit_test(stepped_shaft_is_a_stack_of_ogrids),
      cmocka_unit_test(stepped_shaft_shoulder_is_covered),
      cmocka_unit_test(round_holes_are_rings_of_the_ogrid),
      cmocka_unit_test(off_centre_boss_aims_at_the_corners),
      cmocka_unit_test(flange_boss_is_the_ogrid_square),
      cmocka_unit_test(two_round_holes_are_two_ogrids),
      cmocka_unit_test(pocket_is_cut_from_its_corners),
      cmocka_unit_test(stepped_method_meshes_or_refuses_every_shape),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
