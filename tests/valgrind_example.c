/*
 * A C client of the ABI run under valgrind memcheck (CTest test valgrind_c_example, see
 * tests/valgrind.cmake): the whole pipeline on a small classified box with two OpenMP threads,
 * every result read, then misuse (NULLs, unknown keys, stages out of order, a bad mesh, a
 * cancelled stage) and a context destroyed mid-pipeline. Not a CMocka suite (the name has no
 * test_ prefix, so tests/CMakeLists.txt does not register it); exits 0 when every call returned
 * what it should, and valgrind's exit code reports memory errors and definite leaks.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "c_support/grid_mesh.h"
#include "hexblocks/hexblocks.h"

static int g_failures = 0;

#define EXPECT(call, want)                                                                       \
  do {                                                                                          \
    const hb_status s_ = (call);                                                                \
    if (s_ != (want)) {                                                                         \
      fprintf(stderr, "%s:%d: %s gave %s, expected %s\n", __FILE__, __LINE__, #call,            \
              hb_status_string(s_), hb_status_string(want));                                    \
      ++g_failures;                                                                             \
    }                                                                                           \
  } while (0)

static int cancel_first(void *user, hb_stage stage, double fraction, const char *message) {
  (void)user;
  (void)stage;
  (void)fraction;
  (void)message;
  return 1;
}

/* Reads every array and scalar result; returns a checksum so nothing is optimised away. */
static double read_all(const hb_context *ctx) {
  double sum = 0;
  int key;
  for (key = 1; key <= 32; ++key) {
    int64_t i = 0;
    double d = 0;
    if (hb_get_result_int(ctx, (hb_result)key, &i) == HB_OK) sum += (double)i;
    if (hb_get_result_double(ctx, (hb_result)key, &d) == HB_OK && key < 27) sum += d; /* not the timings */
  }
  for (key = 1; key <= 18; ++key) {
    const double *d = NULL;
    const int32_t *i32 = NULL;
    const int64_t *i64 = NULL;
    int64_t n = 0, k;
    if (hb_get_array_double(ctx, (hb_array)key, &d, &n) == HB_OK)
      for (k = 0; k < n; ++k) sum += d[k];
    if (hb_get_array_int32(ctx, (hb_array)key, &i32, &n) == HB_OK)
      for (k = 0; k < n; ++k) sum += i32[k];
    if (hb_get_array_int64(ctx, (hb_array)key, &i64, &n) == HB_OK)
      for (k = 0; k < n; ++k) sum += (double)i64[k];
  }
  return sum;
}

int main(void) {
  hbt_grid g;
  hb_context *ctx = NULL;
  int32_t *dim, *tag, *tri_tag;
  int64_t *tri, ntri;
  double sum;
  if (hbt_grid_make(&g, 3, 3, 3, 0.3) != 0) return 2;
  dim = (int32_t *)malloc(sizeof(int32_t) * (size_t)g.num_nodes);
  tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)g.num_nodes);
  tri = (int64_t *)malloc(sizeof(int64_t) * 3 * (size_t)hbt_grid_num_boundary(&g));
  tri_tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)hbt_grid_num_boundary(&g));
  if (!dim || !tag || !tri || !tri_tag) return 2;
  hbt_grid_classify(&g, dim, tag);
  ntri = hbt_grid_boundary(&g, tri, tri_tag);

  EXPECT(hb_create(&ctx), HB_OK);
  EXPECT(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 2), HB_OK);
  EXPECT(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 20), HB_OK);
  /* misuse first */
  EXPECT(hb_init_field(ctx), HB_ERR_STATE);
  EXPECT(hb_set_mesh(ctx, g.num_nodes, NULL, g.num_tets, g.tets), HB_ERR_NULL_ARGUMENT);
  EXPECT(hb_set_param_int(ctx, (hb_param)999, 1), HB_ERR_UNKNOWN_KEY);
  EXPECT(hb_set_param_double(ctx, HB_PARAM_NUM_THREADS, 1.0), HB_ERR_WRONG_TYPE);
  EXPECT(hb_set_node_classification(ctx, dim, tag), HB_ERR_STATE);
  EXPECT(hb_get_stage(NULL, NULL), HB_ERR_NULL_ARGUMENT);
  (void)hb_last_error(NULL);
  /* the pipeline with the box's CAD classification */
  EXPECT(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  EXPECT(hb_set_node_classification(ctx, dim, tag), HB_OK);
  EXPECT(hb_set_boundary_triangles(ctx, ntri, tri, tri_tag), HB_OK);
  EXPECT(hb_init_field(ctx), HB_OK);
  EXPECT(hb_smooth(ctx), HB_OK);
  EXPECT(hb_extract_graph(ctx), HB_OK);
  (void)hb_mesh_blocks(ctx); /* may be HB_ERR_NOT_IMPLEMENTED or a block status: memory only */
  sum = read_all(ctx);
  /* a cancelled re-run, then a bad mesh, then the pipeline again */
  EXPECT(hb_set_progress_callback(ctx, cancel_first, NULL), HB_OK);
  EXPECT(hb_smooth(ctx), HB_ERR_CANCELLED);
  sum += read_all(ctx);
  EXPECT(hb_set_progress_callback(ctx, NULL, NULL), HB_OK);
  {
    int64_t bad[4] = {0, 1, 2, -5};
    EXPECT(hb_set_mesh(ctx, g.num_nodes, g.xyz, 1, bad), HB_ERR_MESH_INDEX);
  }
  EXPECT(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  EXPECT(hb_init_field(ctx), HB_OK);
  sum += read_all(ctx);
  hb_destroy(ctx); /* mid-pipeline */
  hb_destroy(NULL);

  free(dim);
  free(tag);
  free(tri);
  free(tri_tag);
  hbt_grid_free(&g);
  printf("valgrind_example: %d failures (checksum %.6g)\n", g_failures, sum);
  return g_failures == 0 ? 0 : 1;
}
