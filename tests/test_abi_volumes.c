/* hb_set_tet_volumes: a mesh of two volumes (the unit cube cut at z = 1/2, the lower half tagged
 * 10, the upper 20) gets one conforming hex mesh whose hexes each lie in one volume, whose
 * interface nodes stay on the plane z = 1/2 and are shared by both sides, and whose hexes of
 * each volume fill exactly that volume. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "c_support/stage_calls.h"
#include "hexblocks/hexblocks.h"

enum { kLower = 10, kUpper = 20 };

/* The cube of 4 x 4 x 4 cells with its tets tagged by the half their centroid lies in. */
static hb_context *two_volume_cube(void) {
  hb_context *ctx = NULL;
  hbt_grid g;
  int64_t t;
  int32_t *tags;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hbt_grid_make(&g, 4, 4, 4, 0.0), 0);
  tags = malloc(sizeof(int32_t) * (size_t)g.num_tets);
  assert_non_null(tags);
  for (t = 0; t < g.num_tets; ++t) {
    double z = 0;
    int c;
    for (c = 0; c < 4; ++c) z += 0.25 * g.xyz[3 * g.tets[4 * t + c] + 2];
    tags[t] = z < 0.5 ? kLower : kUpper;
  }
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  assert_int_equal(hb_set_tet_volumes(ctx, tags), HB_OK);
  free(tags);
  hbt_grid_free(&g);
  return ctx;
}

static void run_all(hb_context *ctx, hb_status want_blocks) {
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_extract_graph(ctx), HB_OK);
  assert_int_equal(hb_mesh_blocks(ctx), want_blocks);
}

/* Volume of a hex in Gmsh order, as 6 tets around its 0-6 diagonal (exact for planar faces). */
static double hex_volume(const double *x, const int64_t *h) {
  static const int tet[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0;
  int k;
  for (k = 0; k < 6; ++k) {
    const int64_t t[4] = {h[tet[k][0]], h[tet[k][1]], h[tet[k][2]], h[tet[k][3]]};
    v += hbt_six_volume(x, t) / 6.0;
  }
  return v;
}

static void hexes_fill_each_volume_and_stay_in_it(void **state) {
  hb_context *ctx = two_volume_cube();
  const double *xyz;
  const int64_t *hexes;
  const int32_t *vol;
  int64_t nx, nh, nv, value, h;
  double filled[2] = {0, 0}, min_sj;
  int c;
  (void)state;
  run_all(ctx, HB_OK);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_VOLUMES, &value), HB_OK);
  assert_int_equal(value, 2);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_BLOCK_METHOD, &value), HB_OK);
  assert_int_equal(value, HB_BLOCKS_TET_SPLIT);
  assert_int_equal(hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, &min_sj), HB_OK);
  assert_true(min_sj > 0.2);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &xyz, &nx), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_HEXES, &hexes, &nh), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_VOLUME, &vol, &nv), HB_OK);
  assert_int_equal(nv, nh / 8);
  for (h = 0; h < nh / 8; ++h) {
    const int lower = vol[h] == kLower;
    assert_true(vol[h] == kLower || vol[h] == kUpper);
    for (c = 0; c < 8; ++c) {
      const double z = xyz[3 * hexes[8 * h + c] + 2];
      if (lower)
        assert_true(z <= 0.5 + 1e-12);
      else
        assert_true(z >= 0.5 - 1e-12);
    }
    filled[lower ? 0 : 1] += hex_volume(xyz, hexes + 8 * h);
  }
  assert_true(fabs(filled[0] - 0.5) < 1e-9);
  assert_true(fabs(filled[1] - 0.5) < 1e-9);
  hb_destroy(ctx);
}

static int by_xyz(const void *a, const void *b) {
  const double *p = a, *q = b;
  int k;
  for (k = 0; k < 3; ++k)
    if (p[k] != q[k]) return p[k] < q[k] ? -1 : 1;
  return 0;
}

/* The interface is one sheet of nodes: no two hex nodes at one place (no duplicated interface),
 * and the nodes on z = 1/2 exactly as many as the tet split puts on the 32 interface triangles
 * of the 4 x 4 grid: 25 vertices, 56 edge midpoints, 32 face centres. */
static void interface_nodes_are_shared_and_on_the_plane(void **state) {
  hb_context *ctx = two_volume_cube();
  const double *xyz;
  double *sorted;
  int64_t nx, i, on_plane = 0;
  (void)state;
  run_all(ctx, HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &xyz, &nx), HB_OK);
  for (i = 0; i < nx / 3; ++i)
    if (fabs(xyz[3 * i + 2] - 0.5) < 1e-12) ++on_plane;
  assert_int_equal(on_plane, 25 + 56 + 32);
  sorted = malloc(sizeof(double) * (size_t)nx);
  assert_non_null(sorted);
  memcpy(sorted, xyz, sizeof(double) * (size_t)nx);
  qsort(sorted, (size_t)(nx / 3), 3 * sizeof(double), by_xyz);
  for (i = 1; i < nx / 3; ++i) assert_true(by_xyz(sorted + 3 * (i - 1), sorted + 3 * i) != 0);
  free(sorted);
  hb_destroy(ctx);
}

/* A method whose blocks could cross the interface is refused, saying why. */
static void another_method_forced_is_refused(void **state) {
  hb_context *ctx = two_volume_cube();
  (void)state;
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, HB_BLOCKS_POLYCUBE), HB_OK);
  run_all(ctx, HB_ERR_NOT_IMPLEMENTED);
  assert_non_null(strstr(hb_last_error(ctx), "volumes"));
  hb_destroy(ctx);
}

/* One tag (7) for every tet is one volume: the cube goes to its own method, every hex has the tag. */
static void one_tag_is_one_volume(void **state) {
  hb_context *ctx = NULL;
  hbt_grid g;
  int32_t *tags;
  const int32_t *vol;
  int64_t value, nv, h;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.0), 0);
  tags = malloc(sizeof(int32_t) * (size_t)g.num_tets);
  assert_non_null(tags);
  for (h = 0; h < g.num_tets; ++h) tags[h] = 7;
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  assert_int_equal(hb_set_tet_volumes(ctx, tags), HB_OK);
  run_all(ctx, HB_OK);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_VOLUMES, &value), HB_OK);
  assert_int_equal(value, 1);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_BLOCK_METHOD, &value), HB_OK);
  assert_int_equal(value, HB_BLOCKS_POLYCUBE);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_VOLUME, &vol, &nv), HB_OK);
  assert_true(nv > 0);
  for (h = 0; h < nv; ++h) assert_int_equal(vol[h], 7);
  free(tags);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

static void misuse_is_refused(void **state) {
  hb_context *ctx = NULL;
  int32_t tag = 0;
  (void)state;
  assert_int_equal(hb_set_tet_volumes(NULL, &tag), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_tet_volumes(ctx, &tag), HB_ERR_STATE);
  assert_int_equal(hb_set_tet_volumes(ctx, NULL), HB_ERR_NULL_ARGUMENT);
  hb_destroy(ctx);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(hexes_fill_each_volume_and_stay_in_it),
      cmocka_unit_test(interface_nodes_are_shared_and_on_the_plane),
      cmocka_unit_test(another_method_forced_is_refused),
      cmocka_unit_test(one_tag_is_one_volume),
      cmocka_unit_test(misuse_is_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
