// The rejected block structure through the public ABI (libhexblocks.so): a shape whose forced
// sweep the engine refuses with HB_ERR_BLOCKS (the quarter bend at h = 0.25, one or two tets
// across its wall: its swept hexes invert) must leave the stage at HB_STAGE_GRAPH, the blocks results
// unavailable, and the refused hexes readable through HB_ARRAY_REJECTED_*, until the stage
// runs again or the mesh is replaced. Written in C++ only to mesh the CAD shape (test_shapes);
// everything else goes through the C functions.
#include <hexblocks/hexblocks.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "hex_checks.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

static hb_context *run_to_graph(const hb::MeshInput &in) {
  hb_context *ctx = nullptr;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_mesh(ctx, in.num_nodes(), in.xyz.data(), in.num_tets(), in.tets.data()), HB_OK);
  assert_int_equal(hb_set_node_classification(ctx, in.node_dim.data(), in.node_tag.data()), HB_OK);
  assert_int_equal(hb_set_boundary_triangles(ctx, int64_t(in.tri_tag.size()), in.tri.data(), in.tri_tag.data()), HB_OK);
  assert_int_equal(hb_set_feature_segments(ctx, int64_t(in.seg_tag.size()), in.seg.data(), in.seg_tag.data()), HB_OK);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_extract_graph(ctx), HB_OK);
  return ctx;
}

// The rejected arrays are there and consistent; returns the number of inverted hexes (by the
// tests' own scaled Jacobian).
static int check_rejected(const hb_context *ctx) {
  const double *xyz;
  const int64_t *hexes, *corners;
  const int32_t *block;
  int64_t nx, nh, nb, nc, num_blocks;
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_REJECTED_HEX_NODE_XYZ, &xyz, &nx), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_HEXES, &hexes, &nh), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_REJECTED_HEX_BLOCK, &block, &nb), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_BLOCK_CORNERS, &corners, &nc), HB_OK);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_REJECTED_BLOCKS, &num_blocks), HB_OK);
  assert_true(nh > 0 && nh % 8 == 0 && nx % 3 == 0);
  assert_int_equal(nb, nh / 8);
  assert_int_equal(nc, 8 * num_blocks);
  std::vector<hbtest::Vec3> x;
  for (int64_t i = 0; i < nx / 3; ++i) x.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  int inverted = 0;
  for (int64_t h = 0; h < nb; ++h) {
    assert_in_range(block[h], 0, num_blocks - 1);
    std::array<hb::Index, 8> hx;
    for (int k = 0; k < 8; ++k) {
      assert_in_range(hexes[8 * h + k], 0, nx / 3 - 1);
      hx[size_t(k)] = hb::Index(hexes[8 * h + k]);
    }
    inverted += hbtest::scaled_jacobian(x, hx) <= 0;
  }
  std::printf("  rejected: %lld blocks, %lld hexes, %d inverted\n", (long long)num_blocks, (long long)nb, inverted);
  return inverted;
}

static void inverted_sweep_is_kept_for_inspection(void **) {
  hb_context *ctx = run_to_graph(hbtest::mesh_shape("quarter_bend", 0.25));
  // Nothing rejected before the stage runs.
  const int64_t *p;
  int64_t n, v;
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_HEXES, &p, &n), HB_ERR_NO_RESULT);

  // In auto mode an inverted sweep is one more refusal, and a later method meshes the bend
  // (the tet split, or the boundary polycube when its mesh is the better).
  assert_int_equal(hb_mesh_blocks(ctx), HB_OK);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_BLOCK_METHOD, &v), HB_OK);
  std::printf("  auto: %s\n", hb_block_method_name(int(v)));
  assert_true(v == HB_BLOCKS_TET_SPLIT || v == HB_BLOCKS_BOUNDARY_POLYCUBE);
  double min_sj = 0;
  assert_int_equal(hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, &min_sj), HB_OK);
  assert_true(min_sj > 0);

  // The sweep forced: its inverted hexes are the stage's error.
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, HB_BLOCKS_SWEEP), HB_OK);
  assert_int_equal(hb_mesh_blocks(ctx), HB_ERR_BLOCKS);
  std::printf("  %s\n", hb_last_error(ctx));
  hb_stage stage;
  assert_int_equal(hb_get_stage(ctx, &stage), HB_OK);
  assert_int_equal(stage, HB_STAGE_GRAPH);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_HEXES, &p, &n), HB_ERR_NO_RESULT);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_BLOCKS, &v), HB_ERR_NO_RESULT);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_BLOCK_FACES, &v), HB_ERR_NO_RESULT);
  // The refusal says the hexes invert: the tests' own scaled Jacobian finds some.
  assert_true(check_rejected(ctx) > 0);

  // Running the stage again refuses again (the same structure, deterministic), and a new mesh
  // drops it.
  int64_t first;
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_HEXES, &p, &first), HB_OK);
  assert_int_equal(hb_mesh_blocks(ctx), HB_ERR_BLOCKS);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_HEXES, &p, &n), HB_OK);
  assert_int_equal(n, first);
  const hb::MeshInput box = hbtest::structured_box_mesh(2, 2, 2, 1, 1, 1);
  assert_int_equal(hb_set_mesh(ctx, box.num_nodes(), box.xyz.data(), box.num_tets(), box.tets.data()), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_REJECTED_HEXES, &p, &n), HB_ERR_NO_RESULT);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_REJECTED_BLOCKS, &v), HB_ERR_NO_RESULT);
  hb_destroy(ctx);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(inverted_sweep_is_kept_for_inspection),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
