// Stage 4 (hb_mesh_blocks), sweep slice: swept domains (straight or curved, with or without
// singular lines). The
// real pipeline (build_tet_mesh -> init_field -> smooth_field -> extract_graph -> mesh_blocks)
// on prisms, checked from the outside: block counts, an independent scaled Jacobian,
// conformity, volume, boundary nodes on the tet boundary; non-extrusions say NotImplemented.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/methods/sweep/sweep_blocks.h"
#include "blocks/planar/sweep_extrusion.h"
#include "blocks/methods/ring/ring_cut.h"
#include "graph/boundary_lines.h"
#include "core/error.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "hex_checks.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

struct Run {
  TetMesh mesh;
  SingularityGraph graph;
  BlockMeshResult blocks;
  Status status = Status::Ok;
  std::string message;
};

static Run run_pipeline(const MeshInput &in, const Params &params = Params()) {
  Run r;
  r.mesh = build_tet_mesh(in, params, Progress());
  const FrameField init = init_field(r.mesh, params, Progress());
  const SmoothResult sm = smooth_field(r.mesh, init, params, Progress());
  r.graph = extract_graph(r.mesh, sm.frames, params, Progress());
  try {
    r.blocks = mesh_blocks(r.mesh, sm.frames, r.graph, params, Progress());
  } catch (const Error &e) {
    r.status = e.status();
    r.message = e.what();
  }
  return r;
}

// The independent geometric checks (scaled Jacobian, faces, volume) are in support/hex_checks.h.
struct Checks {
  double min_sj = 1e300, mean_sj = 0, volume_error = 0, max_boundary_distance = 0;
};

static Checks check_hex_mesh(const Run &r) {
  const BlockMeshResult &b = r.blocks;
  const std::vector<Vec3> &x = b.nodes;
  assert_int_equal(b.hexes.size(), b.hex_block.size());
  assert_int_equal(x.size(), b.node_class.size());
  assert_true(!b.hexes.empty());
  Checks c;
  for (const auto &h : b.hexes) {
    const double q = scaled_jacobian(x, h);
    c.min_sj = std::min(c.min_sj, q);
    c.mean_sj += q;
  }
  c.mean_sj /= double(b.hexes.size());
  // Conformity: every quad in 1 or 2 hexes; the boundary quads close up (each of their edges
  // in exactly 2 boundary quads); the node classes agree with that boundary.
  std::map<std::array<Index, 4>, std::vector<size_t>> faces;
  for (size_t h = 0; h < b.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) faces[face_key(b.hexes[h], f)].push_back(h);
  std::map<std::pair<Index, Index>, int> boundary_edges;
  std::vector<char> on_boundary(x.size(), 0);
  for (const auto &kv : faces) {
    assert_true(kv.second.size() == 1 || kv.second.size() == 2);
    if (kv.second.size() == 2) continue;
    const auto &h = b.hexes[kv.second[0]];
    for (int f = 0; f < 6; ++f) {
      if (face_key(h, f) != kv.first) continue;
      for (int e = 0; e < 4; ++e) {
        const Index p = h[kHexFaces[f][e]], q = h[kHexFaces[f][(e + 1) % 4]];
        on_boundary[p] = 1;
        ++boundary_edges[{std::min(p, q), std::max(p, q)}];
      }
    }
  }
  for (const auto &kv : boundary_edges) assert_int_equal(kv.second, 2);
  for (size_t v = 0; v < x.size(); ++v)
  for (size_t v = 0; v < x.size(); ++v)
    assert_int_equal(on_boundary[v] != 0, int(b.node_class[v]) >= int(HexNodeClass::Surface));

  c.volume_error = relative_volume_error(x, b.hexes, r.mesh);
  c.max_boundary_distance = max_boundary_distance(x, on_boundary, r.mesh);
  return c;
}

// The coarsest size of each shape here is checked by test_blocks_by_method (the same checks:
// method, blocks, block faces, SJ, mean SJ above 0.9, volume within 1%, boundary, node classes,
// conformity); this suite adds the finer sizes and what only it asserts (lines ignored).
// Returns the number of inner lines the structure ignores.
static int check_prism(const char *shape, double h, int expected_blocks, double min_mean_sj = 0.9,
                       double max_volume_error = 0.01, double min_min_sj = 0.5) {
  const Run r = run_pipeline(hbtest::mesh_shape(shape, h));
  if (r.status != Status::Ok) std::printf("  %s: status %d: %s\n", shape, int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  const Checks c = check_hex_mesh(r);
  std::printf("  %-10s h %.3f  singular faces %lld (lines ignored %d)  blocks %d (faces %d inner, %d boundary)  "
              "hexes %zu  SJ min %.4f mean %.4f (engine %.4f/%.4f)  volume error %.2e  boundary distance %.1e\n",
              shape, h, (long long)r.graph.num_singular_faces, r.blocks.num_ignored_lines, r.blocks.num_blocks,
              r.blocks.num_inner_block_faces,
              r.blocks.num_boundary_block_faces, r.blocks.hexes.size(), c.min_sj, c.mean_sj,
              r.blocks.min_scaled_jacobian, r.blocks.mean_scaled_jacobian, c.volume_error, c.max_boundary_distance);
  assert_int_equal(r.blocks.num_blocks, expected_blocks);
  assert_int_equal(r.blocks.num_boundary_block_faces, 6 * expected_blocks - 2 * r.blocks.num_inner_block_faces);
  // Reached: min >= 0.56, mean >= 0.94 on these shapes (the O-grid's thin outer blocks and the
  // 135-degree corners at its singular points bound the cylinder's minimum).
  assert_true(c.min_sj > min_min_sj);
  assert_true(c.mean_sj > min_mean_sj);
  assert_true(std::abs(c.min_sj - r.blocks.min_scaled_jacobian) < 1e-9);
  assert_true(c.volume_error < max_volume_error);
  assert_true(c.max_boundary_distance < 1e-3);
  // Block ids, every block non-empty, and its corners (independent checks: hex_checks.h).
  const std::string blocks =
      check_blocks(r.blocks.hexes, r.blocks.hex_block, r.blocks.num_blocks, r.blocks.block_corners);
  if (!blocks.empty()) std::printf("  blocks: %s\n", blocks.c_str());
  assert_true(blocks.empty());
  return r.blocks.num_ignored_lines;
}

// The same structure at every size: the block count at each of `sizes` (h and h/2 at least),
// with the independent checks of check_prism at each. Returns the inner lines ignored, summed
// over the sizes.
static int check_same_structure(const char *shape, std::initializer_list<double> sizes, int expected_blocks,
                                double min_mean_sj = 0.9, double min_min_sj = 0.5) {
  int ignored = 0;
  for (double h : sizes) ignored += check_prism(shape, h, expected_blocks, min_mean_sj, 0.01, min_min_sj);
  return ignored;
}

static void cylinder_is_five_block_o_grid(void **) {
  check_prism("cylinder", 0.08, 5);
}
static void tri_prism_is_three_blocks(void **) {
  check_prism("tri_prism", 0.08, 3);
}
static void pent_prism_is_five_blocks(void **) {
  check_prism("pent_prism", 0.08, 5);
}

// Not an extrusion. (The sphere and the torus, once here, are the graph cells' cubed sphere
// and the ring sweep; the notch and the stepped shaft, once here, are stepped extrusions:
// test_stepped_blocks.cpp.) The cube with a hole at 45 degrees from its top face to a side
// face: its faces are planar, but the hole's wall joins two of them only, so no two caps that
// every other face joins (no sweep), and the wall is parallel to no axis (no stepped
// extrusion); the hole's singular lines give no polycube either. Only the boundary polycube
// fallback and the tet split mesh it, and the split's worst hex is the better (test_boundary_polycube.cpp
// checks the fallback's mesh).
static void slanted_hole_is_no_sweep(void **) {
  const Run r = run_pipeline(hbtest::mesh_shape("slanted_hole", 0.12));
  std::printf("  slanted_hole: singular faces %lld: status %d, method %d, %d blocks\n",
              (long long)r.graph.num_singular_faces, int(r.status), int(r.blocks.method), r.blocks.num_blocks);
  assert_int_equal(int(r.status), int(Status::Ok));
  assert_int_equal(int(r.blocks.method), int(BlockMethod::TetSplit));
}

// A box with a cylindrical through-hole: a multiply connected cross-section. Its field has 4
// valence-5 singular lines around the hole; their separatrices cut the cap into 12 blocks.
// Each cap loses some of the separatrices to the hole (from h = 0.1 on); restored across the
// hole to the opposite point they made a 20-block fallback at 0.05, restored to the hole it is
// 12 at every size.
static void box_hole_is_twelve_blocks(void **) { check_same_structure("box_hole", {0.1, 0.05}, 12); }

// The pipe's field has no singular line, and turns around the hole: no polycube. It is a
// sweep of a ring with no separatrix, which four cuts along the hole's normals split into four
// blocks (the O-grid of a ring).
static void pipe_is_four_blocks(void **) {
  check_prism("pipe", 0.06, 4);
}

// Curved sweeps (the harmonic sweep coordinate): a ring and a disc swept a quarter turn about
// an axis. The ring's four cuts and the disc's O-grid follow the bend. The ring's wall is 0.15
// thick: at h = 0.1 its hole (radius 0.15) is a 9-gon of the tets and would be one of the hexes
// too, whose chords lost 1.7% of the volume; the hole's turning now asks for 48 intervals
// around it (curvature_intervals.h) and the volume stays within 1% (check_prism) from h = 0.1
// on. From h = 0.08 on, the smoothed field of the ring holds valence-3/5 line pairs across the
// wall, which the sweep leaves out (num_ignored_lines).
static void quarter_bend_is_four_blocks(void **) {
  check_prism("quarter_bend", 0.07, 4);
  check_prism("quarter_bend", 0.05, 4);
}
// The solid bend keeps its four cap-to-cap lines only at some sizes (at 0.065 and below one of
// them leaves through the side: the line-following sweep refuses). Its section is a disc, and
// the sweep with no line lays the disc's O-grid out (sweep_cap_ogrid.cpp, its lines ignored):
// the same 5 blocks at the default size and twice as fine. At h = 0.1 the O-grid of its 0.3
// radius section lost 1.4% of the volume to the chords before its outline's turning set the
// intervals; within 1% now, as on the quarter bend.
static void bend_rod_is_five_block_o_grid(void **) { check_same_structure("bend_rod", {0.07, 0.05}, 5); }

// A box with filleted vertical edges: the cap's outline is smooth, the fillets' ends are CAD
// vertices at which the outline goes straight on. The field puts a valence-3 line by each
// fillet, and their separatrices run along the fillets to the straight sides: the O-grid.
static void rounded_box_is_five_block_o_grid(void **) {
  check_prism("rounded_box", 0.07, 5);
}

// A cylinder with an off-centre hole: the smoothed field's lines (valence-3/valence-5 pairs,
// some meeting inside) fit no sweep; the ring section admits the structure with no line, the
// four blocks of the pipe, which is taken, the lines counted as ignored.
static void off_centre_hole_is_the_ring_o_grid(void **) {
  for (double h : {0.1, 0.07}) {
    const Run r = run_pipeline(hbtest::mesh_shape("off_hole", h));
    assert_int_equal(int(r.status), int(Status::Ok));
    assert_true(r.blocks.num_ignored_lines > 0);
    check_prism("off_hole", h, 4);
  }
}

// Straight extrusions are recognised from the mesh alone: along the axis, with the height,
// through the tilt of a small hole's chords; a domain whose side is not parallel to any
// candidate axis is none.
static void extrusions_are_detected(void **) {
  // three_holes at 0.1: its holes are 6-gons, whose skewed wall chords tilt by 0.21.
  const std::pair<const char *, double> shapes[] = {
      {"three_holes", 0.08}, {"three_holes", 0.1}, {"box_hole", 0.08}, {"pent_prism", 0.08}};
  for (const auto &[shape, h] : shapes) {
    const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, h), Params(), Progress());
    Extrusion ex;
    const std::string why = detect_extrusion(mesh, ex);
    std::printf("  %-11s h %.2f extrusion: %s  axis (%.3f %.3f %.3f) height %.4f\n", shape, h,
                why.empty() ? "yes" : why.c_str(), ex.d.x(), ex.d.y(), ex.d.z(), ex.height);
    assert_true(why.empty());
    const double height = std::string(shape) == "three_holes" ? 0.5 : 1.0;
    assert_true(std::abs(ex.height - height) < 1e-9);
  }
  for (const char *shape : {"notch", "sphere", "quarter_bend"}) {
    const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, 0.1), Params(), Progress());
    Extrusion ex;
    assert_false(detect_extrusion(mesh, ex).empty());
  }
}

// An L-shaped plate with a hole: four valence-5 lines around the hole, separatrices to the
// concave corner's continuations. A separatrix traced twice at a shallow angle (to two outline
// points 0.01 apart) is one; two points that already share a separatrix are not paired again
// when each lost its own to the hole.
// At 0.05 the separatrix lost at one point was restored straight across the hole (refused).
static void l_with_hole_is_sixteen_blocks(void **) { check_same_structure("l_hole", {0.07, 0.05}, 16); }

// Sections whose field lines fit no sweep and whose own layout (corners, hole cuts) has blocks
// with 3, 5 or 6 corners: the layout is split at its blocks' side midpoints. A hexagonal prism
// (its field puts valence-5 lines by two of its 120-degree edges, whose separatrices fan into
// them) becomes 6 blocks around a valence-6 centre.
static void hexagonal_sections_are_split_at_midpoints(void **) { check_same_structure("hex_prism", {0.07}, 6); }

// The hex nut follows its field at every size: one valence-5 line by each of the six
// 120-degree edges (on the annulus, whose Euler characteristic is 0, each corner that one
// block fills counts +1 and each valence-5 point -1). Each point sends one separatrix to the hole, one to
// each side next to its edge (they and the edge bound a corner block) and one to each
// neighbouring point: 6 blocks round the hole, 6 corner blocks and 6 between them, 18.
// Before, at h 0.1 and 0.08 two separatrices of a point left it along one arm of the cross
// (the one to the hole was lost) and the two to the sides next to an edge were blended with
// each other's twin traced from the other cap, into one line through the edge: the section's
// own layout was split instead (20 blocks, SJ min 0.72, mean 0.86).
static void hex_nut_is_eighteen_blocks_at_every_size(void **) {
  assert_int_equal(check_same_structure("hex_nut", {0.1, 0.08, 0.07, 0.05}, 18), 0);  // its lines, none ignored
}

// A plate with two holes: the separatrices of its eight valence-5 lines cross one another (a
// crossing is a block corner where four blocks meet) and some are lost in tracing (restored
// between the two points that miss them, round the hole where the chord between them crosses
// it; the chord itself, used before, left a 12-cornered block at 0.05). 21 blocks at every size.
static void plate_with_two_holes_keeps_its_structure(void **) {
  // At 0.06 a separatrix runs within 1e-3 of a hole: the side nodes of that sliver stay where
  // the sweep put them rather than fold their hexes onto the facets.
  check_same_structure("plate_holes", {0.08, 0.06, 0.05}, 21);
}

// A disc (r 0.6, 0.5 thick) with three holes (r 0.1 at radius 0.3, 120 degrees apart). Its
// field's lines fit no sweep at any size (at 0.1 to 0.07 they turn inside, at 0.05 a short
// dipole between two inner points is left): the section's own layout is swept. Three holes no
// separatrix reaches are linked to the loops they face along the shortest segments: each to
// the rim (wall 0.2) and to its two neighbours (wall 0.32), 6 links. A hole's 150-degree arcs
// between its links are cut at their middle along the normal to the rim (6 cuts): 4 faces
// between the holes and the rim become 10, the middle one (6 corners: two per link end), and
// between two holes and the rim a hexagon (the two cut arcs, the link, the rim) flanked by two
// quads. Split at side midpoints: 6 + 3 x (4 + 6 + 4) = 48 blocks around four valence-6
// centres (index 4 x -1/2 = -2, the Euler characteristic of a disc with three holes).
// Before, each hole was cut along four normals from wherever its polygon turned most: the
// cuts crossed between the holes and left blocks with 5, 6 and 11 corners. At h 0.1 a hole is
// a 6-gon whose skewed wall chords tilt by 0.21: no extrusion was found. There its first layer
// of hexes by a hole is the worst (SJ min 0.48, 0.71 to 0.78 from 0.08 on).
static void three_holes_is_forty_eight_blocks(void **) {
  check_same_structure("three_holes", {0.08, 0.07, 0.05}, 48, 0.9, 0.45);
}

// Closed rings (sweep_ring): no cap; cut open along one section into a sweep whose two caps lie
// back to back, swept around and closed onto the start, the swept 2D blocks split into 4
// segments along the loop. The torus's cross-section is the cylinder's 5-block O-grid (its
// field's four valence-3 lines go round the ring; at h = 0.07 they close up only after four
// turns, as one line; at 0.1 and above, 2-3 tets across the tube, the field is no sweep and
// the section's own O-grid is swept, below), so 4 x 5 blocks. The diamond ring (a square section standing on a corner, sharp
// edges, no planar surface, no singular line) is one block per section, 4 in all.
static void torus_is_twenty_blocks(void **) {
  check_prism("torus", 0.06, 20);
  check_prism("torus", 0.05, 20);
}
static void diamond_ring_is_four_blocks(void **) {
  check_prism("diamond_ring", 0.05, 4);
}

// A ring whose section is an annulus (the torus with a thinner one taken out, wall 0.1): the
// pipe's four cuts swept round, 4 x 4 blocks. At h = 0.07 and above (1.4 tets across the
// wall) the section's own layout is swept (below); from 0.06 on the smoothing leaves valence-3/5 pairs across the wall,
// which the sweep leaves out, as on the quarter bend.
static void hollow_torus_is_sixteen_blocks(void **) {
  check_prism("hollow_torus", 0.06, 16);
  check_prism("hollow_torus", 0.04, 16);
}

// Rings whose field's lines fit no sweep at any section tried: the torus at h = 0.1 (2-3 tets
// across its tube: the re-smoothed field on the cut has lines across it), the oval torus (its
// lines meet inside near the oval's sharp ends), the hollow torus at 0.1 (one tet across its
// wall). Their section's own layout is swept instead: a disc's O-grid (5 blocks) or an
// annulus's four cuts (4), times the 4 segments; the field's inner lines are all ignored. The
// same structure at the coarser and the finer size. At 3 to 4 hex intervals per quarter of the
// tube, the hexes' chords lose about what a polygon of chords of one hex size loses of a circle
// of the tube's radius r: 1 - sin(h / r) / (h / r) of its area (4.1% at h / r = 0.5).
static double chord_loss(double h, double r) { return 1 - std::sin(h / r) / (h / r); }

static void coarse_torus_sweeps_its_section(void **) {
  assert_true(check_prism("torus", 0.1, 20, 0.9, chord_loss(0.1, 0.2)) > 0);  // the lines were left out
}
static void oval_torus_sweeps_its_section(void **) {
  // The oval's sections change along the loop (a circle where it crosses the y axis, an
  // ellipse of semi-axes 0.28 and 0.2 on the x axis): the O-grid laid out on the cut meets the
  // tube's surface obliquely where the section has changed most (SJ min 0.50-0.51 there,
  // 0.41 at 0.07 when swept round the other way).
  assert_true(check_prism("oval_torus", 0.1, 20, 0.9, chord_loss(0.1, 0.2), 0.3) > 0);
  assert_true(check_prism("oval_torus", 0.07, 20, 0.9, chord_loss(0.07, 0.2), 0.3) > 0);
}
static void coarse_hollow_torus_sweeps_its_section(void **) {
  // The inner tube (radius 0.1) is faceted the other way (its chords add volume): the outer
  // tube's loss bounds the error.
  check_prism("hollow_torus", 0.07, 16, 0.9, chord_loss(0.07, 0.2));
}

// The section's own layout of a disc, by itself (sweep_cap_ogrid.cpp): the cylinder swept with
// no line followed is the same 5-block O-grid as the field's (an inner block, four around it).
static void cylinder_with_no_line_is_the_o_grid(void **) {
  const Params params;
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape("cylinder", 0.1), params, Progress());
  SingularityGraph none;
  const BlockMeshResult b = mesh_swept_blocks(mesh, none, params, effective_hex_size(mesh, params), Progress(), SweepLines::None);
  Run r;
  r.mesh = mesh;
  r.blocks = b;
  const Checks c = check_hex_mesh(r);
  std::printf("  cylinder with no line: blocks %d  hexes %zu  SJ min %.4f mean %.4f  volume error %.2e\n",
              b.num_blocks, b.hexes.size(), c.min_sj, c.mean_sj, c.volume_error);
  assert_int_equal(b.num_blocks, 5);
  assert_int_equal(b.num_inner_block_faces, 8);  // the inner block's 4 sides and the 4 spokes
  assert_true(c.min_sj > 0.5);
  assert_true(c.volume_error < 0.01);
  assert_true(check_blocks(b.hexes, b.hex_block, b.num_blocks, b.block_corners).empty());
  // With the lines followed and none there, no structure: a disc has no corner to start from.
  Status status = Status::Ok;
  try {
    mesh_swept_blocks(mesh, none, params, effective_hex_size(mesh, params), Progress(), SweepLines::Follow);
  } catch (const Error &e) {
    status = e.status();
  }
  assert_int_equal(int(status), int(Status::NotImplemented));
}

// The cut itself (ring_cut.h): the tets split along the section keep the volume, stay one piece,
// and the two caps are planar, back to back, of the same area.
static void ring_cut_keeps_the_volume(void **) {
  const Params params;
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape("torus", 0.08), params, Progress());
  assert_true(is_ring(mesh));
  Vec3 origin, normal;
  assert_true(rough_section(mesh, origin, normal).empty());
  RingCut rc;
  assert_true(cut_ring(mesh, origin, normal, rc).empty());
  const TetMesh cut = build_tet_mesh(rc.input, params, Progress());
  assert_int_equal(cut.num_components, 1);
  assert_int_equal(cut.num_reoriented, 0);
  auto volume = [](const TetMesh &m) {
    double v = 0;
    for (const auto &t : m.tets)
      v += (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).dot(m.points[t[3]] - m.points[t[0]]) / 6;
    return v;
  };
  const double v0 = volume(mesh), v1 = volume(cut);
  // Nodes moved onto the plane (within 15% of an edge) change it a little.
  std::printf("  torus h 0.08: volume %.6f, cut open %.6f; tets %zu -> %zu\n", v0, v1, mesh.tets.size(), cut.tets.size());
  assert_true(std::abs(v1 - v0) < 1e-3 * v0);
  // Boundary triangles on the plane: facing either way, the same area, within the tube.
  double area[2] = {0, 0};
  for (const auto &t : cut.boundary_tris) {
    const Vec3 n = (cut.points[t[1]] - cut.points[t[0]]).cross(cut.points[t[2]] - cut.points[t[0]]);
    bool on_plane = true;
    for (Index v : t) on_plane = on_plane && std::abs((cut.points[v] - origin).dot(normal)) < 1e-12;
    if (on_plane) area[n.dot(normal) > 0 ? 1 : 0] += 0.5 * n.norm();
  }
  std::printf("  cap areas %.6f %.6f (section of the tube: %.6f)\n", area[0], area[1], M_PI * 0.2 * 0.2);
  assert_true(std::abs(area[0] - area[1]) < 1e-12);
  assert_true(std::abs(area[0] - M_PI * 0.2 * 0.2) < 0.05 * M_PI * 0.2 * 0.2);
  // The cut keeps the ring's surfaces and adds the two sides of the cut, also where the tube is
  // faceted coarsely enough that dihedral angles would split it: the hollow torus at h = 0.1
  // (its hole, radius 0.1, in about 6 facets around) has its two tori and the two caps.
  {
    const TetMesh hollow = build_tet_mesh(hbtest::mesh_shape("hollow_torus", 0.1), params, Progress());
    Vec3 o, n;
    RingCut hc;
    assert_true(rough_section(hollow, o, n).empty());
    assert_true(cut_ring(hollow, o, n, hc).empty());
    const TetMesh open = build_tet_mesh(hc.input, params, Progress());
    std::printf("  hollow torus h 0.1: %d surfaces, cut open %d\n", hollow.num_surfaces, open.num_surfaces);
    assert_int_equal(open.num_surfaces, hollow.num_surfaces + 2);
  }
  // Not a ring: the sphere.
  assert_false(is_ring(build_tet_mesh(hbtest::mesh_shape("sphere", 0.15), params, Progress())));
}

// The ring reruns the field stages on its cut: they report into the blocks stage's progress,
// which only grows from the ring's first report on (the sweep tried before restarts it), and a
// cancel there stops them.
static void ring_reports_progress_and_cancels(void **) {
  const Params params;
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape("torus", 0.06), params, Progress());
  const SmoothResult sm = smooth_field(mesh, init_field(mesh, params, Progress()), params, Progress());
  const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
  std::vector<double> seen;  // from the ring's first report on
  const Progress watch(
      [&](int, double f, const char *m) {
        if (!seen.empty() || (m && std::string(m) == "ring sections")) seen.push_back(f);
        return true;
      },
      4);
  const BlockMeshResult r = mesh_blocks(mesh, sm.frames, graph, params, watch);
  assert_int_equal(r.num_blocks, 20);
  assert_true(seen.size() > 10);
  for (size_t i = 1; i < seen.size(); ++i) assert_true(seen[i] >= seen[i - 1]);
  int calls = 0;
  const Progress cancel([&](int, double f, const char *) { return ++calls < 5 || f < 0.1; }, 4);
  Status status = Status::Ok;
  try {
    mesh_blocks(mesh, sm.frames, graph, params, cancel);
  } catch (const Error &e) {
    status = e.status();
  }
  std::printf("  torus h 0.06: %zu progress reports, cancelled after %d\n", seen.size(), calls);
  assert_int_equal(int(status), int(Status::Cancelled));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(cylinder_is_five_block_o_grid),
      cmocka_unit_test(tri_prism_is_three_blocks),
      cmocka_unit_test(pent_prism_is_five_blocks),
      cmocka_unit_test(slanted_hole_is_no_sweep),
      cmocka_unit_test(box_hole_is_twelve_blocks),
      cmocka_unit_test(pipe_is_four_blocks),
      cmocka_unit_test(quarter_bend_is_four_blocks),
      cmocka_unit_test(bend_rod_is_five_block_o_grid),
      cmocka_unit_test(plate_with_two_holes_keeps_its_structure),
      cmocka_unit_test(three_holes_is_forty_eight_blocks),
      cmocka_unit_test(rounded_box_is_five_block_o_grid),
      cmocka_unit_test(off_centre_hole_is_the_ring_o_grid),
      cmocka_unit_test(extrusions_are_detected),
      cmocka_unit_test(l_with_hole_is_sixteen_blocks),
      cmocka_unit_test(hexagonal_sections_are_split_at_midpoints),
      cmocka_unit_test(hex_nut_is_eighteen_blocks_at_every_size),
      cmocka_unit_test(torus_is_twenty_blocks),
      cmocka_unit_test(diamond_ring_is_four_blocks),
      cmocka_unit_test(hollow_torus_is_sixteen_blocks),
      cmocka_unit_test(coarse_torus_sweeps_its_section),
      cmocka_unit_test(oval_torus_sweeps_its_section),
      cmocka_unit_test(coarse_hollow_torus_sweeps_its_section),
      cmocka_unit_test(cylinder_with_no_line_is_the_o_grid),
      cmocka_unit_test(ring_cut_keeps_the_volume),
      cmocka_unit_test(ring_reports_progress_and_cancels),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
