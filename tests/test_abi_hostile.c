/*
 * Hostile input through the C ABI (C99), the cases of issue 21 (an outside review):
 *
 *  - a box of 8 nodes and 6 tets with extents in the millions and HB_PARAM_HEX_SIZE = 1: the
 *    fine grid's node count (m0 * m1 * m2) wraps in int64 or exceeds the memory; hb_mesh_blocks
 *    returns HB_ERR_OUT_OF_MEMORY with the count it would need (it used to write past an
 *    84-entry array: glibc abort, or a segfault);
 *  - hb_set_mesh with counts whose 3 * num_nodes or 4 * num_tets wraps (2^62 + 3 tets used to
 *    read 3 tets and return HB_OK): HB_ERR_INVALID_ARGUMENT, nothing read;
 *  - a folded mesh (a star whose centre is moved out of the cube): HB_ERR_MESH_DEGENERATE from
 *    hb_set_mesh with the two tets and the place (it used to reach the blocks stage and fail
 *    there as HB_ERR_INTERNAL); a mesh whose tets are all inverted is still accepted;
 *  - HB_PARAM_NUM_THREADS = 1024 under a 1 GiB address-space limit: the stages run (libgomp
 *    used to print "Thread creation failed" and exit(1), ending the host process);
 *  - a box scaled by 1e200, 1e150 or 1e-150: HB_ERR_INVALID_ARGUMENT naming the range (it was
 *    "zero volume (... = nan)"); the range is 1e-30..1e30, where the cube is meshed as the
 *    unit one (scaled by 1e-85 it looped forever in the polycube's untangling, by 1e80 it got
 *    the tet split's 24 hexes instead of one);
 *  - a hex size larger than the part: HB_ERR_INVALID_ARGUMENT saying so (it was "the polycube
 *    parametrization folds").
 *
 * The cases that used to crash run in a forked child, so that the old behaviour is a failed
 * test and not a dead test program; they run first, and with 1 thread but for the thread case,
 * because libgomp does not survive a fork after it started its thread pool. Sanitizer builds
 * skip the address-space case.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "c_support/sanitized.h"
#include "c_support/stage_calls.h"
#include "hexblocks/hexblocks.h"


/* ------------------------------------------------------------- child runs */

/* What a child reports back: the status of the call that stopped it and the message. */
typedef struct child_answer {
  int status;
  char message[512];
} child_answer;

typedef void (*child_fn)(const void *arg, child_answer *out);

/* Runs fn(arg) in a forked child. Returns 1 when the child exited normally and sent its
 * answer, 0 when it died (a signal, or exit without an answer); *signal_out gets the signal. */
static int run_in_child(child_fn fn, const void *arg, child_answer *answer, int *signal_out) {
  int fd[2];
  pid_t pid;
  int wstatus = 0;
  ssize_t got = 0;
  *signal_out = 0;
  memset(answer, 0, sizeof *answer);
  if (pipe(fd) != 0) fail_msg("pipe failed");
  fflush(NULL);
  pid = fork();
  if (pid < 0) fail_msg("fork failed");
  if (pid == 0) {
    child_answer a;
    memset(&a, 0, sizeof a);
    close(fd[0]);
    fn(arg, &a);
    if (write(fd[1], &a, sizeof a) != (ssize_t)sizeof a) _exit(3);
    _exit(0);
  }
  close(fd[1]);
  while (got < (ssize_t)sizeof *answer) {
    const ssize_t n = read(fd[0], (char *)answer + got, sizeof *answer - (size_t)got);
    if (n <= 0) break;
    got += n;
  }
  close(fd[0]);
  if (waitpid(pid, &wstatus, 0) != pid) fail_msg("waitpid failed");
  if (WIFSIGNALED(wstatus)) *signal_out = WTERMSIG(wstatus);
  return WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 && got == (ssize_t)sizeof *answer;
}

static void answer_from(const hb_context *ctx, hb_status s, child_answer *out) {
  out->status = (int)s;
  snprintf(out->message, sizeof out->message, "%s", hb_last_error(ctx) ? hb_last_error(ctx) : "");
}

/* ------------------------------------------------- huge box, small hex size */

typedef struct box_case {
  double extent[3];
  double hex_size;
} box_case;

/* The unit cube in 6 tets scaled to extent, then every stage up to hb_mesh_blocks. */
static void mesh_box(const void *arg, child_answer *out) {
  const box_case *c = (const box_case *)arg;
  hbt_grid g;
  hb_context *ctx = NULL;
  hb_status s;
  int64_t i;
  size_t k;
  if (hbt_grid_make(&g, 1, 1, 1, 0.0) != 0 || hb_create(&ctx) != HB_OK) {
    out->status = -1;
    return;
  }
  for (i = 0; i < g.num_nodes; ++i)
    for (k = 0; k < 3; ++k) g.xyz[3 * i + (int64_t)k] *= c->extent[k];
  s = hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1);
  if (s == HB_OK) s = hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, c->hex_size);
  if (s == HB_OK) s = hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
  for (k = 0; s == HB_OK && k < sizeof hbt_stage_calls / sizeof hbt_stage_calls[0]; ++k)
    s = hbt_stage_calls[k].run(ctx);
  answer_from(ctx, s, out);
  hb_destroy(ctx);
  hbt_grid_free(&g);
}

static void expect_out_of_memory(const box_case *c) {
  child_answer a;
  int sig = 0;
  if (!run_in_child(mesh_box, c, &a, &sig)) fail_msg("the pipeline died (signal %d) on a %g x %g x %g box, hex size %g", sig,
                                                     c->extent[0], c->extent[1], c->extent[2], c->hex_size);
  if (a.status != HB_ERR_OUT_OF_MEMORY) fail_msg("status %d (%s), expected HB_ERR_OUT_OF_MEMORY", a.status, a.message);
  /* The message names the grid and the count it would have needed. */
  assert_non_null(strstr(a.message, "hex grid"));
  assert_non_null(strstr(a.message, "would need"));
}

static void test_hex_grid_count_wraps_int64(void **state) {
  /* 214285 x 16777217 x 5148020 nodes = 1.85e19 > 2^63: the product wrapped to 84 entries. */
  const box_case c = {{214284.0, 16721980.0, 5148019.0}, 1.0};
  (void)state;
  expect_out_of_memory(&c);
}

static void test_hex_grid_count_beyond_memory(void **state) {
  /* 2^20 x 2^20 x 2^24 nodes = 2^64 exactly: wraps to 0 (a segfault before). */
  const box_case c = {{1048575.0, 1048575.0, 16777215.0}, 1.0};
  (void)state;
  expect_out_of_memory(&c);
}

static void test_hex_grid_within_limits_still_meshes(void **state) {
  /* The same box shape at a sane hex size: meshed, 4 x 3 x 2 hexes. */
  const box_case c = {{4.0, 3.0, 2.0}, 1.0};
  child_answer a;
  int sig = 0;
  (void)state;
  assert_true(run_in_child(mesh_box, &c, &a, &sig));
  if (a.status != HB_OK) fail_msg("status %d (%s)", a.status, a.message);
}

/* ------------------------------------------------------ hb_set_mesh counts */

static hb_status set_mesh_counts(hb_context *ctx, int64_t num_nodes, int64_t num_tets) {
  /* Buffers that are valid for the wrapped counts (3 tets, a few nodes): the old code read
   * those and returned HB_OK. */
  static double xyz[3 * 64];
  static int64_t tets[4 * 64];
  return hb_set_mesh(ctx, num_nodes, xyz, num_tets, tets);
}

static void test_set_mesh_counts_that_wrap(void **state) {
  const int64_t two62 = (int64_t)1 << 62;
  hb_context *ctx = NULL;
  hbt_grid g;
  hb_stage stage = HB_STAGE_BLOCKS;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hbt_grid_make(&g, 1, 1, 1, 0.0), 0);
  /* 4 * (2^62 + 3) = 12 (mod 2^64): read as 3 tets */
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, two62 + 3, g.tets), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "num_tets"));
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, two62, g.tets), HB_ERR_INVALID_ARGUMENT);
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, INT64_MAX, g.tets), HB_ERR_INVALID_ARGUMENT);
  assert_int_equal(set_mesh_counts(ctx, two62, 6), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "num_nodes"));
  assert_int_equal(set_mesh_counts(ctx, INT64_MAX, 6), HB_ERR_INVALID_ARGUMENT);
  /* Beyond the engine's int32 numbering, without wrapping: refused before anything is read. */
  assert_int_equal(set_mesh_counts(ctx, (int64_t)1 << 40, 6), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "2^31-1"));
  assert_int_equal(hb_get_stage(ctx, &stage), HB_OK);
  assert_int_equal(stage, HB_STAGE_NONE);
  /* The context is still usable. */
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  /* Triangle and segment counts whose 3 * n or 2 * n wraps. */
  assert_int_equal(hb_set_boundary_triangles(ctx, two62 + 1, g.tets, (const int32_t *)g.tets), HB_ERR_INVALID_ARGUMENT);
  assert_int_equal(hb_set_feature_segments(ctx, INT64_MAX / 2 + 1, g.tets, (const int32_t *)g.tets),
                   HB_ERR_INVALID_ARGUMENT);
  hbt_grid_free(&g);
  hb_destroy(ctx);
}

/* ----------------------------------------------------------- folded meshes */

/* The unit cube as a star: 8 corners and a centre node c, one tet per boundary triangle
 * (2 per face), each written positive for c at the cube's centre. */
static void star_mesh(double cx, double cy, double cz, double xyz[27], int64_t tets[48]) {
  /* boundary triangles, outward, corner i at (i&1, (i>>1)&1, (i>>2)&1) */
  static const int tri[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  int i, t;
  for (i = 0; i < 8; ++i) {
    xyz[3 * i] = i & 1;
    xyz[3 * i + 1] = (i >> 1) & 1;
    xyz[3 * i + 2] = (i >> 2) & 1;
  }
  xyz[24] = cx;
  xyz[25] = cy;
  xyz[26] = cz;
  for (t = 0; t < 12; ++t) {
    tets[4 * t] = tri[t][0];
    tets[4 * t + 1] = tri[t][2];
    tets[4 * t + 2] = tri[t][1];
    tets[4 * t + 3] = 8;
  }
}

static void test_folded_star_is_refused(void **state) {
  double xyz[27];
  int64_t tets[48];
  hb_context *ctx = NULL;
  int t;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  /* Control: the centre inside, every tet positive. */
  star_mesh(0.5, 0.5, 0.5, xyz, tets);
  for (t = 0; t < 12; ++t) assert_true(hbt_six_volume(xyz, tets + 4 * t) > 0);
  assert_int_equal(hb_set_mesh(ctx, 9, xyz, 12, tets), HB_OK);
  /* The centre above the top face: the 2 top tets invert, and after reorientation they lie on
   * the same side of the faces they share with the side tets. */
  star_mesh(0.5, 0.5, 1.4, xyz, tets);
  assert_int_equal(hb_set_mesh(ctx, 9, xyz, 12, tets), HB_ERR_MESH_DEGENERATE);
  assert_non_null(strstr(hb_last_error(ctx), "folds"));
  assert_non_null(strstr(hb_last_error(ctx), "same side"));
  assert_non_null(strstr(hb_last_error(ctx), "near ("));
  /* The centre outside next to a corner: several inverted tets. */
  star_mesh(1.3, 1.2, 1.1, xyz, tets);
  assert_int_equal(hb_set_mesh(ctx, 9, xyz, 12, tets), HB_ERR_MESH_DEGENERATE);
  hb_destroy(ctx);
}

static void test_consistently_inverted_mesh_is_accepted(void **state) {
  /* Every tet inverted is an orientation convention, not a fold: reoriented and accepted. */
  hbt_grid g;
  hb_context *ctx = NULL;
  int64_t t, s;
  (void)state;
  assert_int_equal(hbt_grid_make(&g, 3, 3, 3, 0.2), 0);
  for (t = 0; t < g.num_tets; ++t) {
    s = g.tets[4 * t];
    g.tets[4 * t] = g.tets[4 * t + 1];
    g.tets[4 * t + 1] = s;
  }
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  hb_destroy(ctx);
  hbt_grid_free(&g);
}

/* ----------------------------------------------------------- thread count */

static void threads_under_limit(const void *arg, child_answer *out) {
  const struct rlimit lim = {(rlim_t)1 << 30, (rlim_t)1 << 30};
  hbt_grid g;
  hb_context *ctx = NULL;
  hb_status s;
  (void)arg;
  if (hbt_grid_make(&g, 4, 4, 4, 0.1) != 0 || hb_create(&ctx) != HB_OK) {
    out->status = -1;
    return;
  }
  if (setrlimit(RLIMIT_AS, &lim) != 0) {
    out->status = -2;
    return;
  }
  s = hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1024);
  if (s == HB_OK) s = hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
  if (s == HB_OK) s = hb_init_field(ctx);
  if (s == HB_OK) s = hb_smooth(ctx);
  answer_from(ctx, s, out);
  hb_destroy(ctx);
  hbt_grid_free(&g);
}

static void test_1024_threads_under_address_limit(void **state) {
  child_answer a;
  int sig = 0;
  (void)state;
  if (HBT_SANITIZED) skip();
  if (!run_in_child(threads_under_limit, NULL, &a, &sig))
    fail_msg("the process ended inside the library (signal %d): the OpenMP runtime could not start the threads", sig);
  if (a.status != HB_OK) fail_msg("status %d (%s)", a.status, a.message);
}

/* ------------------------------------------------ range of the numbers */

/* The ends of the range of scales the engine accepts (capi/input_range.cpp). */
#define HBT_SMALLEST_SCALE 1e-30
#define HBT_LARGEST_SCALE 1e30

static hb_status set_scaled_box(hb_context *ctx, double scale) {
  hbt_grid g;
  hb_status s;
  int64_t i;
  if (hbt_grid_make(&g, 2, 2, 2, 0.0) != 0) return HB_ERR_OUT_OF_MEMORY;
  for (i = 0; i < 3 * g.num_nodes; ++i) g.xyz[i] *= scale;
  s = hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
  hbt_grid_free(&g);
  return s;
}

static void test_scale_outside_range_is_named(void **state) {
  hb_context *ctx = NULL;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1), HB_OK);
  /* A cube of edge 1e200 used to be "zero volume (... = nan)"; 1e-150 "zero volume" too. */
  assert_int_equal(set_scaled_box(ctx, 1e200), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "beyond the engine's range"));
  assert_int_equal(set_scaled_box(ctx, 1e150), HB_ERR_INVALID_ARGUMENT);
  assert_int_equal(set_scaled_box(ctx, 1e-150), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "spans only"));
  /* Just beyond the accepted range (where the pipeline still met the unit cube up to 1e77 and
   * down to 1e-80, 50 orders of magnitude are kept as margin): refused by name. */
  assert_int_equal(set_scaled_box(ctx, 2 * HBT_LARGEST_SCALE), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "beyond the engine's range of +-1e+30"));
  assert_int_equal(set_scaled_box(ctx, 0.5 * HBT_SMALLEST_SCALE), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "below the engine's range of 1e-30"));
  assert_int_equal(set_scaled_box(ctx, 1e80), HB_ERR_INVALID_ARGUMENT);
  assert_int_equal(set_scaled_box(ctx, 1e-85), HB_ERR_INVALID_ARGUMENT);
  /* Inside it the mesh is accepted (test_scale_ends_mesh_as_unit_cube meshes it through). */
  assert_int_equal(set_scaled_box(ctx, HBT_LARGEST_SCALE), HB_OK);
  assert_int_equal(set_scaled_box(ctx, HBT_SMALLEST_SCALE), HB_OK);
  hb_destroy(ctx);
}

/* The 8-node, 6-tet unit cube scaled by `scale` through every stage: its hex count and worst
 * scaled Jacobian. */
static hb_status mesh_scaled_cube(double scale, int64_t *hexes, double *min_sj) {
  hb_context *ctx = NULL;
  hbt_grid g;
  hb_status s;
  size_t k;
  int64_t i;
  *hexes = -1;
  *min_sj = -2;
  if (hbt_grid_make(&g, 1, 1, 1, 0.0) != 0) return HB_ERR_OUT_OF_MEMORY;
  for (i = 0; i < 3 * g.num_nodes; ++i) g.xyz[i] *= scale;
  s = hb_create(&ctx);
  if (s == HB_OK) s = hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1);
  if (s == HB_OK) s = hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
  for (k = 0; s == HB_OK && k < sizeof hbt_stage_calls / sizeof hbt_stage_calls[0]; ++k) s = hbt_stage_calls[k].run(ctx);
  if (s == HB_OK) s = hb_get_result_int(ctx, HB_RESULT_NUM_HEXES, hexes);
  if (s == HB_OK) s = hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, min_sj);
  if (s != HB_OK) print_message("scale %g: status %d (%s)\n", scale, s, hb_last_error(ctx));
  hb_destroy(ctx);
  hbt_grid_free(&g);
  return s;
}

/* At both ends of the accepted range the cube is meshed as the unit one: 1 hex, SJ 1. Beyond
 * them it used to loop forever in the polycube's untangling (1e-81..1e-90) or fall back to the
 * tet split's 24 hexes of SJ 0.41 (1e78..1e99). */
static void test_scale_ends_mesh_as_unit_cube(void **state) {
  const double scales[] = {1.0, HBT_SMALLEST_SCALE, HBT_LARGEST_SCALE};
  size_t k;
  (void)state;
  for (k = 0; k < sizeof scales / sizeof scales[0]; ++k) {
    int64_t hexes = 0;
    double sj = 0;
    assert_int_equal(mesh_scaled_cube(scales[k], &hexes, &sj), HB_OK);
    if (hexes != 1 || !(sj > 0.99)) fail_msg("scale %g: %lld hexes, min SJ %g; the unit cube gives 1 hex of SJ 1", scales[k], (long long)hexes, sj);
  }
}

static void test_hex_size_larger_than_part(void **state) {
  hb_context *ctx = NULL;
  hb_status s;
  (void)state;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1), HB_OK);
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, 5.0), HB_OK);
  assert_int_equal(set_scaled_box(ctx, 1.0), HB_OK);
  s = hb_init_field(ctx);
  if (s == HB_OK) s = hb_smooth(ctx);
  if (s == HB_OK) s = hb_extract_graph(ctx);
  assert_int_equal(s, HB_OK);
  /* It used to be "the polycube parametrization folds (... tets inverted)". */
  assert_int_equal(hb_mesh_blocks(ctx), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "the hex size 5 exceeds the part, whose largest extent is 1"));
  hb_destroy(ctx);
}

int main(void) {
  /* The forked children run OpenMP: first, before the parent's own OpenMP runtime starts
   * threads (a child of a process with an OpenMP thread pool waits for it forever). */
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_1024_threads_under_address_limit),
      cmocka_unit_test(test_hex_grid_count_wraps_int64),
      cmocka_unit_test(test_hex_grid_count_beyond_memory),
      cmocka_unit_test(test_hex_grid_within_limits_still_meshes),
      cmocka_unit_test(test_set_mesh_counts_that_wrap),
      cmocka_unit_test(test_folded_star_is_refused),
      cmocka_unit_test(test_consistently_inverted_mesh_is_accepted),
      cmocka_unit_test(test_scale_outside_range_is_named),
      cmocka_unit_test(test_scale_ends_mesh_as_unit_cube),
      cmocka_unit_test(test_hex_size_larger_than_part),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
