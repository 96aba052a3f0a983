/*
 * The pipeline through the C ABI (C99): stage order, results per stage, bad meshes and bad
 * classifications with their specific statuses (the context stays usable after each), inverted
 * tets, invalidation of later stages, cancellation through the progress callback, and the
 * stages that may not be implemented yet (graph, blocks).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <math.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "c_support/stage_calls.h"
#include "hexblocks/hexblocks.h"

/* ------------------------------------------------------------ helpers */

static hb_context *new_context(void) {
  hb_context *ctx = NULL;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_non_null(ctx);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 2), HB_OK);
  return ctx;
}

static hb_stage stage_of(const hb_context *ctx) {
  hb_stage s = (hb_stage)-1;
  assert_int_equal(hb_get_stage(ctx, &s), HB_OK);
  return s;
}

static void assert_status_msg(hb_status got, hb_status want, const hb_context *ctx, const char *what) {
  if (got != want)
    print_message("%s: got %d (%s: '%s'), expected %d (%s)\n", what, (int)got, hb_status_string(got),
                  hb_last_error(ctx), (int)want, hb_status_string(want));
  assert_int_equal(got, want);
  if (want != HB_OK) {
    assert_non_null(hb_last_error(ctx));
    if (strlen(hb_last_error(ctx)) == 0) print_message("%s: empty hb_last_error\n", what);
    assert_true(strlen(hb_last_error(ctx)) > 0);
  }
}

static int64_t result_int(const hb_context *ctx, hb_result key) {
  int64_t v = -1;
  assert_int_equal(hb_get_result_int(ctx, key, &v), HB_OK);
  return v;
}

static double result_double(const hb_context *ctx, hb_result key) {
  double v = -1;
  assert_int_equal(hb_get_result_double(ctx, key, &v), HB_OK);
  return v;
}

static void set_grid(hb_context *ctx, const hbt_grid *g) {
  assert_status_msg(hb_set_mesh(ctx, g->num_nodes, g->xyz, g->num_tets, g->tets), HB_OK, ctx, "hb_set_mesh");
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
}

/* The type and stage of every result key, as the header documents them. */
typedef struct key_info {
  int key;
  int is_int;
  hb_stage stage;
} key_info;

/* The rejected structure's keys: no stage that succeeds makes them exist (only a failure of
 * hb_mesh_blocks with HB_ERR_BLOCKS). */
#define REJECTED_ONLY ((hb_stage)(HB_STAGE_BLOCKS + 1))

static const key_info kResults[] = {
    {HB_RESULT_NUM_NODES, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_TETS, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_EDGES, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_BOUNDARY_TRIANGLES, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_SURFACES, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_CURVES, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_CORNERS, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_REORIENTED_TETS, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_COMPONENTS, 1, HB_STAGE_MESH},
    {HB_RESULT_MEAN_EDGE_LENGTH, 0, HB_STAGE_MESH},
    {HB_RESULT_ENERGY_INIT, 0, HB_STAGE_FIELD},
    {HB_RESULT_ENERGY_SMOOTH, 0, HB_STAGE_SMOOTH},
    {HB_RESULT_SMOOTH_ITERATIONS, 1, HB_STAGE_SMOOTH},
    {HB_RESULT_NUM_SINGULAR_FACES, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_IMPROPER_FACES, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_SINGULAR_TETS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_SINGULAR_POINTS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES_VALENCE3, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES_VALENCE5, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_DANGLING_ENDS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_BOUNDARY_LINES, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_BLOCKS, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_HEXES, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_HEX_MIN_SCALED_JACOBIAN, 0, HB_STAGE_BLOCKS},
    {HB_RESULT_HEX_MEAN_SCALED_JACOBIAN, 0, HB_STAGE_BLOCKS},
    {HB_RESULT_SECONDS_FIELD, 0, HB_STAGE_FIELD},
    {HB_RESULT_SECONDS_SMOOTH, 0, HB_STAGE_SMOOTH},
    {HB_RESULT_SECONDS_GRAPH, 0, HB_STAGE_GRAPH},
    {HB_RESULT_SECONDS_BLOCKS, 0, HB_STAGE_BLOCKS},
    {HB_RESULT_SECONDS_MESH, 0, HB_STAGE_MESH},
    {HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_IGNORED_LINES, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_TURNING_POINTS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_IMPROPER_FACES_IN_POINTS, 1, HB_STAGE_GRAPH},
    {HB_RESULT_NUM_BLOCK_FACES, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_BLOCK_EDGES, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_BLOCK_VERTICES, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_REJECTED_BLOCKS, 1, REJECTED_ONLY},
    {HB_RESULT_BLOCK_METHOD, 1, HB_STAGE_BLOCKS},
    {HB_RESULT_NUM_REMOVED_SLIVERS, 1, HB_STAGE_MESH},
    {HB_RESULT_NUM_VOLUMES, 1, HB_STAGE_MESH},
};
/* The first keys past the last ones the header defines. */
#define FIRST_UNUSED_RESULT 41
#define FIRST_UNUSED_ARRAY 32
#define NUM_RESULTS ((int)(sizeof kResults / sizeof kResults[0]))

enum { T_DOUBLE, T_INT32, T_INT64 };
static const key_info kArrays[] = {
    {HB_ARRAY_NODE_KIND, T_INT32, HB_STAGE_MESH},
    {HB_ARRAY_NODE_NORMAL, T_DOUBLE, HB_STAGE_MESH},
    {HB_ARRAY_FRAMES, T_DOUBLE, HB_STAGE_FIELD},
    {HB_ARRAY_ENERGY_HISTORY, T_DOUBLE, HB_STAGE_SMOOTH},
    {HB_ARRAY_SINGULAR_TETS, T_INT64, HB_STAGE_GRAPH},
    {HB_ARRAY_POINT_XYZ, T_DOUBLE, HB_STAGE_GRAPH},
    {HB_ARRAY_POINT_KIND, T_INT32, HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_OFFSETS, T_INT64, HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_XYZ, T_DOUBLE, HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_VALENCE, T_INT32, HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_KIND, T_INT32, HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_ENDS, T_INT64, HB_STAGE_GRAPH},
    {HB_ARRAY_HEX_NODE_XYZ, T_DOUBLE, HB_STAGE_BLOCKS},
    {HB_ARRAY_HEX_NODE_CLASS, T_INT32, HB_STAGE_BLOCKS},
    {HB_ARRAY_HEXES, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_HEX_BLOCK, T_INT32, HB_STAGE_BLOCKS},
    {HB_ARRAY_IMPROPER_FACE_XYZ, T_DOUBLE, HB_STAGE_GRAPH},
    {HB_ARRAY_DANGLING_XYZ, T_DOUBLE, HB_STAGE_GRAPH},
    {HB_ARRAY_HEX_NODE_ENTITY, T_INT32, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_CORNERS, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_FACE_CORNERS, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_FACE_BLOCKS, T_INT32, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_EDGE_CORNERS, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_EDGE_OFFSETS, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_EDGE_NODES, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_BLOCK_VERTICES, T_INT64, HB_STAGE_BLOCKS},
    {HB_ARRAY_TET_BLOCK, T_INT32, HB_STAGE_BLOCKS},
    {HB_ARRAY_REJECTED_HEX_NODE_XYZ, T_DOUBLE, REJECTED_ONLY},
    {HB_ARRAY_REJECTED_HEXES, T_INT64, REJECTED_ONLY},
    {HB_ARRAY_REJECTED_HEX_BLOCK, T_INT32, REJECTED_ONLY},
    {HB_ARRAY_REJECTED_BLOCK_CORNERS, T_INT64, REJECTED_ONLY},
    {HB_ARRAY_REMOVED_TETS, T_INT64, HB_STAGE_MESH},
    {HB_ARRAY_HEX_VOLUME, T_INT32, HB_STAGE_BLOCKS},
};
#define NUM_ARRAYS ((int)(sizeof kArrays / sizeof kArrays[0]))

static hb_status get_array_any(const hb_context *ctx, int key, int type, const void **data, int64_t *count) {
  hb_status s;
  if (type == T_DOUBLE) {
    const double *p = NULL;
    s = hb_get_array_double(ctx, (hb_array)key, &p, count);
    *data = p;
  } else if (type == T_INT32) {
    const int32_t *p = NULL;
    s = hb_get_array_int32(ctx, (hb_array)key, &p, count);
    *data = p;
  } else {
    const int64_t *p = NULL;
    s = hb_get_array_int64(ctx, (hb_array)key, &p, count);
    *data = p;
  }
  return s;
}

/* Every result and array: HB_OK when its stage is done (<= done), HB_ERR_NO_RESULT otherwise,
 * and HB_ERR_WRONG_TYPE through the getter of the other type. */
static void check_result_availability(const hb_context *ctx, hb_stage done) {
  int i;
  for (i = 0; i < NUM_RESULTS; ++i) {
    const key_info *k = &kResults[i];
    const hb_status want = k->stage <= done ? HB_OK : HB_ERR_NO_RESULT;
    int64_t iv;
    double dv;
    hb_status got = k->is_int ? hb_get_result_int(ctx, (hb_result)k->key, &iv)
                              : hb_get_result_double(ctx, (hb_result)k->key, &dv);
    if (got != want)
      print_message("result key %d at stage '%s': status %d, expected %d\n", k->key, hb_stage_name(done), got, want);
    assert_int_equal(got, want);
    got = k->is_int ? hb_get_result_double(ctx, (hb_result)k->key, &dv)
                    : hb_get_result_int(ctx, (hb_result)k->key, &iv);
    if (got != HB_ERR_WRONG_TYPE) print_message("result key %d through the wrong getter: status %d\n", k->key, got);
    assert_int_equal(got, HB_ERR_WRONG_TYPE);
  }
  for (i = 0; i < NUM_ARRAYS; ++i) {
    const key_info *k = &kArrays[i];
    const hb_status want = k->stage <= done ? HB_OK : HB_ERR_NO_RESULT;
    const void *data = &data;
    int64_t count = -1;
    int t;
    const hb_status got = get_array_any(ctx, k->key, k->is_int, &data, &count);
    if (got != want)
      print_message("array key %d at stage '%s': status %d, expected %d\n", k->key, hb_stage_name(done), got, want);
    assert_int_equal(got, want);
    assert_true(count >= 0);
    if (got == HB_OK && count > 0) assert_non_null(data);
    for (t = T_DOUBLE; t <= T_INT64; ++t) {
      if (t == k->is_int) continue;
      assert_int_equal(get_array_any(ctx, k->key, t, &data, &count), HB_ERR_WRONG_TYPE);
    }
  }
}

/* ------------------------------------------------------------ stage order */

static void test_stage_order(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  int32_t dim[1] = {3}, tag[1] = {1};
  int64_t tri[3] = {0, 1, 2}, seg[2] = {0, 1};
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 2, 2, 2, 0.0), 0);

  /* nothing before a mesh */
  assert_status_msg(hb_init_field(ctx), HB_ERR_STATE, ctx, "hb_init_field before hb_set_mesh");
  assert_status_msg(hb_smooth(ctx), HB_ERR_STATE, ctx, "hb_smooth before hb_set_mesh");
  assert_status_msg(hb_extract_graph(ctx), HB_ERR_STATE, ctx, "hb_extract_graph before hb_set_mesh");
  assert_status_msg(hb_mesh_blocks(ctx), HB_ERR_STATE, ctx, "hb_mesh_blocks before hb_set_mesh");
  assert_status_msg(hb_set_node_classification(ctx, dim, tag), HB_ERR_STATE, ctx, "classification before mesh");
  assert_status_msg(hb_set_boundary_triangles(ctx, 1, tri, tag), HB_ERR_STATE, ctx, "triangles before mesh");
  assert_status_msg(hb_set_feature_segments(ctx, 1, seg, tag), HB_ERR_STATE, ctx, "segments before mesh");
  assert_int_equal(stage_of(ctx), HB_STAGE_NONE);
  check_result_availability(ctx, HB_STAGE_NONE);

  set_grid(ctx, &g);
  check_result_availability(ctx, HB_STAGE_MESH);
  assert_status_msg(hb_smooth(ctx), HB_ERR_STATE, ctx, "hb_smooth before hb_init_field");
  assert_status_msg(hb_extract_graph(ctx), HB_ERR_STATE, ctx, "hb_extract_graph before hb_smooth");
  assert_status_msg(hb_mesh_blocks(ctx), HB_ERR_STATE, ctx, "hb_mesh_blocks before hb_extract_graph");
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH); /* a refused stage changes nothing */
  check_result_availability(ctx, HB_STAGE_MESH);

  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field");
  assert_int_equal(stage_of(ctx), HB_STAGE_FIELD);
  check_result_availability(ctx, HB_STAGE_FIELD);
  assert_status_msg(hb_extract_graph(ctx), HB_ERR_STATE, ctx, "hb_extract_graph before hb_smooth");
  assert_status_msg(hb_mesh_blocks(ctx), HB_ERR_STATE, ctx, "hb_mesh_blocks before hb_extract_graph");
  assert_int_equal(stage_of(ctx), HB_STAGE_FIELD);

  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth");
  assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);
  check_result_availability(ctx, HB_STAGE_SMOOTH);
  assert_status_msg(hb_mesh_blocks(ctx), HB_ERR_STATE, ctx, "hb_mesh_blocks before hb_extract_graph");
  assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);

  hbt_grid_free(&g);
  hb_destroy(ctx);
}

static void test_unknown_result_keys(void **state) {
  hb_context *ctx = new_context();
  const int bad[3] = {0, FIRST_UNUSED_RESULT, 100000};
  int i;
  (void)state;
  for (i = 0; i < 3; ++i) {
    int64_t iv, count;
    double dv;
    const double *dp;
    const int32_t *ip32;
    const int64_t *ip64;
    assert_int_equal(hb_get_result_int(ctx, (hb_result)bad[i], &iv), HB_ERR_UNKNOWN_KEY);
    assert_int_equal(hb_get_result_double(ctx, (hb_result)bad[i], &dv), HB_ERR_UNKNOWN_KEY);
    assert_int_equal(hb_get_array_double(ctx, (hb_array)(bad[i] == FIRST_UNUSED_RESULT ? FIRST_UNUSED_ARRAY : bad[i]), &dp, &count), HB_ERR_UNKNOWN_KEY);
    assert_int_equal(hb_get_array_int32(ctx, (hb_array)(bad[i] == FIRST_UNUSED_RESULT ? FIRST_UNUSED_ARRAY : bad[i]), &ip32, &count), HB_ERR_UNKNOWN_KEY);
    assert_int_equal(hb_get_array_int64(ctx, (hb_array)(bad[i] == FIRST_UNUSED_RESULT ? FIRST_UNUSED_ARRAY : bad[i]), &ip64, &count), HB_ERR_UNKNOWN_KEY);
  }
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ results of each stage */

static void check_mesh_results(const hb_context *ctx, const hbt_grid *g) {
  const int32_t *kind;
  const double *normal;
  int64_t n, i, corners = 0;
  const int64_t nb = hbt_grid_num_boundary(g);
  const int64_t faces = (4 * g->num_tets + nb) / 2;
  double h;
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_NODES), g->num_nodes);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_TETS), g->num_tets);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_BOUNDARY_TRIANGLES), nb);
  /* Euler characteristic of a ball: V - E + F - T = 1 */
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_EDGES), g->num_nodes + faces - g->num_tets - 1);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_COMPONENTS), 1);
  h = result_double(ctx, HB_RESULT_MEAN_EDGE_LENGTH);
  assert_true(isfinite(h) && h > 0 && h < 2);
  assert_true(result_double(ctx, HB_RESULT_SECONDS_MESH) >= 0);

  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_NODE_KIND, &kind, &n), HB_OK);
  assert_int_equal(n, g->num_nodes);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_NODE_NORMAL, &normal, &n), HB_OK);
  assert_int_equal(n, 3 * g->num_nodes);
  for (i = 0; i < g->num_nodes; ++i) {
    const double *nv = normal + 3 * i;
    const double len = sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
    const unsigned faces_of = hbt_grid_faces_of(g, i);
    const int on = hbt_popcount6(faces_of);
    assert_in_range(kind[i], 0, 3);
    /* a box: inner nodes are inner, face nodes surface, edge nodes curve, corners corner */
    assert_int_equal(kind[i], on == 0 ? 0 : on);
    if (kind[i] == 1) {
      int b = 0;
      assert_true(fabs(len - 1) < 1e-9);
      while (!(faces_of & (1u << b))) ++b;
      /* outward: -axis on the low face, +axis on the high one (the tapered top is tilted) */
      assert_true(nv[b / 2] * (b % 2 ? 1.0 : -1.0) > 0.9);
      if (g->xyz[3 * g->num_nodes - 1] == 1.0) assert_true(fabs(nv[b / 2] - (b % 2 ? 1.0 : -1.0)) < 1e-9);
    } else if (kind[i] == 0) {
      assert_true(len == 0);
    }
    corners += kind[i] == 3;
  }
  assert_int_equal(corners, 8);
}

static void check_features(const hb_context *ctx) {
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_SURFACES), 6);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_CURVES), 12);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_CORNERS), 8);
}

/* Frames: unit quaternions; on a surface node the normal is one of the frame's axes. */
static void check_frames(const hb_context *ctx, int64_t num_nodes) {
  const double *q, *normal;
  const int32_t *kind;
  int64_t n, i;
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q, &n), HB_OK);
  assert_int_equal(n, 4 * num_nodes);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_NODE_NORMAL, &normal, &n), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_NODE_KIND, &kind, &n), HB_OK);
  for (i = 0; i < num_nodes; ++i) {
    const double w = q[4 * i], x = q[4 * i + 1], y = q[4 * i + 2], z = q[4 * i + 3];
    const double len = sqrt(w * w + x * x + y * y + z * z);
    assert_true(isfinite(len));
    assert_true(fabs(len - 1) < 1e-9);
    if (kind[i] == 1) {
      double R[3][3];
      const double *nv = normal + 3 * i;
      double best = 0;
      int c;
      hbt_quat_matrix(q + 4 * i, R);
      for (c = 0; c < 3; ++c) {
        const double d = fabs(R[0][c] * nv[0] + R[1][c] * nv[1] + R[2][c] * nv[2]);
        if (d > best) best = d;
      }
      if (best < 1 - 1e-6) print_message("node %ld: no frame axis along the normal (best |cos| %.9f)\n", (long)i, best);
      assert_true(best > 1 - 1e-6);
    }
  }
}

static void check_smooth_results(const hb_context *ctx) {
  const double *hist;
  int64_t n, i, max_it = 0;
  const double e0 = result_double(ctx, HB_RESULT_ENERGY_INIT);
  const double e1 = result_double(ctx, HB_RESULT_ENERGY_SMOOTH);
  const int64_t it = result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, &max_it), HB_OK);
  assert_true(isfinite(e0) && e0 >= 0);
  assert_true(isfinite(e1) && e1 >= 0);
  assert_true(e1 <= e0 * (1 + 1e-9) + 1e-12);
  assert_in_range(it, 0, max_it);
  assert_true(result_double(ctx, HB_RESULT_SECONDS_SMOOTH) >= 0);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_ENERGY_HISTORY, &hist, &n), HB_OK);
  assert_int_equal(n, it + 1);
  /* before the first and after the last iteration */
  if (fabs(hist[0] - e0) > 1e-9 * (1 + e0)) print_message("energy history starts at %.17g, init energy %.17g\n", hist[0], e0);
  assert_true(fabs(hist[0] - e0) <= 1e-9 * (1 + e0));
  assert_true(hist[n - 1] == e1);
  for (i = 0; i < n; ++i) assert_true(isfinite(hist[i]));
}

static void test_results_per_stage(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  double e;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  set_grid(ctx, &g);
  check_mesh_results(ctx, &g);
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_REORIENTED_TETS), 0);
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field");
  check_features(ctx);
  check_frames(ctx, g.num_nodes);
  e = result_double(ctx, HB_RESULT_ENERGY_INIT);
  assert_true(isfinite(e) && e >= 0);
  assert_true(result_double(ctx, HB_RESULT_SECONDS_FIELD) >= 0);
  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth");
  check_smooth_results(ctx);
  check_frames(ctx, g.num_nodes);
  /* the mesh results are still there */
  check_mesh_results(ctx, &g);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

static void test_input_is_copied(void **state) {
  /* The caller may free or overwrite its arrays once hb_set_mesh returns. */
  hbt_grid g;
  hb_context *ctx = new_context();
  int64_t i;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 2, 2, 2, 0.0), 0);
  set_grid(ctx, &g);
  for (i = 0; i < 3 * g.num_nodes; ++i) g.xyz[i] = NAN;
  for (i = 0; i < 4 * g.num_tets; ++i) g.tets[i] = -1;
  hbt_grid_free(&g);
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field after freeing the input");
  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth after freeing the input");
  assert_true(isfinite(result_double(ctx, HB_RESULT_ENERGY_SMOOTH)));
  hb_destroy(ctx);
}

static void test_array_pointer_stable(void **state) {
  /* A context-owned array stays put across calls that run no stage. */
  hbt_grid g;
  hb_context *ctx = new_context();
  const double *a = NULL, *b = NULL;
  int64_t na = 0, nb = 0, iv;
  hb_stage st;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 2, 2, 2, 0.0), 0);
  set_grid(ctx, &g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &a, &na), HB_OK);
  assert_int_equal(hb_get_result_int(ctx, HB_RESULT_NUM_NODES, &iv), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 17), HB_OK);
  assert_int_equal(hb_get_stage(ctx, &st), HB_OK);
  assert_int_equal(hb_mesh_blocks(ctx), HB_ERR_STATE); /* refused: runs nothing */
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &b, &nb), HB_OK);
  assert_ptr_equal(a, b);
  assert_int_equal(na, nb);
  assert_int_equal(na, 4 * g.num_nodes);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ bad meshes */

typedef struct bad_mesh {
  const char *what;
  int64_t num_nodes, num_tets;
  double xyz[3 * 8];
  int64_t tets[4 * 4];
  hb_status expect;
} bad_mesh;

#define NAN_ NAN
#define INF_ HUGE_VAL

static void expect_bad_mesh(hb_context *ctx, const bad_mesh *b, const hbt_grid *good) {
  hb_status s;
  print_message("bad mesh: %s\n", b->what);
  s = hb_set_mesh(ctx, b->num_nodes, b->num_nodes > 0 ? b->xyz : NULL, b->num_tets, b->num_tets > 0 ? b->tets : NULL);
  assert_status_msg(s, b->expect, ctx, b->what);
  print_message("   -> %s: %s\n", hb_status_string(s), hb_last_error(ctx));
  if (b->expect == HB_ERR_INVALID_ARGUMENT && stage_of(ctx) != HB_STAGE_NONE) {
    /* refused before anything was done: the header does not say whether the previous mesh
     * goes (it says hb_set_mesh discards it); the implementation keeps it. Consistent either way. */
    print_message("   (the previous mesh and results were kept)\n");
    check_result_availability(ctx, stage_of(ctx));
  } else {
    assert_int_equal(stage_of(ctx), HB_STAGE_NONE);
    check_result_availability(ctx, HB_STAGE_NONE);
    assert_status_msg(hb_init_field(ctx), HB_ERR_STATE, ctx, "hb_init_field after a bad mesh");
  }
  /* the context stays usable */
  set_grid(ctx, good);
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field after a bad mesh then a good one");
  assert_int_equal(stage_of(ctx), HB_STAGE_FIELD);
}

/* a unit tet, and points around it */
#define TET_XYZ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1

static void test_bad_meshes(void **state) {
  static const bad_mesh cases[] = {
      {"no node, no tet", 0, 0, {0}, {0}, HB_ERR_MESH_EMPTY},
      {"nodes but no tet", 4, 0, {TET_XYZ}, {0}, HB_ERR_MESH_EMPTY},
      {"negative node count", -4, 1, {TET_XYZ}, {0, 1, 2, 3}, HB_ERR_INVALID_ARGUMENT},
      {"negative tet count", 4, -1, {TET_XYZ}, {0, 1, 2, 3}, HB_ERR_INVALID_ARGUMENT},
      {"NaN coordinate", 4, 1, {0, 0, 0, 1, 0, 0, 0, NAN_, 0, 0, 0, 1}, {0, 1, 2, 3}, HB_ERR_MESH_NONFINITE},
      {"infinite coordinate", 4, 1, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -INF_}, {0, 1, 2, 3}, HB_ERR_MESH_NONFINITE},
      {"index == num_nodes", 4, 1, {TET_XYZ}, {0, 1, 2, 4}, HB_ERR_MESH_INDEX},
      {"index far out of range", 4, 1, {TET_XYZ}, {0, 1, 2, INT64_MAX}, HB_ERR_MESH_INDEX},
      {"negative index", 4, 1, {TET_XYZ}, {0, -1, 2, 3}, HB_ERR_MESH_INDEX},
      {"repeated node", 4, 1, {TET_XYZ}, {0, 1, 1, 3}, HB_ERR_MESH_DEGENERATE},
      {"zero volume (4 coplanar nodes)", 4, 1, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 1, 2, 3}, HB_ERR_MESH_DEGENERATE},
      {"zero volume (4 collinear nodes)", 4, 1, {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0}, {0, 1, 2, 3}, HB_ERR_MESH_DEGENERATE},
      {"zero volume (tiny against its size)", 4, 1, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1e-15}, {0, 1, 2, 3}, HB_ERR_MESH_DEGENERATE},
      /* face (0,1,2) shared by three tets: apexes 3 and 5 above, 4 below */
      {"face shared by three tets", 6, 3,
       {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1, 0.2, 0.2, -1, 0.3, 0.3, 2},
       {0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5}, HB_ERR_MESH_NONMANIFOLD},
      /* two tets touching along edge (0,1) only: that edge has four boundary triangles */
      {"two tets sharing only an edge", 6, 2,
       {0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, 0.5, 1, 0.5, -1, 0, 0.5, -0.5, -1},
       {0, 1, 2, 3, 0, 1, 4, 5}, HB_ERR_MESH_NONMANIFOLD},
      /* two tets touching at node 0 only: two sheets of boundary meet there */
      {"two tets sharing only a node", 7, 2,
       {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1},
       {0, 1, 2, 3, 0, 4, 5, 6}, HB_ERR_MESH_NONMANIFOLD},
  };
  hbt_grid good;
  hb_context *ctx = new_context();
  size_t i;
  (void)state;
  assert_int_equal(hbt_grid_make(&good, 2, 2, 2, 0.0), 0);
  /* a good mesh first, so that each bad one also has to discard it */
  set_grid(ctx, &good);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) expect_bad_mesh(ctx, &cases[i], &good);
  hbt_grid_free(&good);
  hb_destroy(ctx);
}

static void test_bad_grid_meshes(void **state) {
  /* The same errors deep inside a real mesh (the offending element is not the first one). */
  hbt_grid good, bad;
  hb_context *ctx = new_context();
  int64_t mid;
  (void)state;
  assert_int_equal(hbt_grid_make(&good, 3, 3, 3, 0.0), 0);
  mid = hbt_grid_node(&good, 1, 2, 1);

  assert_int_equal(hbt_grid_make(&bad, 3, 3, 3, 0.0), 0);
  bad.xyz[3 * mid + 1] = NAN;
  assert_status_msg(hb_set_mesh(ctx, bad.num_nodes, bad.xyz, bad.num_tets, bad.tets), HB_ERR_MESH_NONFINITE, ctx, "NaN inside");
  hbt_grid_free(&bad);

  assert_int_equal(hbt_grid_make(&bad, 3, 3, 3, 0.0), 0);
  bad.tets[4 * (bad.num_tets - 3) + 2] = bad.num_nodes;
  assert_status_msg(hb_set_mesh(ctx, bad.num_nodes, bad.xyz, bad.num_tets, bad.tets), HB_ERR_MESH_INDEX, ctx, "index inside");
  hbt_grid_free(&bad);

  /* a repeated node in a tet far from the first */
  assert_int_equal(hbt_grid_make(&bad, 3, 3, 3, 0.0), 0);
  bad.tets[4 * 100 + 3] = bad.tets[4 * 100 + 1];
  assert_status_msg(hb_set_mesh(ctx, bad.num_nodes, bad.xyz, bad.num_tets, bad.tets), HB_ERR_MESH_DEGENERATE, ctx, "repeated node inside");
  hbt_grid_free(&bad);

  /* a duplicated tet: its four faces are shared by three tets */
  assert_int_equal(hbt_grid_make(&bad, 3, 3, 3, 0.0), 0);
  memcpy(bad.tets + 4 * 7, bad.tets + 4 * 50, 4 * sizeof(int64_t));
  assert_status_msg(hb_set_mesh(ctx, bad.num_nodes, bad.xyz, bad.num_tets, bad.tets), HB_ERR_MESH_NONMANIFOLD, ctx, "duplicated tet");
  hbt_grid_free(&bad);

  assert_int_equal(stage_of(ctx), HB_STAGE_NONE);
  set_grid(ctx, &good);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  hbt_grid_free(&good);
  hb_destroy(ctx);
}

static void test_inverted_tets(void **state) {
  hbt_grid g, ref;
  hb_context *ctx = new_context(), *ctx_ref = new_context();
  int64_t t, flipped = 0;
  const double *q, *qref;
  int64_t n, nref, i;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.0), 0);
  assert_int_equal(hbt_grid_make(&ref, 3, 3, 3, 0.0), 0);
  /* invert every third tet */
  for (t = 0; t < g.num_tets; t += 3) {
    int64_t *q4 = g.tets + 4 * t, s = q4[2];
    q4[2] = q4[3];
    q4[3] = s;
    ++flipped;
  }
  assert_status_msg(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK, ctx, "inverted tets");
  assert_int_equal(result_int(ctx, HB_RESULT_NUM_REORIENTED_TETS), flipped);
  print_message("%ld of %ld tets given inverted, %ld reoriented\n", (long)flipped, (long)g.num_tets,
                (long)result_int(ctx, HB_RESULT_NUM_REORIENTED_TETS));
  check_mesh_results(ctx, &g);
  set_grid(ctx_ref, &ref);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_init_field(ctx_ref), HB_OK);
  check_features(ctx);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q, &n), HB_OK);
  assert_int_equal(hb_get_array_double(ctx_ref, HB_ARRAY_FRAMES, &qref, &nref), HB_OK);
  assert_int_equal(n, nref);
  /* the same crosses as for the mesh given with every tet positive */
  for (i = 0; i < n / 4; ++i) assert_true(hbt_cross_distance(q + 4 * i, qref + 4 * i) < 1e-6);
  /* all inverted: every tet reoriented */
  for (t = 0; t < ref.num_tets; ++t) {
    int64_t *q4 = ref.tets + 4 * t, s = q4[0];
    q4[0] = q4[1];
    q4[1] = s;
  }
  assert_status_msg(hb_set_mesh(ctx_ref, ref.num_nodes, ref.xyz, ref.num_tets, ref.tets), HB_OK, ctx_ref, "all inverted");
  assert_int_equal(result_int(ctx_ref, HB_RESULT_NUM_REORIENTED_TETS), ref.num_tets);
  check_mesh_results(ctx_ref, &ref);
  hbt_grid_free(&g);
  hbt_grid_free(&ref);
  hb_destroy(ctx);
  hb_destroy(ctx_ref);
}

/* ------------------------------------------------------------ classification */

typedef struct classified {
  hbt_grid g;
  int32_t *dim, *tag, *tri_tag, *seg_tag;
  int64_t *tri, *seg;
  int64_t num_tri, num_seg;
  int with_nodes; /* expect_classification_error: set the node classification before triangles/segments */
} classified;

static void make_classified(classified *c, int n) {
  int64_t e, k;
  memset(c, 0, sizeof *c);
  assert_int_equal(hbt_grid_make(&c->g, n, n, n, 0.0), 0);
  c->dim = (int32_t *)malloc(sizeof(int32_t) * (size_t)c->g.num_nodes);
  c->tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)c->g.num_nodes);
  c->num_tri = hbt_grid_num_boundary(&c->g);
  c->tri = (int64_t *)malloc(sizeof(int64_t) * 3 * (size_t)c->num_tri);
  c->tri_tag = (int32_t *)malloc(sizeof(int32_t) * (size_t)c->num_tri);
  c->seg = (int64_t *)malloc(sizeof(int64_t) * 2 * 12 * (size_t)n);
  c->seg_tag = (int32_t *)malloc(sizeof(int32_t) * 12 * (size_t)n);
  assert_true(c->dim && c->tag && c->tri && c->tri_tag && c->seg && c->seg_tag);
  hbt_grid_classify(&c->g, c->dim, c->tag);
  assert_int_equal(hbt_grid_boundary(&c->g, c->tri, c->tri_tag), c->num_tri);
  c->with_nodes = 1;
  /* the 12 box edges, n segments each: the segment between two consecutive nodes on an edge
   * of the box (nodes on two faces) whose common faces are two bits */
  c->num_seg = 0;
  for (e = 0; e < c->g.num_nodes; ++e)
    for (k = 0; k < 3; ++k) {
      int ijk[3];
      int64_t other;
      unsigned common;
      const int64_t sx = n + 1;
      ijk[0] = (int)(e % sx);
      ijk[1] = (int)((e / sx) % sx);
      ijk[2] = (int)(e / (sx * sx));
      if (ijk[k] == n) continue;
      ijk[k] += 1;
      other = hbt_grid_node(&c->g, ijk[0], ijk[1], ijk[2]);
      common = hbt_grid_faces_of(&c->g, e) & hbt_grid_faces_of(&c->g, other);
      if (hbt_popcount6(common) == 2) {
        c->seg[2 * c->num_seg] = e;
        c->seg[2 * c->num_seg + 1] = other;
        c->seg_tag[c->num_seg++] = 100 + (int32_t)common;
      }
    }
  assert_int_equal(c->num_seg, 12 * n);
}

static void free_classified(classified *c) {
  free(c->dim);
  free(c->tag);
  free(c->tri);
  free(c->tri_tag);
  free(c->seg);
  free(c->seg_tag);
  hbt_grid_free(&c->g);
}

/* Sets the given classification; the inconsistency may be found by the set call or by
 * hb_init_field (which builds the features). Either must say `expect`. */
static void expect_classification_error(hb_context *ctx, classified *c, const char *what, hb_status expect,
                                        int which /* 0 nodes, 1 triangles, 2 segments */) {
  hb_status s;
  print_message("bad classification: %s\n", what);
  set_grid(ctx, &c->g);
  if (which == 0) {
    s = hb_set_node_classification(ctx, c->dim, c->tag);
  } else {
    /* a valid node classification, then the bad triangles or segments */
    if (c->with_nodes) assert_int_equal(hb_set_node_classification(ctx, c->dim, c->tag), HB_OK);
    s = which == 1 ? hb_set_boundary_triangles(ctx, c->num_tri, c->tri, c->tri_tag)
                   : hb_set_feature_segments(ctx, c->num_seg, c->seg, c->seg_tag);
  }
  if (s == HB_OK) {
    s = hb_init_field(ctx);
    print_message("   accepted by the set call, hb_init_field -> %s: %s\n", hb_status_string(s), hb_last_error(ctx));
  } else {
    print_message("   refused by the set call -> %s: %s\n", hb_status_string(s), hb_last_error(ctx));
  }
  assert_status_msg(s, expect, ctx, what);
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
}

static void test_classification(void **state) {
  classified c;
  hb_context *ctx = new_context();
  int64_t inner, face_node, saved, i;
  int32_t sd, st;
  (void)state;
  make_classified(&c, 3);

  /* the full classification of the box */
  set_grid(ctx, &c.g);
  assert_status_msg(hb_set_node_classification(ctx, c.dim, c.tag), HB_OK, ctx, "node classification");
  assert_status_msg(hb_set_boundary_triangles(ctx, c.num_tri, c.tri, c.tri_tag), HB_OK, ctx, "boundary triangles");
  assert_status_msg(hb_set_feature_segments(ctx, c.num_seg, c.seg, c.seg_tag), HB_OK, ctx, "feature segments");
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field with a classification");
  check_features(ctx);
  check_frames(ctx, c.g.num_nodes);

  /* node classification alone */
  set_grid(ctx, &c.g);
  assert_status_msg(hb_set_node_classification(ctx, c.dim, c.tag), HB_OK, ctx, "node classification alone");
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field with nodes only");
  check_features(ctx);

  /* a classification set after the field discards the field */
  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth");
  assert_status_msg(hb_set_node_classification(ctx, c.dim, c.tag), HB_OK, ctx, "classification again");
  assert_true(stage_of(ctx) <= HB_STAGE_MESH);

  inner = hbt_grid_node(&c.g, 1, 1, 1);
  face_node = hbt_grid_node(&c.g, 1, 1, 0);

  /* dimension outside 0..3 */
  sd = c.dim[inner];
  c.dim[inner] = 4;
  expect_classification_error(ctx, &c, "dimension 4", HB_ERR_CLASSIFICATION, 0);
  c.dim[inner] = -1;
  expect_classification_error(ctx, &c, "dimension -1", HB_ERR_CLASSIFICATION, 0);
  /* an inner node on a surface */
  c.dim[inner] = 2;
  st = c.tag[inner];
  c.tag[inner] = 1;
  expect_classification_error(ctx, &c, "inner node classified on a surface", HB_ERR_CLASSIFICATION, 0);
  c.dim[inner] = sd;
  c.tag[inner] = st;
  /* a boundary node in the volume */
  sd = c.dim[face_node];
  c.dim[face_node] = 3;
  expect_classification_error(ctx, &c, "boundary node classified in the volume", HB_ERR_CLASSIFICATION, 0);
  c.dim[face_node] = sd;

  /* triangles: node index out of range */
  saved = c.tri[4];
  c.tri[4] = c.g.num_nodes + 5;
  expect_classification_error(ctx, &c, "triangle with a node out of range", HB_ERR_MESH_INDEX, 1);
  c.tri[4] = -2;
  expect_classification_error(ctx, &c, "triangle with a negative node", HB_ERR_MESH_INDEX, 1);
  c.tri[4] = saved;
  /* a triangle that is not a face of the mesh */
  saved = c.tri[5];
  c.tri[5] = inner;
  expect_classification_error(ctx, &c, "triangle that is not a boundary face", HB_ERR_CLASSIFICATION, 1);
  c.tri[5] = saved;
  /* a boundary face listed twice (and so another one missing) */
  for (i = 0; i < 3; ++i) c.tri[3 * 1 + i] = c.tri[3 * 0 + i];
  expect_classification_error(ctx, &c, "boundary face listed twice", HB_ERR_CLASSIFICATION, 1);
  assert_int_equal(hbt_grid_boundary(&c.g, c.tri, c.tri_tag), c.num_tri);
  /* half of the boundary faces missing */
  {
    const int64_t all = c.num_tri;
    c.num_tri = all / 2;
    expect_classification_error(ctx, &c, "half of the boundary faces", HB_ERR_CLASSIFICATION, 1);
    c.num_tri = all;
  }
  /* a negative count */
  {
    const int64_t all = c.num_tri;
    c.num_tri = -1;
    expect_classification_error(ctx, &c, "negative number of triangles", HB_ERR_INVALID_ARGUMENT, 1);
    c.num_tri = all;
  }
  /* segments: node out of range, and a segment that is no mesh edge */
  saved = c.seg[3];
  c.seg[3] = c.g.num_nodes;
  expect_classification_error(ctx, &c, "segment with a node out of range", HB_ERR_MESH_INDEX, 2);
  c.seg[3] = saved;
  saved = c.seg[1];
  c.seg[1] = inner;
  expect_classification_error(ctx, &c, "segment that is not a mesh edge", HB_ERR_CLASSIFICATION, 2);
  c.seg[1] = saved;

  /* after all these failures, the good classification still works on the same context */
  set_grid(ctx, &c.g);
  assert_status_msg(hb_set_node_classification(ctx, c.dim, c.tag), HB_OK, ctx, "good classification at last");
  assert_status_msg(hb_set_boundary_triangles(ctx, c.num_tri, c.tri, c.tri_tag), HB_OK, ctx, "good triangles");
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field at last");
  check_features(ctx);

  /* a failed hb_init_field (bad classification) followed by a good classification */
  set_grid(ctx, &c.g);
  c.dim[inner] = 2;
  c.tag[inner] = 1;
  assert_int_equal(hb_set_node_classification(ctx, c.dim, c.tag) == HB_OK ? hb_init_field(ctx) : HB_ERR_CLASSIFICATION,
                   HB_ERR_CLASSIFICATION);
  hbt_grid_classify(&c.g, c.dim, c.tag);
  assert_status_msg(hb_set_node_classification(ctx, c.dim, c.tag), HB_OK, ctx, "fixed classification");
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field after fixing");
  check_features(ctx);

  free_classified(&c);
  hb_destroy(ctx);
}

static void test_triangles_without_node_classification(void **state) {
  /* hb_set_boundary_triangles is optional and independent: "Every boundary face of the tet mesh
   * must be listed exactly once", with or without a node classification. */
  classified c;
  hb_context *ctx = new_context();
  int64_t i, saved;
  (void)state;
  make_classified(&c, 3);
  c.with_nodes = 0;
  saved = c.tri[5];
  c.tri[5] = hbt_grid_node(&c.g, 1, 1, 1);
  expect_classification_error(ctx, &c, "triangles alone: one is not a boundary face", HB_ERR_CLASSIFICATION, 1);
  c.tri[5] = saved;
  for (i = 0; i < 3; ++i) c.tri[3 * 1 + i] = c.tri[3 * 0 + i];
  expect_classification_error(ctx, &c, "triangles alone: a face listed twice", HB_ERR_CLASSIFICATION, 1);
  assert_int_equal(hbt_grid_boundary(&c.g, c.tri, c.tri_tag), c.num_tri);
  c.num_tri /= 2;
  expect_classification_error(ctx, &c, "triangles alone: half of the faces", HB_ERR_CLASSIFICATION, 1);
  free_classified(&c);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ invalidation */

static void test_rerun_invalidates(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  const double *hist;
  int64_t n;
  double e;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  set_grid(ctx, &g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);

  /* re-running the field discards the smoothing */
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(stage_of(ctx), HB_STAGE_FIELD);
  assert_int_equal(hb_get_result_double(ctx, HB_RESULT_ENERGY_SMOOTH, &e), HB_ERR_NO_RESULT);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_ENERGY_HISTORY, &hist, &n), HB_ERR_NO_RESULT);
  check_result_availability(ctx, HB_STAGE_FIELD);
  check_frames(ctx, g.num_nodes);

  /* re-running the smoothing keeps the field */
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);
  check_result_availability(ctx, HB_STAGE_SMOOTH);

  /* a parameter change runs nothing and discards nothing */
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 3), HB_OK);
  assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_in_range(result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS), 0, 3);

  /* a new mesh discards everything after it */
  set_grid(ctx, &g);
  check_result_availability(ctx, HB_STAGE_MESH);
  assert_int_equal(hb_smooth(ctx), HB_ERR_STATE);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

static void test_smooth_zero_iterations(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  const double *q0, *q1;
  int64_t n0, n1;
  double *copy;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  set_grid(ctx, &g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q0, &n0), HB_OK);
  copy = (double *)malloc(sizeof(double) * (size_t)n0);
  assert_non_null(copy);
  memcpy(copy, q0, sizeof(double) * (size_t)n0);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 0), HB_OK);
  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth with 0 iterations");
  assert_int_equal(result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS), 0);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q1, &n1), HB_OK);
  assert_int_equal(n1, n0);
  check_smooth_results(ctx);
  {
    /* no iteration: the same crosses (the quaternion representing each may change) */
    int64_t i;
    double worst = 0;
    for (i = 0; i < n0 / 4; ++i) {
      const double d = hbt_cross_distance(copy + 4 * i, q1 + 4 * i);
      if (d > worst) worst = d;
    }
    if (worst > 1e-9) print_message("0 iterations changed the frames by up to %g\n", worst);
    assert_true(worst <= 1e-9);
  }
  free(copy);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ progress and cancelling */

/* c_support/stage_calls.h; here cancelling continues on every call after cancel_at, and every
 * call must report the stage being run. */
typedef hbt_progress progress_log;

static void watch(hb_context *ctx, progress_log *p, hb_stage expect, int cancel_at) {
  assert_int_equal(hbt_watch(ctx, p, cancel_at), HB_OK);
  p->cancel_after = 1;
  p->check_stage = 1;
  p->expect = expect;
}

static void test_progress_reports(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  progress_log p;
  int i;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  watch(ctx, &p, HB_STAGE_MESH, 0);
  set_grid(ctx, &g);
  print_message("hb_set_mesh: %d progress calls\n", p.calls);
  assert_int_equal(p.bad_stage, 0);
  assert_int_equal(p.bad_fraction, 0);

  for (i = 0; i < 2; ++i) {
    const hbt_stage_call *c = hbt_stage_call_of(i == 0 ? HB_STAGE_FIELD : HB_STAGE_SMOOTH);
    watch(ctx, &p, c->stage, 0);
    assert_int_equal(c->run(ctx), HB_OK);
    print_message("%s: %d progress calls\n", c->name, p.calls);
    assert_true(p.calls > 0);
    assert_int_equal(p.bad_stage, 0);
    assert_int_equal(p.bad_fraction, 0);
  }
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

static void cancel_stage(hb_context *ctx, hb_stage stage, int cancel_at) {
  progress_log p;
  hb_status s;
  watch(ctx, &p, stage, cancel_at);
  s = hbt_run_stage(ctx, stage);
  print_message("cancel %s at progress call %d: %s (%s)\n", hb_stage_name(stage), cancel_at, hb_status_string(s),
                hb_last_error(ctx));
  assert_status_msg(s, HB_ERR_CANCELLED, ctx, "cancelled stage");
  /* no call after the one that asked to stop */
  assert_int_equal(p.calls, cancel_at);
  assert_int_equal(stage_of(ctx), stage - 1);
  check_result_availability(ctx, (hb_stage)(stage - 1));
}

static void test_cancel(void **state) {
  hbt_grid g;
  hb_context *ctx = new_context();
  progress_log p;
  int field_calls, smooth_calls;
  const double *q;
  int64_t n;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  set_grid(ctx, &g);

  /* how many reports a full run gives */
  watch(ctx, &p, HB_STAGE_FIELD, 0);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  field_calls = p.calls;
  watch(ctx, &p, HB_STAGE_SMOOTH, 0);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  smooth_calls = p.calls;
  assert_true(field_calls > 0 && smooth_calls > 0);

  /* cancel the field at the first report, then half way (discards the smoothing as well) */
  cancel_stage(ctx, HB_STAGE_FIELD, 1);
  cancel_stage(ctx, HB_STAGE_FIELD, (field_calls + 1) / 2 > 0 ? (field_calls + 1) / 2 : 1);
  /* the context is reusable: no cancel -> HB_OK */
  watch(ctx, &p, HB_STAGE_FIELD, 0);
  assert_status_msg(hb_init_field(ctx), HB_OK, ctx, "hb_init_field after a cancel");
  assert_string_equal(hb_last_error(ctx), "");
  check_frames(ctx, g.num_nodes);

  /* cancel the smoothing: the field stays */
  cancel_stage(ctx, HB_STAGE_SMOOTH, 1);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q, &n), HB_OK);
  assert_int_equal(n, 4 * g.num_nodes);
  check_frames(ctx, g.num_nodes);
  cancel_stage(ctx, HB_STAGE_SMOOTH, smooth_calls > 1 ? smooth_calls / 2 + 1 : 1);
  /* without a callback at all */
  assert_int_equal(hb_set_progress_callback(ctx, NULL, NULL), HB_OK);
  assert_status_msg(hb_smooth(ctx), HB_OK, ctx, "hb_smooth after a cancel");
  check_smooth_results(ctx);

  /* cancelling hb_set_mesh, when it reports progress */
  watch(ctx, &p, HB_STAGE_MESH, 1);
  {
    const hb_status s = hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
    if (p.calls == 0) {
      print_message("hb_set_mesh reports no progress: its cancellation is not tested\n");
      assert_int_equal(s, HB_OK);
    } else {
      assert_status_msg(s, HB_ERR_CANCELLED, ctx, "cancelled hb_set_mesh");
      assert_int_equal(stage_of(ctx), HB_STAGE_NONE);
    }
  }
  assert_int_equal(hb_set_progress_callback(ctx, NULL, NULL), HB_OK);
  set_grid(ctx, &g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ graph and blocks */

static void check_graph(const hb_context *ctx, int64_t num_tets) {
  const int64_t *sing, *offsets, *ends;
  const int32_t *pkind, *valence, *lkind;
  const double *pxyz, *lxyz, *imp, *dang;
  int64_t ns, no, ne, npk, nv, nlk, npx, nlx, nimp, ndang, i, L, P;
  int64_t inner = 0, v3 = 0, v5 = 0, boundary_lines = 0;
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_SINGULAR_TETS, &sing, &ns), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_LINE_OFFSETS, &offsets, &no), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_LINE_ENDS, &ends, &ne), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_POINT_KIND, &pkind, &npk), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_LINE_VALENCE, &valence, &nv), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_LINE_KIND, &lkind, &nlk), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_POINT_XYZ, &pxyz, &npx), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_LINE_XYZ, &lxyz, &nlx), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_IMPROPER_FACE_XYZ, &imp, &nimp), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_DANGLING_XYZ, &dang, &ndang), HB_OK);
  L = nlk;
  P = npk;
  assert_int_equal(ns, result_int(ctx, HB_RESULT_NUM_SINGULAR_TETS));
  for (i = 0; i < ns; ++i) assert_in_range(sing[i], 0, num_tets - 1);
  assert_int_equal(no, L + 1);
  assert_int_equal(offsets[0], 0);
  for (i = 0; i < L; ++i) assert_true(offsets[i + 1] >= offsets[i]);
  assert_int_equal(nlx, 3 * offsets[L]);
  assert_int_equal(nv, L);
  assert_int_equal(ne, 2 * L);
  assert_int_equal(npx, 3 * P);
  for (i = 0; i < P; ++i) assert_in_range(pkind[i], HB_POINT_INNER, HB_POINT_CURVE);
  for (i = 0; i < 2 * L; ++i) assert_true(ends[i] >= -1 && ends[i] < P);
  for (i = 0; i < L; ++i) {
    assert_in_range(lkind[i], HB_LINE_INNER, HB_LINE_FEATURE);
    if (lkind[i] == HB_LINE_INNER) {
      ++inner;
      v3 += valence[i] == 3;
      v5 += valence[i] == 5;
    }
    if (lkind[i] == HB_LINE_BOUNDARY) ++boundary_lines;
    assert_true(valence[i] == 0 || valence[i] == 3 || valence[i] == 5);
  }
  for (i = 0; i < nlx; ++i) assert_true(isfinite(lxyz[i]));
  assert_int_equal(inner, result_int(ctx, HB_RESULT_NUM_LINES));
  assert_int_equal(v3, result_int(ctx, HB_RESULT_NUM_LINES_VALENCE3));
  assert_int_equal(v5, result_int(ctx, HB_RESULT_NUM_LINES_VALENCE5));
  assert_int_equal(boundary_lines, result_int(ctx, HB_RESULT_NUM_BOUNDARY_LINES));
  assert_int_equal(nimp, 3 * result_int(ctx, HB_RESULT_NUM_IMPROPER_FACES));
  assert_int_equal(ndang, 3 * result_int(ctx, HB_RESULT_NUM_DANGLING_ENDS));
  assert_true(result_int(ctx, HB_RESULT_NUM_SINGULAR_FACES) >= result_int(ctx, HB_RESULT_NUM_IMPROPER_FACES));
  assert_true(result_int(ctx, HB_RESULT_NUM_SINGULAR_POINTS) >= 0);
  assert_true(result_int(ctx, HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS) >= 0);
  assert_true(result_double(ctx, HB_RESULT_SECONDS_GRAPH) >= 0);
  print_message("graph: %ld singular faces, %ld singular tets, %ld points, %ld lines (%ld inner)\n",
                (long)result_int(ctx, HB_RESULT_NUM_SINGULAR_FACES), (long)ns, (long)P, (long)L, (long)inner);
}

/* The block complex through the ABI: sizes as the counts say, ids in range, edge chains from
 * their first corner to their second, every tet in a block; the grid box is a ball, so
 * V - E + F - B = 1 (the Euler characteristic of a ball, whatever the blocks). */
static void check_block_topology(const hb_context *ctx, int64_t num_hex_nodes, int64_t num_tets) {
  const int64_t *fc, *ec, *eo, *en, *vx;
  const int32_t *fb, *tb;
  int64_t nfc, nfb, nec, neo, nen, nvx, ntb, i;
  const int64_t nb = result_int(ctx, HB_RESULT_NUM_BLOCKS), nf = result_int(ctx, HB_RESULT_NUM_BLOCK_FACES),
                ne = result_int(ctx, HB_RESULT_NUM_BLOCK_EDGES), nv = result_int(ctx, HB_RESULT_NUM_BLOCK_VERTICES);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_FACE_CORNERS, &fc, &nfc), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_BLOCK_FACE_BLOCKS, &fb, &nfb), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_EDGE_CORNERS, &ec, &nec), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_EDGE_OFFSETS, &eo, &neo), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_EDGE_NODES, &en, &nen), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_VERTICES, &vx, &nvx), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_TET_BLOCK, &tb, &ntb), HB_OK);
  assert_int_equal(nfc, 4 * nf);
  assert_int_equal(nfb, 2 * nf);
  assert_int_equal(nec, 2 * ne);
  assert_int_equal(neo, ne + 1);
  assert_int_equal(nvx, nv);
  assert_int_equal(ntb, num_tets);
  assert_int_equal(nv - ne + nf - nb, 1);
  for (i = 0; i < nfc; ++i) assert_in_range(fc[i], 0, num_hex_nodes - 1);
  for (i = 0; i < nf; ++i) {
    assert_in_range(fb[2 * i], 0, nb - 1);
    assert_true(fb[2 * i + 1] == -1 || (fb[2 * i + 1] > fb[2 * i] && fb[2 * i + 1] < nb));
  }
  assert_int_equal(eo[0], 0);
  assert_int_equal(eo[ne], nen);
  for (i = 0; i < ne; ++i) {
    assert_true(eo[i + 1] - eo[i] >= 2);
    assert_int_equal(en[eo[i]], ec[2 * i]);
    assert_int_equal(en[eo[i + 1] - 1], ec[2 * i + 1]);
  }
  for (i = 0; i < nvx; ++i) assert_true(vx[i] >= 0 && vx[i] < num_hex_nodes && (i == 0 || vx[i] > vx[i - 1]));
  for (i = 0; i < ntb; ++i) assert_in_range(tb[i], 0, nb - 1);
  print_message("block complex: %ld vertices, %ld edges, %ld faces, %ld blocks\n", (long)nv, (long)ne, (long)nf, (long)nb);
}

static void check_blocks(const hb_context *ctx, int64_t num_tets) {
  const double *xyz;
  const int32_t *cls, *block;
  const int64_t *hexes;
  int64_t nx, nc, nh, nb, i, m, h;
  double jmin, jmean;
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &xyz, &nx), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_CLASS, &cls, &nc), HB_OK);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_HEXES, &hexes, &nh), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_BLOCK, &block, &nb), HB_OK);
  m = nc;
  h = result_int(ctx, HB_RESULT_NUM_HEXES);
  assert_true(h > 0);
  assert_int_equal(nx, 3 * m);
  assert_int_equal(nh, 8 * h);
  assert_int_equal(nb, h);
  for (i = 0; i < nh; ++i) assert_in_range(hexes[i], 0, m - 1);
  for (i = 0; i < nx; ++i) assert_true(isfinite(xyz[i]));
  /* "Gmsh node order, positive volume": a positive Jacobian at every corner of every hex
   * (Gmsh order: 0-3 the bottom face counter-clockwise seen from the top, 4-7 above them) */
  {
    static const int nb3[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                  {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    int64_t bad = 0;
    int c;
    for (i = 0; i < h; ++i)
      for (c = 0; c < 8; ++c) {
        const int64_t *hx = hexes + 8 * i;
        const int64_t t[4] = {hx[c], hx[nb3[c][0]], hx[nb3[c][1]], hx[nb3[c][2]]};
        if (!(hbt_six_volume(xyz, t) > 0)) ++bad;
      }
    if (bad) print_message("%ld hex corners with a non-positive Jacobian\n", (long)bad);
    assert_int_equal(bad, 0);
  }
  for (i = 0; i < m; ++i) assert_in_range(cls[i], HB_HEX_NODE_BLOCK_INTERIOR, HB_HEX_NODE_CORNER);
  for (i = 0; i < h; ++i) assert_in_range(block[i], 0, result_int(ctx, HB_RESULT_NUM_BLOCKS) - 1);
  /* a grid box: the singularity-free field's polycube made the blocks */
  assert_int_equal(result_int(ctx, HB_RESULT_BLOCK_METHOD), HB_BLOCKS_POLYCUBE);
  {
    /* Block corners: 8 hex nodes per block, each a node of one of that block's hexes. */
    const int64_t *corners;
    int64_t ncorners, k;
    assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_BLOCK_CORNERS, &corners, &ncorners), HB_OK);
    assert_int_equal(ncorners, 8 * result_int(ctx, HB_RESULT_NUM_BLOCKS));
    for (k = 0; k < ncorners; ++k) {
      int found = 0;
      assert_in_range(corners[k], 0, m - 1);
      for (i = 0; i < h && !found; ++i) {
        int c;
        if (block[i] != k / 8) continue;
        for (c = 0; c < 8; ++c) found = found || hexes[8 * i + c] == corners[k];
      }
      assert_true(found);
    }
  }
  check_block_topology(ctx, m, num_tets);
  jmin = result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN);
  jmean = result_double(ctx, HB_RESULT_HEX_MEAN_SCALED_JACOBIAN);
  assert_true(jmin > 0 && jmin <= jmean + 1e-12 && jmean <= 1 + 1e-12);
  print_message("blocks: %ld blocks, %ld hexes, scaled Jacobian min %.3f mean %.3f\n",
                (long)result_int(ctx, HB_RESULT_NUM_BLOCKS), (long)h, jmin, jmean);
}

static void test_graph_and_blocks(void **state) {
  /* These stages may not exist yet: HB_OK with consistent results, or HB_ERR_NOT_IMPLEMENTED
   * with a message and the earlier stages kept. Which one is printed. */
  hbt_grid g;
  hb_context *ctx = new_context();
  hb_status s;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.4), 0);
  set_grid(ctx, &g);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);

  s = hb_extract_graph(ctx);
  if (s == HB_ERR_NOT_IMPLEMENTED) {
    print_message("hb_extract_graph: NOT IMPLEMENTED (%s)\n", hb_last_error(ctx));
    assert_true(strlen(hb_last_error(ctx)) > 0);
    assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);
    check_result_availability(ctx, HB_STAGE_SMOOTH);
    assert_int_equal(hb_mesh_blocks(ctx), HB_ERR_STATE);
  } else {
    assert_status_msg(s, HB_OK, ctx, "hb_extract_graph");
    print_message("hb_extract_graph: implemented, HB_OK\n");
    assert_int_equal(stage_of(ctx), HB_STAGE_GRAPH);
    check_result_availability(ctx, HB_STAGE_GRAPH);
    check_graph(ctx, g.num_tets);
    s = hb_mesh_blocks(ctx);
    if (s == HB_ERR_NOT_IMPLEMENTED) {
      print_message("hb_mesh_blocks: NOT IMPLEMENTED (%s)\n", hb_last_error(ctx));
      assert_true(strlen(hb_last_error(ctx)) > 0);
      assert_int_equal(stage_of(ctx), HB_STAGE_GRAPH);
      check_result_availability(ctx, HB_STAGE_GRAPH);
    } else {
      assert_status_msg(s, HB_OK, ctx, "hb_mesh_blocks");
      print_message("hb_mesh_blocks: implemented, HB_OK\n");
      assert_int_equal(stage_of(ctx), HB_STAGE_BLOCKS);
      check_result_availability(ctx, HB_STAGE_BLOCKS);
      check_blocks(ctx, g.num_tets);
    }
    /* re-running the smoothing discards the graph (and blocks) */
    assert_int_equal(hb_smooth(ctx), HB_OK);
    assert_int_equal(stage_of(ctx), HB_STAGE_SMOOTH);
    check_result_availability(ctx, HB_STAGE_SMOOTH);
  }
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_stage_order),
      cmocka_unit_test(test_unknown_result_keys),
      cmocka_unit_test(test_results_per_stage),
      cmocka_unit_test(test_input_is_copied),
      cmocka_unit_test(test_array_pointer_stable),
      cmocka_unit_test(test_bad_meshes),
      cmocka_unit_test(test_bad_grid_meshes),
      cmocka_unit_test(test_inverted_tets),
      cmocka_unit_test(test_classification),
      cmocka_unit_test(test_triangles_without_node_classification),
      cmocka_unit_test(test_rerun_invalidates),
      cmocka_unit_test(test_smooth_zero_iterations),
      cmocka_unit_test(test_progress_reports),
      cmocka_unit_test(test_cancel),
      cmocka_unit_test(test_graph_and_blocks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
