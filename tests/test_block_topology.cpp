// The block structure's topology (blocks/block_topology.h) and the tets each block covers
// (blocks/tet_blocks.h): counts of block vertices, edges and faces worked out by hand for each
// shape's known layout, the Euler characteristic of the block complex (V - E + F - B: 1 for a
// ball, 0 for a solid torus), hand-built structures the check must refuse, and the structure
// refused for inverted hexes carried by the error.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/structure/block_topology.h"
#include "blocks/structure/blocks_error.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/structure/tet_blocks.h"
#include "core/error.h"
#include "core/timer.h"
#include "hex_checks.h"
#include "pipeline_run.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

// ------------------------------------------------------------- hand-built structures

// A lattice of nx x ny x nz unit cells (x periodic when ring), one hex per cell in Gmsh order;
// the caller assigns blocks.
struct Lattice {
  int nx, ny, nz;
  bool ring;
  int nxn() const { return ring ? nx : nx + 1; }
  Index node(int i, int j, int k) const { return Index((ring ? i % nx : i) + nxn() * (j + (ny + 1) * k)); }
  std::array<Index, 8> hex(int i, int j, int k) const {
    return {{node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k), node(i, j, k + 1),
             node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)}};
  }
};

// Adds to r the block of the lattice's cells [i0,i1) x [j0,j1) x [k0,k1) (its corners those
// of the box of cells).
static void add_block(BlockMeshResult &r, const Lattice &l, int i0, int i1, int j0, int j1, int k0, int k1) {
  const int b = r.num_blocks++;
  for (int k = k0; k < k1; ++k)
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        r.hexes.push_back(l.hex(i, j, k));
        r.hex_block.push_back(b);
      }
  r.block_corners.push_back({{l.node(i0, j0, k0), l.node(i1, j0, k0), l.node(i1, j1, k0), l.node(i0, j1, k0),
                              l.node(i0, j0, k1), l.node(i1, j0, k1), l.node(i1, j1, k1), l.node(i0, j1, k1)}});
}

static int euler(const BlockTopology &t, int blocks) {
  return int(t.vertices.size()) - int(t.edge_corners.size()) + int(t.face_corners.size()) - blocks;
}

// What block_topology says about r: "" when it accepts it, else its message.
static std::string refusal(const BlockMeshResult &r) {
  try {
    block_topology(r);
  } catch (const Error &e) {
    assert_int_equal(int(e.status()), int(Status::Blocks));
    return e.what();
  }
  return "";
}

// Two blocks stacked: 12 vertices, 20 edges, 11 faces (1 inner); a ball.
static void two_stacked_blocks(void **) {
  const Lattice l{2, 1, 2, false};
  BlockMeshResult r;
  add_block(r, l, 0, 2, 0, 1, 0, 1);
  add_block(r, l, 0, 2, 0, 1, 1, 2);
  const BlockTopology t = block_topology(r);
  assert_int_equal(t.vertices.size(), 12);
  assert_int_equal(t.edge_corners.size(), 20);
  assert_int_equal(t.face_corners.size(), 11);
  assert_int_equal(t.num_inner_faces(), 1);
  assert_int_equal(euler(t, 2), 1);
  // The inner face: the plane z = 1, between blocks 0 and 1; its edge chains have 3 nodes
  // along x (2 cells) and 2 along y.
  for (size_t f = 0; f < t.face_blocks.size(); ++f) {
    if (t.face_blocks[f][1] < 0) continue;
    assert_int_equal(t.face_blocks[f][0], 0);
    assert_int_equal(t.face_blocks[f][1], 1);
    std::array<Index, 4> c = t.face_corners[f], want{{l.node(0, 0, 1), l.node(2, 0, 1), l.node(2, 1, 1), l.node(0, 1, 1)}};
    std::sort(c.begin(), c.end());
    std::sort(want.begin(), want.end());
    assert_true(c == want);
  }
  int long_edges = 0;
  for (size_t e = 0; e < t.edge_corners.size(); ++e) long_edges += t.edge_offsets[e + 1] - t.edge_offsets[e] == 3;
  assert_int_equal(long_edges, 6);  // the x edges at z = 0, 1, 2, y = 0, 1
  assert_int_equal(t.edge_offsets.back(), int64_t(t.edge_nodes.size()));
}

// A ring of 4 cells cut into 2 blocks: the 4 x-edges of one block join the same corners as
// those of the other, by other chains, so there are 8 of them, not 4; 8 vertices, 16 edges,
// 10 faces (2 inner): a solid torus, V - E + F - B = 0.
static void ring_edges_are_told_apart_by_their_chains(void **) {
  const Lattice l{4, 1, 1, true};
  BlockMeshResult r;
  add_block(r, l, 0, 2, 0, 1, 0, 1);
  add_block(r, l, 2, 4, 0, 1, 0, 1);
  const BlockTopology t = block_topology(r);
  assert_int_equal(t.vertices.size(), 8);
  assert_int_equal(t.edge_corners.size(), 16);
  assert_int_equal(t.face_corners.size(), 10);
  assert_int_equal(t.num_inner_faces(), 2);
  assert_int_equal(euler(t, 2), 0);
}

// Block 0 (2 x 1 x 1) under blocks 1 and 2 (1 x 1 x 1 each): its top face meets both.
static void t_junction_is_refused(void **) {
  const Lattice l{2, 1, 2, false};
  BlockMeshResult r;
  add_block(r, l, 0, 2, 0, 1, 0, 1);
  add_block(r, l, 0, 1, 0, 1, 1, 2);
  add_block(r, l, 1, 2, 0, 1, 1, 2);
  const std::string why = refusal(r);
  std::printf("  %s\n", why.c_str());
  assert_true(why.find("face 5 of block 0 meets block 1 and block 2: a T-junction") != std::string::npos);
}

// The same face partly shared and partly on the boundary.
static void face_partly_on_the_boundary_is_refused(void **) {
  const Lattice l{2, 1, 2, false};
  BlockMeshResult r;
  add_block(r, l, 0, 2, 0, 1, 0, 1);
  add_block(r, l, 0, 1, 0, 1, 1, 2);
  const std::string why = refusal(r);
  std::printf("  %s\n", why.c_str());
  assert_true(why.find("face 5 of block 0 meets the boundary and block 1: a T-junction") != std::string::npos);
}

// Three hexes of an L in one block: no grid.
static void l_of_hexes_is_no_block(void **) {
  const Lattice l{2, 2, 1, false};
  BlockMeshResult r;
  r.num_blocks = 1;
  for (auto c : {std::array<int, 2>{{0, 0}}, {{1, 0}}, {{0, 1}}}) {
    r.hexes.push_back(l.hex(c[0], c[1], 0));
    r.hex_block.push_back(0);
  }
  r.block_corners.push_back(l.hex(0, 0, 0));
  const std::string why = refusal(r);
  std::printf("  %s\n", why.c_str());
  assert_true(why.find("block 0 is not a structured grid of hexes") != std::string::npos);
}

// A block whose corners are not those of its grid (block 1 claims block 0's corners).
static void wrong_corners_are_refused(void **) {
  const Lattice l{2, 1, 1, false};
  BlockMeshResult r;
  add_block(r, l, 0, 1, 0, 1, 0, 1);
  add_block(r, l, 1, 2, 0, 1, 0, 1);
  r.block_corners[1] = r.block_corners[0];
  const std::string why = refusal(r);
  std::printf("  %s\n", why.c_str());
  assert_true(why.find("block 1 is not a structured grid of hexes") != std::string::npos);
}

// ----------------------------------------------------------------- the real pipeline

struct Expected {
  int blocks, vertices, edges, faces, inner_faces, euler;
};

static void check_shape(const char *shape, double h, const Expected &x) {
  const PipelineRun r = run_pipeline(mesh_shape(shape, h));
  if (r.status != Status::Ok) std::printf("  %s: %s\n", shape, r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  const BlockMeshResult &b = r.blocks;
  const BlockTopology &t = b.topology;
  // Per block: the volume of its hexes and of the tets it covers.
  std::vector<double> hex_vol(size_t(b.num_blocks), 0.0), tet_vol(size_t(b.num_blocks), 0.0);
  std::vector<int> tets(size_t(b.num_blocks), 0);
  for (size_t i = 0; i < b.hexes.size(); ++i) hex_vol[size_t(b.hex_block[i])] += hex_volume(b.nodes, b.hexes[i]);
  assert_int_equal(b.tet_block.size(), r.mesh.tets.size());
  for (size_t i = 0; i < r.mesh.tets.size(); ++i) {
    const auto &tv = r.mesh.tets[i];
    const Vec3 &p = r.mesh.points[size_t(tv[0])];
    const double v = (r.mesh.points[size_t(tv[1])] - p)
                         .dot((r.mesh.points[size_t(tv[2])] - p).cross(r.mesh.points[size_t(tv[3])] - p)) / 6.0;
    const int32_t blk = b.tet_block[i];
    assert_true(blk >= 0 && blk < b.num_blocks);
    tet_vol[size_t(blk)] += std::abs(v);
    ++tets[size_t(blk)];
  }
  // The tets a block gets by their centroids differ from its hexes only near its faces: what
  // is misassigned lies within about half a tet of them, so |tets - hexes| <= A h / 2 with A
  // the area of the block's surface (its hexes' quads that no other hex of it holds).
  std::map<std::array<Index, 4>, std::vector<size_t>> quads;
  for (size_t i = 0; i < b.hexes.size(); ++i)
    for (int f = 0; f < 6; ++f) quads[face_key(b.hexes[i], f)].push_back(i);
  std::vector<double> area(size_t(b.num_blocks), 0.0);
  for (size_t i = 0; i < b.hexes.size(); ++i)
    for (int f = 0; f < 6; ++f) {
      const auto &holders = quads[face_key(b.hexes[i], f)];
      if (holders.size() == 2 && b.hex_block[holders[0]] == b.hex_block[holders[1]]) continue;
      const Vec3 &p0 = b.nodes[size_t(b.hexes[i][size_t(kHexFaces[f][0])])], &p1 = b.nodes[size_t(b.hexes[i][size_t(kHexFaces[f][1])])];
      const Vec3 &p2 = b.nodes[size_t(b.hexes[i][size_t(kHexFaces[f][2])])], &p3 = b.nodes[size_t(b.hexes[i][size_t(kHexFaces[f][3])])];
      area[size_t(b.hex_block[i])] += 0.5 * (p2 - p0).cross(p3 - p1).norm();
    }
  double worst = 0, worst_of_bound = 0;
  for (int k = 0; k < b.num_blocks; ++k) {
    assert_true(tets[size_t(k)] > 0);
    const double off = std::abs(tet_vol[size_t(k)] - hex_vol[size_t(k)]);
    worst = std::max(worst, off / hex_vol[size_t(k)]);
    worst_of_bound = std::max(worst_of_bound, off / (0.5 * h * area[size_t(k)]));
  }
  // What the check and the location cost, next to the whole of mesh_blocks (run again here).
  Timer timer;
  const BlockTopology again = block_topology(b);
  const double topo_s = timer.seconds();
  timer = Timer();
  assert_true(tet_blocks(r.mesh, b) == b.tet_block);  // deterministic
  const double locate_s = timer.seconds();
  assert_true(again.face_corners == t.face_corners && again.edge_nodes == t.edge_nodes);
  std::printf("  %-8s h %.3f  blocks %d  V %zu E %zu F %zu (inner %d)  V-E+F-B %d  tets %zu, block volume of its tets "
              "off by %.2f%% at most (%.2f of A h / 2)  hexes %zu: topology %.3fs, tet blocks %.3fs\n",
              shape, h, b.num_blocks, t.vertices.size(), t.edge_corners.size(), t.face_corners.size(), t.num_inner_faces(),
              euler(t, b.num_blocks), r.mesh.tets.size(), 100 * worst, worst_of_bound, b.hexes.size(), topo_s, locate_s);
  assert_int_equal(b.num_blocks, x.blocks);
  assert_int_equal(t.vertices.size(), x.vertices);
  assert_int_equal(t.edge_corners.size(), x.edges);
  assert_int_equal(t.face_corners.size(), x.faces);
  assert_int_equal(t.num_inner_faces(), x.inner_faces);
  assert_int_equal(euler(t, b.num_blocks), x.euler);
  // The method's own count of inner faces agrees with the faces found from the hexes.
  assert_int_equal(b.num_inner_block_faces, t.num_inner_faces());
  // Every block edge's chain runs along hex edges between its two corners.
  for (size_t e = 0; e < t.edge_corners.size(); ++e) {
    assert_int_equal(t.edge_nodes[size_t(t.edge_offsets[e])], t.edge_corners[e][0]);
    assert_int_equal(t.edge_nodes[size_t(t.edge_offsets[e + 1] - 1)], t.edge_corners[e][1]);
  }
  // Measured: at most 0.08 of A h / 2 (the misassigned parts of the tets on either side of a
  // face mostly cancel); a quarter of it leaves room for other meshes.
  assert_true(worst_of_bound < 0.25);
}

// One block: 8 vertices, 12 edges, 6 boundary faces.
static void box_topology(void **) { check_shape("box", 0.15, {1, 8, 12, 6, 0, 1}); }

// Three blocks of an L (its 8 polygon vertices, twice): 16 vertices; 10 edges of the L's
// three squares, twice, plus 8 vertical ones: 28; 3 squares twice plus 10 vertical faces: 16,
// 2 of them inner.
static void l_prism_topology(void **) {
  check_shape("l_prism", 0.15, {3, 16, 28, 16, 2, 1});
  check_shape("l_prism", 0.075, {3, 16, 28, 16, 2, 1});
}

// The O-grid: a square in the middle, 4 blocks around it. The section has 8 vertices and 12
// edges (the square's 4, 4 spokes, 4 arcs): 16 vertices, 2 * 12 + 8 = 32 edges, 2 * 5 + 12
// = 22 faces, of which the square's sides and the spokes (8) are inner.
static void cylinder_topology(void **) { 
  check_shape("cylinder", 0.12, {5, 16, 32, 22, 8, 1});
  check_shape("cylinder", 0.06, {5, 16, 32, 22, 8, 1});
}

// The ring: 4 segments of the O-grid around the loop: 4 sections of 8 vertices; 4 * 12
// section edges and 4 * 8 along the loop; 4 * 5 section faces and 4 * 12 swept ones, inner:
// 4 * 5 + 4 * 8. A solid torus: V - E + F - B = 0.
static void torus_topology(void **) { check_shape("torus", 0.06, {20, 32, 80, 68, 52, 0}); }

// ------------------------------------------------------------- the rejected structure

// The inverted-hex refusal carries the structure it refuses.
static void inverted_hexes_carry_the_rejected_structure(void **) {
  const Lattice l{2, 1, 1, false};
  BlockMeshResult r;
  add_block(r, l, 0, 2, 0, 1, 0, 1);
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 2; ++i) r.nodes.push_back(Vec3(i, j, k));
  r.node_class.assign(r.nodes.size(), HexNodeClass::Corner);
  r.nodes[size_t(l.node(1, 0, 0))].x() = 3;  // folds both hexes
  try {
    smooth_and_measure(r, 1, "test mesh");
    assert_true(false);
  } catch (const BlocksError &e) {
    std::printf("  %s\n", e.what());
    assert_int_equal(int(e.status()), int(Status::Blocks));
    assert_non_null(e.rejected().get());
    assert_int_equal(e.rejected()->hexes.size(), 2);
    assert_int_equal(e.rejected()->nodes.size(), 12);
    assert_true(e.rejected()->min_scaled_jacobian < 0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(two_stacked_blocks),
      cmocka_unit_test(ring_edges_are_told_apart_by_their_chains),
      cmocka_unit_test(t_junction_is_refused),
      cmocka_unit_test(face_partly_on_the_boundary_is_refused),
      cmocka_unit_test(l_of_hexes_is_no_block),
      cmocka_unit_test(wrong_corners_are_refused),
      cmocka_unit_test(inverted_hexes_carry_the_rejected_structure),
      cmocka_unit_test(box_topology),
      cmocka_unit_test(l_prism_topology),
      cmocka_unit_test(cylinder_topology),
      cmocka_unit_test(torus_topology),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
