/*
 * Threads through the C ABI (C99 + POSIX threads): different threads may use different
 * contexts at the same time. 4+ threads, each with its own context, run hb_set_mesh +
 * hb_init_field + hb_smooth on the same structured mesh.
 *
 *  - with num_threads = 1 every thread's frames and energies are bit-identical to a run on the
 *    main thread alone, and two runs on the main thread are bit-identical;
 *  - with num_threads = 2 (OpenMP inside each context while the threads run) the results agree
 *    with the serial ones to round-off (reductions may be combined in another order).
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <pthread.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "hexblocks/hexblocks.h"

enum { NUM_WORKERS = 6 };

typedef struct run_result {
  hb_status status;    /* first failing status, HB_OK if all went well */
  int failed_step;     /* 0 create, 1 params, 2 mesh, 3 field, 4 smooth, 5 results */
  char message[256];
  double *frames;      /* [4 n], malloc'ed copy */
  int64_t count;
  double energy_init, energy_smooth;
  int64_t iterations;
} run_result;

typedef struct worker {
  const hbt_grid *grid;
  int num_threads;
  int repeat;          /* pipeline runs in a row on the same context */
  run_result result;
  pthread_t thread;
} worker;

static void fail_at(run_result *r, int step, hb_status s, const hb_context *ctx) {
  r->status = s;
  r->failed_step = step;
  snprintf(r->message, sizeof r->message, "%s", ctx ? hb_last_error(ctx) : "no context");
}

/* The pipeline on its own context; no cmocka call here (not thread-safe). */
static void run_pipeline(const hbt_grid *g, int num_threads, int repeat, run_result *r) {
  hb_context *ctx = NULL;
  hb_status s;
  int k;
  memset(r, 0, sizeof *r);
  if ((s = hb_create(&ctx)) != HB_OK) {
    fail_at(r, 0, s, NULL);
    return;
  }
  if ((s = hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, num_threads)) != HB_OK ||
      (s = hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 60)) != HB_OK) {
    fail_at(r, 1, s, ctx);
    hb_destroy(ctx);
    return;
  }
  for (k = 0; k < repeat; ++k) {
    const double *q = NULL;
    int64_t n = 0;
    if ((s = hb_set_mesh(ctx, g->num_nodes, g->xyz, g->num_tets, g->tets)) != HB_OK) {
      fail_at(r, 2, s, ctx);
      break;
    }
    if ((s = hb_init_field(ctx)) != HB_OK) {
      fail_at(r, 3, s, ctx);
      break;
    }
    if ((s = hb_smooth(ctx)) != HB_OK) {
      fail_at(r, 4, s, ctx);
      break;
    }
    if ((s = hb_get_array_double(ctx, HB_ARRAY_FRAMES, &q, &n)) != HB_OK ||
        (s = hb_get_result_double(ctx, HB_RESULT_ENERGY_INIT, &r->energy_init)) != HB_OK ||
        (s = hb_get_result_double(ctx, HB_RESULT_ENERGY_SMOOTH, &r->energy_smooth)) != HB_OK ||
        (s = hb_get_result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS, &r->iterations)) != HB_OK) {
      fail_at(r, 5, s, ctx);
      break;
    }
    free(r->frames);
    r->frames = (double *)malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    if (!r->frames) {
      fail_at(r, 5, HB_ERR_OUT_OF_MEMORY, ctx);
      break;
    }
    memcpy(r->frames, q, sizeof(double) * (size_t)n);
    r->count = n;
  }
  hb_destroy(ctx);
}

static void *worker_main(void *arg) {
  worker *w = (worker *)arg;
  run_pipeline(w->grid, w->num_threads, w->repeat, &w->result);
  return NULL;
}

static void assert_run_ok(const run_result *r, const char *who) {
  if (r->status != HB_OK)
    print_message("%s: step %d failed with %s: %s\n", who, r->failed_step, hb_status_string(r->status), r->message);
  assert_int_equal(r->status, HB_OK);
  assert_non_null(r->frames);
  assert_true(r->count > 0);
}

static void run_workers(worker *w, int n, const hbt_grid *g, int num_threads, int repeat) {
  int i;
  for (i = 0; i < n; ++i) {
    memset(&w[i], 0, sizeof w[i]);
    w[i].grid = g;
    w[i].num_threads = num_threads;
    w[i].repeat = repeat;
  }
  for (i = 0; i < n; ++i) assert_int_equal(pthread_create(&w[i].thread, NULL, worker_main, &w[i]), 0);
  for (i = 0; i < n; ++i) assert_int_equal(pthread_join(w[i].thread, NULL), 0);
}

static void free_workers(worker *w, int n) {
  int i;
  for (i = 0; i < n; ++i) free(w[i].result.frames);
}

static hbt_grid g_grid;

static int setup(void **state) {
  (void)state;
  /* a tapered box (tilted top face): the field is not constant, smoothing iterates */
  return hbt_grid_make(&g_grid, 4, 4, 4, 0.5);
}

static int teardown(void **state) {
  (void)state;
  hbt_grid_free(&g_grid);
  return 0;
}

static void test_serial_runs_bit_identical(void **state) {
  run_result a, b;
  (void)state;
  run_pipeline(&g_grid, 1, 1, &a);
  run_pipeline(&g_grid, 1, 2, &b); /* the second run re-uses its context */
  assert_run_ok(&a, "serial run 1");
  assert_run_ok(&b, "serial run 2");
  print_message("serial: energy %.17g -> %.17g in %ld iterations\n", a.energy_init, a.energy_smooth, (long)a.iterations);
  assert_true(a.iterations > 0);
  assert_int_equal(a.count, 4 * g_grid.num_nodes);
  assert_int_equal(a.count, b.count);
  assert_memory_equal(a.frames, b.frames, sizeof(double) * (size_t)a.count);
  assert_memory_equal(&a.energy_init, &b.energy_init, sizeof(double));
  assert_memory_equal(&a.energy_smooth, &b.energy_smooth, sizeof(double));
  assert_int_equal(a.iterations, b.iterations);
  free(a.frames);
  free(b.frames);
}

/* Runs the serial reference, then NUM_WORKERS threads at once (num_threads OpenMP threads and
 * `repeat` runs each); checks that each succeeded with as many frames, then check(). */
typedef void (*worker_check)(int i, const run_result *r, const run_result *ref);

static void check_workers_against_serial(int num_threads, int repeat, worker_check check) {
  run_result ref;
  worker w[NUM_WORKERS];
  int i;
  run_pipeline(&g_grid, 1, 1, &ref);
  assert_run_ok(&ref, "reference");
  run_workers(w, NUM_WORKERS, &g_grid, num_threads, repeat);
  for (i = 0; i < NUM_WORKERS; ++i) {
    char who[32];
    snprintf(who, sizeof who, "thread %d", i);
    assert_run_ok(&w[i].result, who);
    assert_int_equal(w[i].result.count, ref.count);
    check(i, &w[i].result, &ref);
  }
  free_workers(w, NUM_WORKERS);
  free(ref.frames);
}

/* One OpenMP thread: the very same bits as the serial run. */
static void check_bit_identical(int i, const run_result *r, const run_result *ref) {
  if (memcmp(r->frames, ref->frames, sizeof(double) * (size_t)ref->count) != 0)
    print_message("thread %d: frames differ from the serial run\n", i);
  assert_memory_equal(r->frames, ref->frames, sizeof(double) * (size_t)ref->count);
  assert_memory_equal(&r->energy_smooth, &ref->energy_smooth, sizeof(double));
  assert_memory_equal(&r->energy_init, &ref->energy_init, sizeof(double));
  assert_int_equal(r->iterations, ref->iterations);
}

/* Two OpenMP threads: sums in another order, the same field to a tolerance. */
static void check_close(int i, const run_result *r, const run_result *ref) {
  int64_t k;
  double worst = 0;
  assert_true(fabs(r->energy_init - ref->energy_init) <= 1e-9 * (1 + ref->energy_init));
  if (fabs(r->energy_smooth - ref->energy_smooth) > 1e-6 * (1 + ref->energy_smooth))
    print_message("thread %d: energy %.17g, serial %.17g\n", i, r->energy_smooth, ref->energy_smooth);
  assert_true(fabs(r->energy_smooth - ref->energy_smooth) <= 1e-6 * (1 + ref->energy_smooth));
  for (k = 0; k < ref->count / 4; ++k) {
    const double d = hbt_cross_distance(r->frames + 4 * k, ref->frames + 4 * k);
    if (d > worst) worst = d;
  }
  if (worst > 1e-4) print_message("thread %d: frames differ from the serial ones by %g\n", i, worst);
  assert_true(worst <= 1e-4);
}

static void test_threads_one_omp_thread_bit_identical(void **state) {
  (void)state;
  check_workers_against_serial(1, 2, check_bit_identical);
}

static void test_threads_with_openmp(void **state) {
  (void)state;
  check_workers_against_serial(2, 1, check_close);
}

static void test_threads_mixed_stages(void **state) {
  /* Threads running the pipeline while the main thread keeps failing on bad input. */
  worker w[4];
  int i;
  (void)state;
  for (i = 0; i < 4; ++i) {
    memset(&w[i], 0, sizeof w[i]);
    w[i].grid = &g_grid;
    w[i].num_threads = 1;
    w[i].repeat = 1;
  }
  for (i = 0; i < 4; ++i) assert_int_equal(pthread_create(&w[i].thread, NULL, worker_main, &w[i]), 0);
  {
    /* meanwhile, on the main thread, errors on a context of its own */
    hb_context *ctx = NULL;
    const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, NAN, 0, 1};
    const int64_t tet[4] = {0, 1, 2, 3};
    char first[256];
    int k;
    assert_int_equal(hb_create(&ctx), HB_OK);
    assert_int_equal(hb_set_mesh(ctx, 4, xyz, 1, tet), HB_ERR_MESH_NONFINITE);
    snprintf(first, sizeof first, "%s", hb_last_error(ctx));
    assert_true(strlen(first) > 0);
    for (k = 0; k < 200; ++k) {
      assert_int_equal(hb_set_mesh(ctx, 4, xyz, 1, tet), HB_ERR_MESH_NONFINITE);
      assert_string_equal(hb_last_error(ctx), first); /* no other thread's message */
      assert_int_equal(hb_init_field(ctx), HB_ERR_STATE);
    }
    hb_destroy(ctx);
  }
  for (i = 0; i < 4; ++i) assert_int_equal(pthread_join(w[i].thread, NULL), 0);
  for (i = 0; i < 4; ++i) assert_run_ok(&w[i].result, "worker");
  for (i = 1; i < 4; ++i)
    assert_memory_equal(w[i].result.frames, w[0].result.frames, sizeof(double) * (size_t)w[0].result.count);
  free_workers(w, 4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_serial_runs_bit_identical),
      cmocka_unit_test(test_threads_one_omp_thread_bit_identical),
      cmocka_unit_test(test_threads_with_openmp),
      cmocka_unit_test(test_threads_mixed_stages),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
