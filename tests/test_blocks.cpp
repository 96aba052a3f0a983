// Stage 4 (hb_mesh_blocks), singularity-free slice: the real pipeline (build_tet_mesh ->
// init_field -> smooth_field -> extract_graph -> mesh_blocks) on polycube-like shapes, checked
// from the outside: block counts, an independent scaled Jacobian, conformity, volume, boundary
// nodes on the tet boundary; unsupported fields must say NotImplemented.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "core/error.h"
#include "core/timer.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "hex_checks.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

// ------------------------------------------------------------------ pipeline

struct Run {
  TetMesh mesh;
  SingularityGraph graph;
  BlockMeshResult blocks;
  Status status = Status::Ok;
  std::string message;
  double seconds = 0;
};

static Run run_pipeline(const MeshInput &in, const Params &params = Params()) {
  Run r;
  r.mesh = build_tet_mesh(in, params, Progress());
  const FrameField init = init_field(r.mesh, params, Progress());
  const SmoothResult sm = smooth_field(r.mesh, init, params, Progress());
  r.graph = extract_graph(r.mesh, sm.frames, params, Progress());
  Timer timer;
  try {
    r.blocks = mesh_blocks(r.mesh, sm.frames, r.graph, params, Progress());
  } catch (const Error &e) {
    r.status = e.status();
    r.message = e.what();
  }
  r.seconds = timer.seconds();
  return r;
}

// ------------------------------------------------------------------ independent checks

// The independent geometric checks (scaled Jacobian, faces, volume) are in support/hex_checks.h.
struct Checks {
  double min_sj, mean_sj, volume_error, max_boundary_distance;
  int components;
};

// Conformity is asserted inside; numbers are returned for the shape-specific thresholds.
static Checks check_hex_mesh(const Run &r) {
  const BlockMeshResult &b = r.blocks;
  const std::vector<Vec3> &x = b.nodes;
  assert_int_equal(b.hexes.size(), b.hex_block.size());
  assert_int_equal(x.size(), b.node_class.size());
  Checks c{1e300, 0, 0, 0, 0};
  for (const auto &h : b.hexes) {
    const double q = scaled_jacobian(x, h);
    c.min_sj = std::min(c.min_sj, q);
    c.mean_sj += q;
  }
  c.mean_sj /= double(b.hexes.size());

  // Every quad shared by 2 hexes, or on the boundary (1).
  std::map<std::array<Index, 4>, std::vector<size_t>> faces;
  for (size_t h = 0; h < b.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) faces[face_key(b.hexes[h], f)].push_back(h);
  std::map<std::pair<Index, Index>, int> boundary_edges;
  std::vector<size_t> parent(b.hexes.size());
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto find = [&](size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<char> on_boundary(x.size(), 0);
  for (const auto &kv : faces) {
    assert_true(kv.second.size() == 1 || kv.second.size() == 2);
    if (kv.second.size() == 2) {
      parent[find(kv.second[0])] = find(kv.second[1]);
      continue;
    }
    const auto &h = b.hexes[kv.second[0]];
    for (int f = 0; f < 6; ++f) {
      if (face_key(h, f) != kv.first) continue;
      for (int e = 0; e < 4; ++e) {
        Index p = h[kHexFaces[f][e]], q = h[kHexFaces[f][(e + 1) % 4]];
        on_boundary[p] = 1;
        ++boundary_edges[{std::min(p, q), std::max(p, q)}];
      }
    }
  }
  // Closed boundary surface: each boundary quad edge in exactly 2 boundary quads.
  for (const auto &kv : boundary_edges) assert_int_equal(kv.second, 2);
  for (size_t h = 0; h < b.hexes.size(); ++h) c.components += find(h) == h;
  // The node classes agree with the boundary found here.
  for (size_t v = 0; v < x.size(); ++v)
    assert_int_equal(on_boundary[v] != 0, int(b.node_class[v]) >= int(HexNodeClass::Surface));

  c.volume_error = relative_volume_error(x, b.hexes, r.mesh);

  c.max_boundary_distance = max_boundary_distance(x, on_boundary, r.mesh);
  return c;
}

static void check_shape(const char *shape, double h, int expected_blocks, int expected_inner_faces) {
  const Run r = run_pipeline(hbtest::mesh_shape(shape, h));
  if (r.status != Status::Ok) std::printf("  %s: status %d: %s\n", shape, int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  const Checks c = check_hex_mesh(r);
  std::printf("  %-12s h %.3f  tets %d  blocks %d (faces %d inner, %d boundary)  hexes %zu  nodes %zu  SJ min %.4f mean %.4f (engine %.4f/%.4f)"
              "  volume error %.2e  boundary distance %.1e  %.2fs\n",
              shape, h, r.mesh.num_tets(), r.blocks.num_blocks, r.blocks.num_inner_block_faces,
              r.blocks.num_boundary_block_faces, r.blocks.hexes.size(), r.blocks.nodes.size(),
              c.min_sj, c.mean_sj, r.blocks.min_scaled_jacobian, r.blocks.mean_scaled_jacobian, c.volume_error,
              c.max_boundary_distance, r.seconds);
  assert_int_equal(r.blocks.num_blocks, expected_blocks);
  // Blocks meet face to face: every block face is inner (counted once) or on the boundary.
  assert_int_equal(r.blocks.num_inner_block_faces, expected_inner_faces);
  assert_int_equal(r.blocks.num_boundary_block_faces, 6 * expected_blocks - 2 * expected_inner_faces);
  assert_int_equal(c.components, 1);
  assert_true(c.min_sj > 0.3);
  assert_true(c.mean_sj > 0.85);
  assert_true(std::abs(c.min_sj - r.blocks.min_scaled_jacobian) < 1e-9);
  assert_true(c.volume_error < 0.01);
  assert_true(c.max_boundary_distance < 1e-6);
  // Block ids, every block non-empty, and its corners (independent checks: hex_checks.h).
  const std::string blocks =
      check_blocks(r.blocks.hexes, r.blocks.hex_block, r.blocks.num_blocks, r.blocks.block_corners);
  if (!blocks.empty()) std::printf("  blocks: %s\n", blocks.c_str());
  assert_true(blocks.empty());
}

// ------------------------------------------------------------------ tests

static const double kH = 0.15;

static void box_is_one_block(void **) {
  check_shape("box", kH, 1, 0);
  check_shape("box", kH / 2, 1, 0);
}
static void rotated_box_is_one_block(void **) {
  check_shape("rotated_box", kH, 1, 0);
  check_shape("rotated_box", kH / 2, 1, 0);
}
static void l_prism_is_three_blocks(void **) {
  check_shape("l_prism", kH, 3, 2);
  check_shape("l_prism", kH / 2, 3, 2);
}
static void t_prism_is_four_blocks(void **) {
  check_shape("t_prism", kH, 4, 3);
  check_shape("t_prism", kH / 2, 4, 3);
}

// A box with no classification (features from the dihedral angle) and unequal sides; the
// hex size from Params is honoured along every axis.
static void structured_box_with_hex_size(void **) {
  Params p;
  p.hex_size = 0.1;
  const Run r = run_pipeline(hbtest::structured_box_mesh(6, 5, 4, 1.2, 0.8, 0.4), p);
  assert_int_equal(int(r.status), int(Status::Ok));
  const Checks c = check_hex_mesh(r);
  std::printf("  structured box 1.2x0.8x0.4, hex size 0.1: blocks %d hexes %zu  SJ min %.4f\n", r.blocks.num_blocks,
              r.blocks.hexes.size(), c.min_sj);
  assert_int_equal(r.blocks.num_blocks, 1);
  assert_int_equal(r.blocks.hexes.size(), 12 * 8 * 4);
  assert_true(c.min_sj > 0.999);
}

// A tapered box (z stretched by 1 + taper x: the top face is a tilted plane, so the smoothed
// field bends and the polycube map is a real deformation, not the identity): still one block,
// valid hexes whose boundary nodes stay on the tilted face, and the smoothing pass never
// lowers the minimum scaled Jacobian.
static void tapered_box_is_one_deformed_block(void **) {
  MeshInput in = hbtest::structured_box_mesh(10, 10, 10, 1.0, 1.0, 1.0);
  const double taper = 0.3;
  for (size_t v = 0; v < in.xyz.size(); v += 3) in.xyz[v + 2] *= 1.0 + taper * in.xyz[v];
  Params p;
  p.hex_size = 0.1;
  const Run r = run_pipeline(in, p);
  if (r.status != Status::Ok) std::printf("  tapered box: status %d: %s\n", int(r.status), r.message.c_str());
  assert_int_equal(int(r.status), int(Status::Ok));
  const Checks c = check_hex_mesh(r);
  std::printf("  tapered box (taper %.1f): singular faces %lld  blocks %d  hexes %zu  SJ min %.4f (before smoothing "
              "%.4f) mean %.4f  volume error %.2e  boundary distance %.1e  %.2fs\n",
              taper, (long long)r.graph.num_singular_faces, r.blocks.num_blocks, r.blocks.hexes.size(), c.min_sj,
              r.blocks.min_scaled_jacobian_unsmoothed, c.mean_sj, c.volume_error, c.max_boundary_distance, r.seconds);
  assert_int_equal(r.blocks.num_blocks, 1);
  assert_int_equal(c.components, 1);
  assert_true(c.min_sj > 0.3);
  assert_true(c.mean_sj > 0.85);
  assert_true(r.blocks.min_scaled_jacobian >= r.blocks.min_scaled_jacobian_unsmoothed);
  assert_true(c.volume_error < 0.01);
  assert_true(c.max_boundary_distance < 1e-6);
}

// Which method made the blocks: the box is the field's polycube; two boxes apart are two
// components, which no field method and no polycube lays out: the tet split does, four blocks
// per tet, and the hex mesh is valid, conforming and of the tets' volume. (The slanted hole,
// once here, is the boundary polycube fallback's: test_boundary_polycube.cpp.)
static void two_components_get_the_tet_split(void **) {
  const Run one = run_pipeline(hbtest::structured_box_mesh(3, 3, 3, 1.0, 1.0, 1.0));
  assert_int_equal(int(one.status), int(Status::Ok));
  assert_int_equal(int(one.blocks.method), int(BlockMethod::Polycube));
  MeshInput two = hbtest::structured_box_mesh(3, 3, 3, 1.0, 1.0, 1.0);
  const MeshInput other = two;
  const int64_t n = two.num_nodes();
  for (size_t i = 0; i < other.xyz.size(); i += 3) two.xyz.insert(two.xyz.end(), {other.xyz[i] + 2.0, other.xyz[i + 1], other.xyz[i + 2]});
  for (int64_t v : other.tets) two.tets.push_back(v + n);
  const Run r = run_pipeline(two);
  std::printf("  two boxes: %d components: status %d: %s, %d blocks, %zu hexes\n", r.mesh.num_components,
              int(r.status), r.message.c_str(), r.blocks.num_blocks, r.blocks.hexes.size());
  assert_int_equal(r.mesh.num_components, 2);
  assert_int_equal(int(r.status), int(Status::Ok));
  assert_int_equal(int(r.blocks.method), int(BlockMethod::TetSplit));
  assert_int_equal(r.blocks.num_blocks, 4 * r.mesh.num_tets());
  const hbtest::HexMeshReport c = hbtest::check_hex_mesh(r.blocks, r.mesh);
  assert_string_equal(c.conformity.c_str(), "");
  assert_string_equal(c.blocks.c_str(), "");
  assert_true(c.min_sj > 0.2);
  assert_true(c.volume_error < 1e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_is_one_block),
      cmocka_unit_test(rotated_box_is_one_block),
      cmocka_unit_test(l_prism_is_three_blocks),
      cmocka_unit_test(t_prism_is_four_blocks),
      cmocka_unit_test(structured_box_with_hex_size),
      cmocka_unit_test(tapered_box_is_one_deformed_block),
      cmocka_unit_test(two_components_get_the_tet_split),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
