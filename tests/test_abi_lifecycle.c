/*
 * The C ABI's lifecycle, NULL handling, version and names (C99, against libhexblocks.so only).
 *
 *  - hb_create / hb_destroy, independent contexts, hb_destroy(NULL);
 *  - every function of the header given NULL for each required pointer returns
 *    HB_ERR_NULL_ARGUMENT (and never crashes);
 *  - the version macros agree with hb_version() / hb_version_number();
 *  - hb_status_string: every status has its own non-empty string, unknown values too;
 *  - hb_stage_name.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "hexblocks/hexblocks.h"

#define HB_NUM_STATUS 21 /* HB_OK .. HB_ERR_INTERNAL */

static hb_context *new_context(void) {
  hb_context *ctx = NULL;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_non_null(ctx);
  return ctx;
}

static void assert_message(const hb_context *ctx) {
  const char *m = hb_last_error(ctx);
  assert_non_null(m);
  assert_true(strlen(m) > 0);
}

/* ------------------------------------------------------------ lifecycle */

static void test_create_destroy(void **state) {
  hb_context *ctx = NULL;
  hb_stage stage = HB_STAGE_BLOCKS;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_non_null(ctx);
  assert_int_equal(hb_get_stage(ctx, &stage), HB_OK);
  assert_int_equal(stage, HB_STAGE_NONE);
  assert_non_null(hb_last_error(ctx));
  assert_string_equal(hb_last_error(ctx), "");
  hb_destroy(ctx);
}

static void test_destroy_null(void **state) {
  (void)state;
  hb_destroy(NULL); /* documented no-op */
}

static void test_many_contexts_are_independent(void **state) {
  enum { N = 16 };
  hb_context *ctx[N];
  int i;
  (void)state;
  for (i = 0; i < N; ++i) ctx[i] = new_context();
  for (i = 0; i < N; ++i) assert_int_equal(hb_set_param_int(ctx[i], HB_PARAM_SMOOTH_MAX_ITERATIONS, 10 + i), HB_OK);
  for (i = 0; i < N; ++i) {
    int64_t v = -1;
    assert_int_equal(hb_get_param_int(ctx[i], HB_PARAM_SMOOTH_MAX_ITERATIONS, &v), HB_OK);
    assert_int_equal(v, 10 + i);
  }
  /* An error on one context leaves the others' messages alone. */
  assert_int_equal(hb_init_field(ctx[3]), HB_ERR_STATE);
  assert_message(ctx[3]);
  assert_string_equal(hb_last_error(ctx[4]), "");
  for (i = N - 1; i >= 0; --i) hb_destroy(ctx[i]);
}

static void test_create_destroy_with_results(void **state) {
  /* Destroying a context that holds a mesh and a field frees everything (checked under ASan). */
  hbt_grid g;
  hb_context *ctx = new_context();
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 2, 2, 2, 0.0), 0);
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  hbt_grid_free(&g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ NULL arguments */

static int progress_go_on(void *user, hb_stage stage, double fraction, const char *message) {
  (void)user;
  (void)stage;
  (void)fraction;
  (void)message;
  return 0;
}

static void test_null_context_everywhere(void **state) {
  const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const int64_t tet[4] = {0, 1, 2, 3};
  const int32_t dim[4] = {0, 0, 0, 0}, tag[4] = {1, 2, 3, 4};
  const int64_t tri[3] = {0, 1, 2}, seg[2] = {0, 1};
  int64_t iv = 0, count = 0;
  double dv = 0;
  const double *dp = NULL;
  const int32_t *ip32 = NULL;
  const int64_t *ip64 = NULL;
  hb_stage stage;
  (void)state;

  assert_int_equal(hb_create(NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_stage(NULL, &stage), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_mesh(NULL, 4, xyz, 1, tet), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_node_classification(NULL, dim, tag), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_boundary_triangles(NULL, 1, tri, tag), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_feature_segments(NULL, 1, seg, tag), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_param_int(NULL, HB_PARAM_NUM_THREADS, 1), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_param_double(NULL, HB_PARAM_FEATURE_ANGLE, 30.0), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_param_int(NULL, HB_PARAM_NUM_THREADS, &iv), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_param_double(NULL, HB_PARAM_FEATURE_ANGLE, &dv), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_progress_callback(NULL, progress_go_on, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_init_field(NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_smooth(NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_extract_graph(NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_mesh_blocks(NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_result_int(NULL, HB_RESULT_NUM_NODES, &iv), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_result_double(NULL, HB_RESULT_MEAN_EDGE_LENGTH, &dv), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_double(NULL, HB_ARRAY_FRAMES, &dp, &count), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int32(NULL, HB_ARRAY_NODE_KIND, &ip32, &count), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int64(NULL, HB_ARRAY_SINGULAR_TETS, &ip64, &count), HB_ERR_NULL_ARGUMENT);

  /* hb_last_error(NULL) is a constant message, never NULL. */
  assert_non_null(hb_last_error(NULL));
  assert_true(strlen(hb_last_error(NULL)) > 0);
}

static void test_null_pointers_with_context(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  int32_t *dim, *tag;
  int64_t *tri;
  int32_t *tri_tag;
  const int64_t seg[2] = {0, 1};
  const int32_t seg_tag[1] = {7};
  const double *dp = (const double *)&g;
  const int32_t *ip32 = (const int32_t *)&g;
  const int64_t *ip64 = (const int64_t *)&g;
  int64_t count = 0, nb;
  hb_stage stage;
  (void)state;

  assert_int_equal(hbt_grid_make(&g, 2, 2, 2, 0.0), 0);
  dim = (int32_t *)malloc(sizeof(int32_t) * (size_t)g.num_nodes);
  tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)g.num_nodes);
  nb = hbt_grid_num_boundary(&g);
  tri = (int64_t *)malloc(sizeof(int64_t) * 3 * (size_t)nb);
  tri_tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)nb);
  assert_true(dim && tag && tri && tri_tag);
  hbt_grid_classify(&g, dim, tag);
  assert_int_equal(hbt_grid_boundary(&g, tri, tri_tag), nb);

  assert_int_equal(hb_get_stage(ctx, NULL), HB_ERR_NULL_ARGUMENT);

  /* hb_set_mesh: xyz or tets NULL with a positive count. */
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, NULL, g.num_tets, g.tets), HB_ERR_NULL_ARGUMENT);
  assert_message(ctx);
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, NULL), HB_ERR_NULL_ARGUMENT);
  assert_message(ctx);
  assert_int_equal(hb_get_stage(ctx, &stage), HB_OK);
  assert_int_equal(stage, HB_STAGE_NONE);

  /* The context still works, and a success clears the message. */
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  assert_string_equal(hb_last_error(ctx), "");

  assert_int_equal(hb_set_node_classification(ctx, NULL, tag), HB_ERR_NULL_ARGUMENT);
  assert_message(ctx);
  assert_int_equal(hb_set_node_classification(ctx, dim, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_node_classification(ctx, NULL, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_boundary_triangles(ctx, nb, NULL, tri_tag), HB_ERR_NULL_ARGUMENT);
  assert_message(ctx);
  assert_int_equal(hb_set_boundary_triangles(ctx, nb, tri, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_set_feature_segments(ctx, 1, NULL, seg_tag), HB_ERR_NULL_ARGUMENT);
  assert_message(ctx);
  assert_int_equal(hb_set_feature_segments(ctx, 1, seg, NULL), HB_ERR_NULL_ARGUMENT);

  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_NUM_THREADS, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_FEATURE_ANGLE, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_NODES, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_result_double(ctx, HB_RESULT_MEAN_EDGE_LENGTH, NULL), HB_ERR_NULL_ARGUMENT);

  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_NODE_NORMAL, NULL, &count), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_NODE_NORMAL, &dp, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_NODE_KIND, NULL, &count), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_NODE_KIND, &ip32, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_SINGULAR_TETS, NULL, &count), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_SINGULAR_TETS, &ip64, NULL), HB_ERR_NULL_ARGUMENT);

  /* A NULL callback is allowed: it removes the callback. */
  assert_int_equal(hb_set_progress_callback(ctx, progress_go_on, NULL), HB_OK);
  assert_int_equal(hb_set_progress_callback(ctx, NULL, NULL), HB_OK);

  /* Zero counts need no arrays. */
  assert_int_equal(hb_set_boundary_triangles(ctx, 0, NULL, NULL), HB_OK);
  assert_int_equal(hb_set_feature_segments(ctx, 0, NULL, NULL), HB_OK);

  /* None of the NULL calls above broke the mesh: the pipeline still runs. */
  assert_int_equal(hb_get_stage(ctx, &stage), HB_OK);
  assert_int_equal(stage, HB_STAGE_MESH);
  assert_int_equal(hb_init_field(ctx), HB_OK);

  free(dim);
  free(tag);
  free(tri);
  free(tri_tag);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ version */

static void test_version(void **state) {
  char expect[64];
  (void)state;
  assert_int_equal(HB_VERSION_NUMBER, HB_VERSION_MAJOR * 10000 + HB_VERSION_MINOR * 100 + HB_VERSION_PATCH);
  assert_int_equal(hb_version_number(), HB_VERSION_NUMBER);
  snprintf(expect, sizeof expect, "%d.%d.%d", HB_VERSION_MAJOR, HB_VERSION_MINOR, HB_VERSION_PATCH);
  assert_non_null(hb_version());
  assert_string_equal(hb_version(), expect);
  assert_int_equal(HB_ABI_VERSION, 1);
  /* 0.1.0 at the time of writing: the library and this header are the same release. */
  assert_true(HB_VERSION_MAJOR >= 0 && HB_VERSION_MINOR >= 0 && HB_VERSION_PATCH >= 0);
  assert_true(HB_VERSION_MINOR < 100 && HB_VERSION_PATCH < 100);
}

/* ------------------------------------------------------------ names */

static void test_status_strings(void **state) {
  const char *s[HB_NUM_STATUS];
  const char *unknown[4];
  const int bad[4] = {HB_NUM_STATUS, 99, -1, 100000};
  int i, j;
  (void)state;
  /* the fixed values of the header */
  assert_int_equal(HB_OK, 0);
  assert_int_equal(HB_ERR_NULL_ARGUMENT, 1);
  assert_int_equal(HB_ERR_NOT_IMPLEMENTED, 7);
  assert_int_equal(HB_ERR_CANCELLED, 10);
  assert_int_equal(HB_ERR_MESH_EMPTY, 11);
  assert_int_equal(HB_ERR_CLASSIFICATION, 16);
  assert_int_equal(HB_ERR_INTERNAL, 20);
  for (i = 0; i < HB_NUM_STATUS; ++i) {
    s[i] = hb_status_string((hb_status)i);
    assert_non_null(s[i]);
    assert_true(strlen(s[i]) > 0);
    /* constant: the same pointer or at least the same text on a second call */
    assert_string_equal(hb_status_string((hb_status)i), s[i]);
  }
  for (i = 0; i < HB_NUM_STATUS; ++i)
    for (j = i + 1; j < HB_NUM_STATUS; ++j) {
      if (strcmp(s[i], s[j]) == 0) print_message("statuses %d and %d share the string '%s'\n", i, j, s[i]);
      assert_string_not_equal(s[i], s[j]);
    }
  for (i = 0; i < 4; ++i) {
    unknown[i] = hb_status_string((hb_status)bad[i]);
    assert_non_null(unknown[i]);
    assert_true(strlen(unknown[i]) > 0);
    for (j = 0; j < HB_NUM_STATUS; ++j) assert_string_not_equal(unknown[i], s[j]);
  }
}

static void test_stage_names(void **state) {
  const char *n[6];
  int i, j;
  (void)state;
  for (i = 0; i <= HB_STAGE_BLOCKS; ++i) {
    n[i] = hb_stage_name((hb_stage)i);
    assert_non_null(n[i]);
    assert_true(strlen(n[i]) > 0);
  }
  for (i = 0; i <= HB_STAGE_BLOCKS; ++i)
    for (j = i + 1; j <= HB_STAGE_BLOCKS; ++j) assert_string_not_equal(n[i], n[j]);
  /* the two names the header spells out */
  assert_string_equal(hb_stage_name(HB_STAGE_FIELD), "field");
  assert_string_equal(hb_stage_name(HB_STAGE_SMOOTH), "smooth");
  /* never NULL, even for a value outside the enum */
  assert_non_null(hb_stage_name((hb_stage)42));
  assert_non_null(hb_stage_name((hb_stage)-1));
  assert_true(strlen(hb_stage_name((hb_stage)42)) > 0);
}

/* The block methods' names: distinct, the ones the header spells out, "unknown" outside. */
static void test_block_method_names(void **state) {
  const char *n[7];
  int i, j;
  (void)state;
  for (i = 0; i < 7; ++i) {
    n[i] = hb_block_method_name(HB_BLOCKS_SWEEP + i);
    assert_non_null(n[i]);
    assert_string_not_equal(n[i], "unknown");
  }
  for (i = 0; i < 7; ++i)
    for (j = i + 1; j < 7; ++j) assert_string_not_equal(n[i], n[j]);
  assert_string_equal(hb_block_method_name(HB_BLOCKS_SWEEP), "sweep");
  assert_string_equal(hb_block_method_name(HB_BLOCKS_BOUNDARY_POLYCUBE), "boundary polycube");
  assert_string_equal(hb_block_method_name(0), "unknown");
  assert_string_equal(hb_block_method_name(HB_BLOCKS_TET_SPLIT), "tet split");
  assert_string_equal(hb_block_method_name(HB_BLOCKS_TET_SPLIT + 1), "unknown");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_block_method_names),
      cmocka_unit_test(test_create_destroy),
      cmocka_unit_test(test_destroy_null),
      cmocka_unit_test(test_many_contexts_are_independent),
      cmocka_unit_test(test_create_destroy_with_results),
      cmocka_unit_test(test_null_context_everywhere),
      cmocka_unit_test(test_null_pointers_with_context),
      cmocka_unit_test(test_version),
      cmocka_unit_test(test_status_strings),
      cmocka_unit_test(test_stage_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
