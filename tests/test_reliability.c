/*
 * Reliability of the C ABI (C99): cancelling, tearing down, failed stages, determinism,
 * extreme scales, duplicate nodes and running out of memory.
 *
 *  - cancelling through the progress callback at its k-th call, for every k of every stage
 *    (hb_init_field, hb_smooth, hb_extract_graph): HB_ERR_CANCELLED, the stage counter does
 *    not move, the stage's (and later) results are HB_ERR_NO_RESULT, the earlier ones stay as
 *    they were; running again without cancelling gives results bit-identical to a run that was
 *    never cancelled (num_threads = 1);
 *  - hb_destroy after every stage, after a cancelled stage and with a callback set;
 *  - getters after a failed stage (cancelled, re-run of an early stage, out of order);
 *  - determinism: the same input twice with num_threads = 1 gives bit-identical frames, energy
 *    history and graph arrays; num_threads = 1 and 2 give frames within 1e-9 and equal graph
 *    counts;
 *  - the same box scaled by 1e12, 1e-12, 2^40, 2^-40, 1e3, 1e-3: the same crosses (every node's
 *    three axes within 1e-6, hbt_cross_distance) and the same counts. The quaternion chosen to
 *    represent a cross may differ (another element of the cube group) when the scale is not a
 *    power of two;
 *  - duplicate nodes: an unused copy is accepted (an isolated node with a valid frame); a copy
 *    used by some tets pinches the boundary: HB_ERR_MESH_NONMANIFOLD; a tet on coincident nodes:
 *    HB_ERR_MESH_DEGENERATE;
 *  - out of memory: `test_reliability --oom` (CTest test reliability_oom, tests/reliability.cmake)
 *    runs hb_set_mesh and the stages in forked children under a small RLIMIT_AS: each returns
 *    HB_OK or HB_ERR_OUT_OF_MEMORY, none is killed by a signal. Sanitizer builds cannot bound
 *    the address space (ASan/TSan reserve terabytes of shadow): the program exits 77 (skipped).
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "c_support/sanitized.h"
#include "c_support/stage_calls.h"
#include "hexblocks/hexblocks.h"


enum { MAX_ITERATIONS = 40, NUM_STAGES = 3 };

/* ------------------------------------------------------------------ helpers */

/* The three stages run by these tests, in order: the first NUM_STAGES entries of hbt_stage_calls (c_support/stage_calls.h): field, smooth, graph */

/* Arrays of the field, smooth and graph stages (and of the mesh, always present). */
typedef struct array_spec {
  hb_array key;
  char type; /* 'd' double, 'i' int32, 'l' int64 */
  hb_stage stage;
} array_spec;
static const array_spec k_arrays[] = {
    {HB_ARRAY_NODE_KIND, 'i', HB_STAGE_MESH},        {HB_ARRAY_NODE_NORMAL, 'd', HB_STAGE_MESH},
    {HB_ARRAY_FRAMES, 'd', HB_STAGE_FIELD},          {HB_ARRAY_ENERGY_HISTORY, 'd', HB_STAGE_SMOOTH},
    {HB_ARRAY_SINGULAR_TETS, 'l', HB_STAGE_GRAPH},   {HB_ARRAY_POINT_XYZ, 'd', HB_STAGE_GRAPH},
    {HB_ARRAY_POINT_KIND, 'i', HB_STAGE_GRAPH},      {HB_ARRAY_LINE_OFFSETS, 'l', HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_XYZ, 'd', HB_STAGE_GRAPH},        {HB_ARRAY_LINE_VALENCE, 'i', HB_STAGE_GRAPH},
    {HB_ARRAY_LINE_KIND, 'i', HB_STAGE_GRAPH},       {HB_ARRAY_LINE_ENDS, 'l', HB_STAGE_GRAPH},
    {HB_ARRAY_IMPROPER_FACE_XYZ, 'd', HB_STAGE_GRAPH}, {HB_ARRAY_DANGLING_XYZ, 'd', HB_STAGE_GRAPH}};
enum { NUM_ARRAYS = sizeof k_arrays / sizeof k_arrays[0] };

typedef struct result_spec {
  hb_result key;
  char type; /* 'd' or 'l' */
  hb_stage stage;
} result_spec;
static const result_spec k_results[] = {
    {HB_RESULT_NUM_NODES, 'l', HB_STAGE_MESH},
    {HB_RESULT_NUM_TETS, 'l', HB_STAGE_MESH},
    {HB_RESULT_NUM_BOUNDARY_TRIANGLES, 'l', HB_STAGE_MESH},
    {HB_RESULT_NUM_CORNERS, 'l', HB_STAGE_MESH},
    {HB_RESULT_ENERGY_INIT, 'd', HB_STAGE_FIELD},
    {HB_RESULT_ENERGY_SMOOTH, 'd', HB_STAGE_SMOOTH},
    {HB_RESULT_SMOOTH_ITERATIONS, 'l', HB_STAGE_SMOOTH},
    {HB_RESULT_NUM_SINGULAR_FACES, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_IMPROPER_FACES, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_SINGULAR_TETS, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_SINGULAR_POINTS, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES_VALENCE3, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_LINES_VALENCE5, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_DANGLING_ENDS, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_BOUNDARY_LINES, 'l', HB_STAGE_GRAPH},
    {HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS, 'l', HB_STAGE_GRAPH}};
enum { NUM_RESULTS = sizeof k_results / sizeof k_results[0] };

/* Every array and scalar result of a context, copied. */
typedef struct snapshot {
  hb_status array_status[NUM_ARRAYS];
  void *array[NUM_ARRAYS];
  int64_t count[NUM_ARRAYS];
  hb_status result_status[NUM_RESULTS];
  double result_d[NUM_RESULTS];
  int64_t result_l[NUM_RESULTS];
  hb_stage stage;
} snapshot;

static size_t elem_size(char type) { return type == 'd' ? sizeof(double) : type == 'i' ? sizeof(int32_t) : sizeof(int64_t); }

static void snapshot_take(const hb_context *ctx, snapshot *s) {
  int a;
  memset(s, 0, sizeof *s);
  assert_int_equal(hb_get_stage(ctx, &s->stage), HB_OK);
  for (a = 0; a < NUM_ARRAYS; ++a) {
    const void *data = NULL;
    int64_t n = 0;
    hb_status st;
    if (k_arrays[a].type == 'd')
      st = hb_get_array_double(ctx, k_arrays[a].key, (const double **)&data, &n);
    else if (k_arrays[a].type == 'i')
      st = hb_get_array_int32(ctx, k_arrays[a].key, (const int32_t **)&data, &n);
    else
      st = hb_get_array_int64(ctx, k_arrays[a].key, (const int64_t **)&data, &n);
    s->array_status[a] = st;
    /* the documented rule: a result exists exactly when its stage has completed */
    assert_int_equal(st, s->stage >= k_arrays[a].stage ? HB_OK : HB_ERR_NO_RESULT);
    if (st != HB_OK) continue;
    assert_true(n >= 0);
    s->count[a] = n;
    s->array[a] = malloc(elem_size(k_arrays[a].type) * (size_t)(n > 0 ? n : 1));
    assert_non_null(s->array[a]);
    if (n > 0) {
      assert_non_null(data);
      memcpy(s->array[a], data, elem_size(k_arrays[a].type) * (size_t)n);
    }
  }
  for (a = 0; a < NUM_RESULTS; ++a) {
    hb_status st = k_results[a].type == 'd' ? hb_get_result_double(ctx, k_results[a].key, &s->result_d[a])
                                            : hb_get_result_int(ctx, k_results[a].key, &s->result_l[a]);
    s->result_status[a] = st;
    assert_int_equal(st, s->stage >= k_results[a].stage ? HB_OK : HB_ERR_NO_RESULT);
  }
}

static void snapshot_free(snapshot *s) {
  int a;
  for (a = 0; a < NUM_ARRAYS; ++a) free(s->array[a]);
  memset(s, 0, sizeof *s);
}

static int64_t snapshot_result(const snapshot *s, hb_result key) {
  int a;
  for (a = 0; a < NUM_RESULTS; ++a)
    if (k_results[a].key == key) return s->result_l[a];
  return -1;
}

static const void *snapshot_array(const snapshot *s, hb_array key, int64_t *n) {
  int a;
  for (a = 0; a < NUM_ARRAYS; ++a)
    if (k_arrays[a].key == key) {
      *n = s->count[a];
      return s->array[a];
    }
  *n = 0;
  return NULL;
}

/* Bit-identical results of every stage up to `upto` (HB_STAGE_GRAPH: all). */
static void assert_snapshots_identical(const snapshot *a, const snapshot *b, hb_stage upto, const char *what) {
  int k;
  for (k = 0; k < NUM_ARRAYS; ++k) {
    if (k_arrays[k].stage > upto) continue;
    assert_int_equal(a->array_status[k], b->array_status[k]);
    if (a->count[k] != b->count[k]) print_message("%s: array %d has %ld vs %ld values\n", what, (int)k_arrays[k].key, (long)a->count[k], (long)b->count[k]);
    assert_int_equal(a->count[k], b->count[k]);
    if (a->count[k] > 0 && memcmp(a->array[k], b->array[k], elem_size(k_arrays[k].type) * (size_t)a->count[k]) != 0) {
      print_message("%s: array %d differs\n", what, (int)k_arrays[k].key);
      fail();
    }
  }
  for (k = 0; k < NUM_RESULTS; ++k) {
    if (k_results[k].stage > upto || k_results[k].stage == HB_STAGE_NONE) continue;
    assert_int_equal(a->result_status[k], b->result_status[k]);
    assert_memory_equal(&a->result_d[k], &b->result_d[k], sizeof(double));
    assert_int_equal(a->result_l[k], b->result_l[k]);
  }
}

/* Largest difference between two frame arrays, each quaternion up to its sign. */
static double frames_max_diff(const double *a, const double *b, int64_t count) {
  double worst = 0;
  int64_t v;
  int c;
  for (v = 0; v + 3 < count; v += 4) {
    double dp = 0, dm = 0;
    for (c = 0; c < 4; ++c) {
      dp = fmax(dp, fabs(a[v + c] - b[v + c]));
      dm = fmax(dm, fabs(a[v + c] + b[v + c]));
    }
    worst = fmax(worst, fmin(dp, dm));
  }
  return worst;
}

/* Progress (c_support/stage_calls.h): cancels on the cancel_at-th call only. */
typedef hbt_progress progress_state;

static hb_context *new_context(const hbt_grid *g, int num_threads) {
  hb_context *ctx = NULL;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_non_null(ctx);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, num_threads), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, MAX_ITERATIONS), HB_OK);
  if (g) {
    const hb_status s = hb_set_mesh(ctx, g->num_nodes, g->xyz, g->num_tets, g->tets);
    if (s != HB_OK) print_message("hb_set_mesh: %s: %s\n", hb_status_string(s), hb_last_error(ctx));
    assert_int_equal(s, HB_OK);
  }
  return ctx;
}

/* Runs stages first..last (indices into hbt_stage_calls), each must succeed. */
static void run_stages(hb_context *ctx, int first, int last) {
  int s;
  for (s = first; s <= last; ++s) {
    const hb_status st = hbt_stage_calls[s].run(ctx);
    if (st != HB_OK) print_message("%s: %s: %s\n", hbt_stage_calls[s].name, hb_status_string(st), hb_last_error(ctx));
    assert_int_equal(st, HB_OK);
  }
}

static hb_stage stage_of(const hb_context *ctx) {
  hb_stage st = HB_STAGE_NONE;
  assert_int_equal(hb_get_stage(ctx, &st), HB_OK);
  return st;
}

/* The full pipeline on a fresh context; its snapshot. */
static void reference_run(const hbt_grid *g, int num_threads, snapshot *out) {
  hb_context *ctx = new_context(g, num_threads);
  run_stages(ctx, 0, NUM_STAGES - 1);
  snapshot_take(ctx, out);
  hb_destroy(ctx);
}

static hbt_grid g_grid;     /* tapered 3x3x3 box: 64 nodes, 162 tets */
static snapshot g_ref;      /* its uncancelled pipeline, num_threads = 1 */

static int setup(void **state) {
  (void)state;
  if (hbt_grid_make(&g_grid, 3, 3, 3, 0.5) != 0) return -1;
  return 0;
}

static int teardown(void **state) {
  (void)state;
  snapshot_free(&g_ref);
  hbt_grid_free(&g_grid);
  return 0;
}

static const snapshot *reference(void) {
  if (g_ref.stage != HB_STAGE_GRAPH) reference_run(&g_grid, 1, &g_ref);
  return &g_ref;
}

/* ------------------------------------------------------------ cancelling */

/* How many times each stage calls the progress callback on the reference input. */
static void count_progress_calls(int calls[NUM_STAGES]) {
  progress_state p;
  hb_context *ctx = new_context(&g_grid, 1);
  int s;
  assert_int_equal(hbt_watch(ctx, &p, 0), HB_OK);
  for (s = 0; s < NUM_STAGES; ++s) {
    p.calls = 0;
    assert_int_equal(hbt_stage_calls[s].run(ctx), HB_OK);
    calls[s] = p.calls;
    assert_int_equal(p.bad_fraction, 0);
  }
  hb_destroy(ctx);
}

static void cancel_stage_at(int s, int k, int calls_in_stage) {
  const snapshot *ref = reference();
  progress_state p;
  snapshot before, after, rerun;
  hb_context *ctx = new_context(&g_grid, 1);
  hb_status st;
  if (s > 0) run_stages(ctx, 0, s - 1);
  snapshot_take(ctx, &before);
  assert_int_equal(hbt_watch(ctx, &p, k), HB_OK);
  st = hbt_stage_calls[s].run(ctx);
  if (k <= calls_in_stage) {
    if (st != HB_ERR_CANCELLED)
      print_message("%s cancelled at call %d/%d: %s\n", hbt_stage_calls[s].name, k, calls_in_stage, hb_status_string(st));
    assert_int_equal(st, HB_ERR_CANCELLED);
    assert_int_equal(p.calls, k); /* no call after the one that cancelled */
    assert_true(strlen(hb_last_error(ctx)) > 0);
    /* the stage counter did not move; the cancelled stage has no result, earlier ones stay */
    assert_int_equal(stage_of(ctx), before.stage);
    snapshot_take(ctx, &after); /* checks NO_RESULT for this stage and the later ones */
    assert_snapshots_identical(&before, &after, before.stage, "after cancelling");
    snapshot_free(&after);
  } else {
    assert_int_equal(st, HB_OK); /* past the last call: nothing to cancel */
  }
  /* without cancelling: bit-identical to a run never cancelled */
  p.cancel_at = 0;
  run_stages(ctx, st == HB_OK ? s + 1 : s, NUM_STAGES - 1);
  snapshot_take(ctx, &rerun);
  assert_int_equal(stage_of(ctx), hbt_stage_calls[NUM_STAGES - 1].stage);
  assert_snapshots_identical(ref, &rerun, HB_STAGE_GRAPH, "re-run after cancelling");
  snapshot_free(&rerun);
  snapshot_free(&before);
  hb_destroy(ctx);
}

static void test_cancel_every_call_of_every_stage(void **state) {
  int calls[NUM_STAGES], s, k, tried = 0;
  (void)state;
  count_progress_calls(calls);
  for (s = 0; s < NUM_STAGES; ++s) {
    print_message("%s: %d progress calls\n", hbt_stage_calls[s].name, calls[s]);
    assert_true(calls[s] >= 1); /* every stage can be cancelled */
    for (k = 1; k <= calls[s] + 1; ++k) {
      /* every call up to 64, then a sample (long stages on bigger meshes) */
      if (k > 64 && k != calls[s] && k != calls[s] + 1 && k % 16 != 0) continue;
      cancel_stage_at(s, k, calls[s]);
      ++tried;
    }
  }
  print_message("%d cancelled-and-re-run pipelines checked\n", tried);
}

/* Cancelling the same stage twice in a row, then an earlier stage, on one context. */
static void test_cancel_repeatedly_on_one_context(void **state) {
  progress_state p;
  snapshot got;
  hb_context *ctx = new_context(&g_grid, 1);
  (void)state;
  assert_int_equal(hbt_watch(ctx, &p, 0), HB_OK);
  run_stages(ctx, 0, 0);
  p.calls = 0;
  p.cancel_at = 1;
  assert_int_equal(hb_smooth(ctx), HB_ERR_CANCELLED);
  p.calls = 0;
  assert_int_equal(hb_smooth(ctx), HB_ERR_CANCELLED);
  p.calls = 0;
  assert_int_equal(hb_init_field(ctx), HB_ERR_CANCELLED); /* discards the field too */
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
  assert_int_equal(hb_smooth(ctx), HB_ERR_STATE); /* no field any more */
  p.cancel_at = 0;
  run_stages(ctx, 0, NUM_STAGES - 1);
  snapshot_take(ctx, &got);
  assert_snapshots_identical(reference(), &got, HB_STAGE_GRAPH, "after repeated cancels");
  snapshot_free(&got);
  hb_destroy(ctx);
}

/* ------------------------------------------------------ teardown, failures */

static void test_destroy_mid_pipeline(void **state) {
  int last;
  (void)state;
  hb_destroy(NULL);
  {
    hb_context *ctx = new_context(NULL, 1); /* nothing set */
    hb_destroy(ctx);
  }
  for (last = -1; last < NUM_STAGES; ++last) {
    progress_state p;
    hb_context *ctx = new_context(&g_grid, 1);
    assert_int_equal(hbt_watch(ctx, &p, 0), HB_OK);
    if (last >= 0) run_stages(ctx, 0, last);
    hb_destroy(ctx); /* with every stage's results alive */
  }
  for (last = 0; last < NUM_STAGES; ++last) {
    progress_state p;
    hb_context *ctx = new_context(&g_grid, 1);
    if (last > 0) run_stages(ctx, 0, last - 1);
    assert_int_equal(hbt_watch(ctx, &p, 1), HB_OK);
    assert_int_equal(hbt_stage_calls[last].run(ctx), HB_ERR_CANCELLED);
    hb_destroy(ctx); /* right after a cancelled stage */
  }
  {
    /* results read, then the mesh replaced (arrays invalidated), then destroyed */
    hb_context *ctx = new_context(&g_grid, 1);
    snapshot s;
    run_stages(ctx, 0, NUM_STAGES - 1);
    snapshot_take(ctx, &s);
    assert_int_equal(hb_set_mesh(ctx, g_grid.num_nodes, g_grid.xyz, g_grid.num_tets, g_grid.tets), HB_OK);
    snapshot_free(&s);
    snapshot_take(ctx, &s); /* mesh results only */
    assert_int_equal(s.stage, HB_STAGE_MESH);
    snapshot_free(&s);
    hb_destroy(ctx);
  }
}

static void test_getters_after_failed_stage(void **state) {
  progress_state p;
  snapshot s;
  hb_context *ctx = new_context(&g_grid, 1);
  const double *d = NULL;
  int64_t n = 0;
  (void)state;
  /* out of order: refused, nothing computed */
  assert_int_equal(hb_smooth(ctx), HB_ERR_STATE);
  assert_int_equal(hb_extract_graph(ctx), HB_ERR_STATE);
  assert_true(strlen(hb_last_error(ctx)) > 0);
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &d, &n), HB_ERR_NO_RESULT);
  assert_null(d);
  assert_int_equal(n, 0);
  snapshot_take(ctx, &s);
  snapshot_free(&s);
  /* the whole pipeline, then a failed re-run of the first stage: every later result is gone */
  run_stages(ctx, 0, NUM_STAGES - 1);
  assert_int_equal(hbt_watch(ctx, &p, 1), HB_OK);
  assert_int_equal(hb_init_field(ctx), HB_ERR_CANCELLED);
  assert_int_equal(stage_of(ctx), HB_STAGE_MESH);
  snapshot_take(ctx, &s); /* asserts HB_ERR_NO_RESULT for field, smooth and graph results */
  assert_int_equal(s.array_status[2], HB_ERR_NO_RESULT);
  snapshot_free(&s);
  /* a failed hb_set_mesh (bad index) leaves no mesh: every result is HB_ERR_NO_RESULT */
  {
    int64_t bad[4] = {0, 1, 2, 99999};
    assert_int_equal(hb_set_mesh(ctx, g_grid.num_nodes, g_grid.xyz, 1, bad), HB_ERR_MESH_INDEX);
    assert_int_equal(stage_of(ctx), HB_STAGE_NONE);
    snapshot_take(ctx, &s);
    snapshot_free(&s);
    assert_int_equal(hb_init_field(ctx), HB_ERR_STATE);
  }
  hb_destroy(ctx);
}

/* ------------------------------------------------------------ determinism */

static void test_same_input_twice_bit_identical(void **state) {
  snapshot a, b;
  (void)state;
  reference_run(&g_grid, 1, &a);
  reference_run(&g_grid, 1, &b);
  assert_int_equal(a.stage, HB_STAGE_GRAPH);
  assert_snapshots_identical(&a, &b, HB_STAGE_GRAPH, "two runs, one thread");
  {
    /* and on one context, the pipeline twice */
    hb_context *ctx = new_context(&g_grid, 1);
    snapshot c;
    run_stages(ctx, 0, NUM_STAGES - 1);
    run_stages(ctx, 0, NUM_STAGES - 1);
    snapshot_take(ctx, &c);
    assert_snapshots_identical(&a, &c, HB_STAGE_GRAPH, "the pipeline twice on one context");
    snapshot_free(&c);
    hb_destroy(ctx);
  }
  snapshot_free(&a);
  snapshot_free(&b);
}

static void compare_graph_counts(const snapshot *a, const snapshot *b, const char *what) {
  int k;
  for (k = 0; k < NUM_RESULTS; ++k)
    if (k_results[k].stage == HB_STAGE_GRAPH || k_results[k].stage == HB_STAGE_MESH) {
      if (a->result_l[k] != b->result_l[k])
        print_message("%s: result %d: %ld vs %ld\n", what, (int)k_results[k].key, (long)a->result_l[k], (long)b->result_l[k]);
      assert_int_equal(a->result_l[k], b->result_l[k]);
    }
}

static void test_one_vs_two_threads(void **state) {
  snapshot a, b;
  const double *fa, *fb;
  int64_t na, nb;
  double diff;
  (void)state;
  reference_run(&g_grid, 1, &a);
  reference_run(&g_grid, 2, &b);
  fa = (const double *)snapshot_array(&a, HB_ARRAY_FRAMES, &na);
  fb = (const double *)snapshot_array(&b, HB_ARRAY_FRAMES, &nb);
  assert_int_equal(na, 4 * g_grid.num_nodes);
  assert_int_equal(na, nb);
  diff = frames_max_diff(fa, fb, na);
  print_message("1 vs 2 threads: frames differ by %.3g, iterations %ld vs %ld\n", diff,
                (long)snapshot_result(&a, HB_RESULT_SMOOTH_ITERATIONS), (long)snapshot_result(&b, HB_RESULT_SMOOTH_ITERATIONS));
  assert_true(diff <= 1e-9);
  compare_graph_counts(&a, &b, "1 vs 2 threads");
  snapshot_free(&a);
  snapshot_free(&b);
}

/* --------------------------------------------------------- extreme scales */

static void scaled_run(double scale, snapshot *out) {
  hbt_grid g;
  int64_t i;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.5), 0);
  for (i = 0; i < 3 * g.num_nodes; ++i) g.xyz[i] *= scale;
  reference_run(&g, 1, out);
  hbt_grid_free(&g);
}

/* Largest hbt_cross_distance over the nodes: 0 when every node has the same cross (same three
 * axes up to sign and order), whatever quaternion represents it. */
static double frames_max_cross_distance(const double *a, const double *b, int64_t count) {
  double worst = 0;
  int64_t v;
  for (v = 0; v + 3 < count; v += 4) worst = fmax(worst, hbt_cross_distance(a + v, b + v));
  return worst;
}

static void test_scale_invariance(void **state) {
  static const double scales[] = {1e12, 1e-12, 1099511627776.0 /* 2^40 */, 1.0 / 1099511627776.0, 1e3, 1e-3};
  enum { NUM_SCALES = sizeof scales / sizeof scales[0] };
  const snapshot *ref = reference();
  const double *f0;
  int64_t n0;
  double cross[NUM_SCALES];
  int k;
  (void)state;
  f0 = (const double *)snapshot_array(ref, HB_ARRAY_FRAMES, &n0);
  for (k = 0; k < NUM_SCALES; ++k) {
    snapshot s;
    const double *f;
    int64_t n;
    scaled_run(scales[k], &s);
    f = (const double *)snapshot_array(&s, HB_ARRAY_FRAMES, &n);
    assert_int_equal(n, n0);
    cross[k] = frames_max_cross_distance(f0, f, n);
    print_message("scale %-8g: crosses differ by %.3g, quaternions by %.3g from scale 1; energy %.17g vs %.17g, "
                  "iterations %ld vs %ld\n",
                  scales[k], cross[k], frames_max_diff(f0, f, n), s.result_d[5], ref->result_d[5],
                  (long)snapshot_result(&s, HB_RESULT_SMOOTH_ITERATIONS),
                  (long)snapshot_result(ref, HB_RESULT_SMOOTH_ITERATIONS));
    compare_graph_counts(ref, &s, "scaled");
    snapshot_free(&s);
  }
  /* the frame field is a property of the shape: the same crosses at every scale */
  for (k = 0; k < NUM_SCALES; ++k) assert_true(cross[k] <= 1e-6);
}

/* --------------------------------------------------------- duplicate nodes */

/* Status of hb_set_mesh and of the pipeline on a mesh; prints what happened. */
static hb_status try_pipeline(int64_t nn, const double *xyz, int64_t nt, const int64_t *tets, const char *what,
                              hb_stage *reached) {
  hb_context *ctx = new_context(NULL, 1);
  hb_status st = hb_set_mesh(ctx, nn, xyz, nt, tets);
  int s;
  for (s = 0; st == HB_OK && s < NUM_STAGES; ++s) st = hbt_stage_calls[s].run(ctx);
  *reached = stage_of(ctx);
  print_message("%s: %s after stage '%s'%s%s\n", what, hb_status_string(st), hb_stage_name(*reached),
                st == HB_OK ? "" : ": ", st == HB_OK ? "" : hb_last_error(ctx));
  if (st != HB_OK) assert_true(strlen(hb_last_error(ctx)) > 0);
  if (*reached >= HB_STAGE_FIELD) {
    /* whatever was computed is finite unit quaternions */
    const double *q = NULL;
    int64_t n = 0, i;
    assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q, &n), HB_OK);
    assert_int_equal(n, 4 * nn);
    for (i = 0; i < n; i += 4) {
      const double norm = q[i] * q[i] + q[i + 1] * q[i + 1] + q[i + 2] * q[i + 2] + q[i + 3] * q[i + 3];
      assert_true(isfinite(norm) && fabs(norm - 1) < 1e-9);
    }
  }
  hb_destroy(ctx);
  return st;
}

static void test_duplicate_nodes(void **state) {
  const int64_t nn = g_grid.num_nodes, nt = g_grid.num_tets;
  double *xyz = (double *)malloc(sizeof(double) * 3 * (size_t)(nn + 1));
  int64_t *tets = (int64_t *)malloc(sizeof(int64_t) * 4 * (size_t)nt);
  const int64_t inner = hbt_grid_node(&g_grid, 1, 1, 1); /* an inner node */
  int64_t t, c, used = 0;
  hb_stage reached;
  hb_status st;
  (void)state;
  assert_non_null(xyz);
  assert_non_null(tets);
  memcpy(xyz, g_grid.xyz, sizeof(double) * 3 * (size_t)nn);
  memcpy(xyz + 3 * nn, g_grid.xyz + 3 * inner, 3 * sizeof(double)); /* node nn = copy of `inner` */
  memcpy(tets, g_grid.tets, sizeof(int64_t) * 4 * (size_t)nt);

  /* 1. the copy is used by no tet: an isolated node. Outcome pinned here (documented OK): it
   *    is accepted, every stage runs, and it gets a valid (unit) frame like every node. */
  st = try_pipeline(nn + 1, xyz, nt, tets, "unused duplicate node", &reached);
  assert_int_equal(st, HB_OK);
  assert_int_equal(reached, HB_STAGE_GRAPH);

  /* 2. both used: the tets with x-coordinate of their centroid above the inner node's use the
   *    copy, the others the original. The mesh is cut open along a plane through the node (a
   *    pinched, self-touching boundary): refused by hb_set_mesh with HB_ERR_MESH_NONMANIFOLD
   *    (its boundary edges through the node have 4 boundary triangles). */
  for (t = 0; t < nt; ++t) {
    double cx = 0;
    for (c = 0; c < 4; ++c) cx += xyz[3 * tets[4 * t + c]] / 4;
    if (cx > xyz[3 * inner])
      for (c = 0; c < 4; ++c)
        if (tets[4 * t + c] == inner) {
          tets[4 * t + c] = nn;
          ++used;
        }
  }
  assert_true(used > 0);
  st = try_pipeline(nn + 1, xyz, nt, tets, "duplicate node used by some tets", &reached);
  assert_int_equal(st, HB_ERR_MESH_NONMANIFOLD);
  assert_int_equal(reached, HB_STAGE_NONE);

  /* 3. a tet whose four nodes are two coincident pairs: zero volume, must be refused */
  {
    double x2[3 * 6];
    int64_t t2[4] = {0, 1, 4, 5};
    memcpy(x2, g_grid.xyz, sizeof(double) * 12);
    memcpy(x2 + 12, g_grid.xyz, sizeof(double) * 6); /* nodes 4, 5 = copies of 0, 1 */
    st = try_pipeline(6, x2, 1, t2, "tet on two coincident pairs", &reached);
    assert_int_equal(st, HB_ERR_MESH_DEGENERATE);
  }
  free(xyz);
  free(tets);
}

/* ----------------------------------------------------------- out of memory */

/* In a forked child: address space limited to what is mapped now + margin, then the pipeline.
 * Exit code: the hb_status of the first failing call + 32 * the call's index (0 hb_set_mesh,
 * 1 hb_init_field, 2 hb_smooth, 3 hb_extract_graph); 0 when all succeeded, >= 128 harness errors. */
static int oom_child(const hbt_grid *g, size_t margin) {
  hb_context *ctx = NULL;
  hb_status st;
  struct rlimit lim;
  unsigned long pages = 0;
  int call = 0;
  FILE *f = fopen("/proc/self/statm", "r");
  if (!f || fscanf(f, "%lu", &pages) != 1) return 120;
  fclose(f);
  if (hb_create(&ctx) != HB_OK) return 121;
  if (hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1) != HB_OK) return 122;
  if (hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 3) != HB_OK) return 122;
  lim.rlim_cur = lim.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + margin;
  if (setrlimit(RLIMIT_AS, &lim) != 0) return 123;
  st = hb_set_mesh(ctx, g->num_nodes, g->xyz, g->num_tets, g->tets);
  for (call = 0; st == HB_OK && call < NUM_STAGES; ++call) st = hbt_stage_calls[call].run(ctx);
  if (st != HB_OK && hb_last_error(ctx) == NULL) return 124;
  hb_destroy(ctx); /* after a failure too: nothing leaks or crashes on the way out */
  return st == HB_OK ? 0 : (int)st + 32 * call;
}

static int run_oom(void) {
  static const size_t margins_mb[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16, 20, 24, 32, 64, 256};
  static const char *const call_name[] = {"hb_set_mesh", "hb_init_field", "hb_smooth", "hb_extract_graph"};
  hbt_grid g;
  size_t k;
  int oom = 0, ok = 0, bad = 0;
  if (HBT_SANITIZED) {
    printf("reliability_oom: skipped in a sanitizer build (RLIMIT_AS cannot bound ASan/TSan)\n");
    return 77;
  }
  /* 20^3 cubes: 9261 nodes, 48000 tets (inputs ~2 MB; the engine needs far more) */
  if (hbt_grid_make(&g, 20, 20, 20, 0.5) != 0) return 1;
  for (k = 0; k < sizeof margins_mb / sizeof margins_mb[0]; ++k) {
    int wstatus = 0;
    pid_t pid;
    fflush(stdout);
    pid = fork();
    if (pid < 0) return 1;
    if (pid == 0) _exit(oom_child(&g, margins_mb[k] << 20));
    if (waitpid(pid, &wstatus, 0) != pid) return 1;
    if (WIFSIGNALED(wstatus)) {
      printf("margin %3zu MB: killed by signal %d  <-- not a status\n", margins_mb[k], WTERMSIG(wstatus));
      ++bad;
    } else {
      const int code = WEXITSTATUS(wstatus), status = code % 32, call = code / 32;
      if (code == 0)
        printf("margin %3zu MB: every stage succeeded\n", margins_mb[k]);
      else if (code < 128)
        printf("margin %3zu MB: %s: %s\n", margins_mb[k], call_name[call], hb_status_string((hb_status)status));
      else
        printf("margin %3zu MB: harness error %d\n", margins_mb[k], code);
      if (code > 0 && code < 128 && status == HB_ERR_OUT_OF_MEMORY)
        ++oom;
      else if (code == 0)
        ++ok;
      else
        ++bad;
    }
  }
  hbt_grid_free(&g);
  printf("reliability_oom: %d out-of-memory statuses, %d successes, %d other outcomes\n", oom, ok, bad);
  /* the smallest margins must fail cleanly; the largest should succeed */
  return bad == 0 && oom > 0 ? 0 : 1;
}

int main(int argc, char **argv) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_cancel_every_call_of_every_stage),
      cmocka_unit_test(test_cancel_repeatedly_on_one_context),
      cmocka_unit_test(test_destroy_mid_pipeline),
      cmocka_unit_test(test_getters_after_failed_stage),
      cmocka_unit_test(test_same_input_twice_bit_identical),
      cmocka_unit_test(test_one_vs_two_threads),
      cmocka_unit_test(test_scale_invariance),
      cmocka_unit_test(test_duplicate_nodes),
  };
  if (argc > 1 && strcmp(argv[1], "--oom") == 0) return run_oom();
  if (argc > 1 && strcmp(argv[1], "--determinism") == 0) {
    /* the determinism tests alone (scripts/tsan.sh) */
    const struct CMUnitTest det[] = {
        cmocka_unit_test(test_same_input_twice_bit_identical),
        cmocka_unit_test(test_one_vs_two_threads),
    };
    return cmocka_run_group_tests_name("reliability_determinism", det, setup, teardown);
  }
  return cmocka_run_group_tests_name("reliability", tests, setup, teardown);
}
