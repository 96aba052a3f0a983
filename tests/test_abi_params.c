/*
 * Parameters through the C ABI (C99): every key's name, type, default and range, as the header
 * and docs/parameters.md document them. Type mismatches give HB_ERR_WRONG_TYPE, values outside
 * the range (both ends, NaN, infinities, huge integers) HB_ERR_OUT_OF_RANGE with a message that
 * names the parameter, unknown keys HB_ERR_UNKNOWN_KEY. A refused value leaves the old one.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <math.h>

#include <cmocka.h>

#include "hexblocks/hexblocks.h"

typedef struct param_spec {
  hb_param key;
  const char *name;
  int is_int;
  double def;
  double lo, hi;       /* the documented range */
  int lo_open, hi_open;/* strict bounds */
  int hi_unbounded;    /* no upper limit documented */
} param_spec;

/* From the header's comments (docs/parameters.md says the same). */
static const param_spec kSpecs[] = {
    {HB_PARAM_NUM_THREADS, "num_threads", 1, 0, 0, 1024, 0, 0, 0},
    {HB_PARAM_FEATURE_ANGLE, "feature_angle", 0, 30, 0, 180, 1, 1, 0},
    {HB_PARAM_INIT_METHOD, "init_method", 1, HB_INIT_ADVANCING_FRONT, 0, 2, 0, 0, 0},
    {HB_PARAM_SMOOTH_MAX_ITERATIONS, "smooth_max_iterations", 1, 200, 0, 1000000, 0, 0, 0},
    {HB_PARAM_SMOOTH_TOLERANCE, "smooth_tolerance", 0, 1e-5, 0, 1, 1, 1, 0},
    {HB_PARAM_HEX_SIZE, "hex_size", 0, 0, 0, 0, 0, 0, 1},
    {HB_PARAM_SMOOTH_VARIABLES, "smooth_variables", 1, HB_SMOOTH_RELATIVE_EULER, 0, 1, 0, 0, 0},
    {HB_PARAM_FRONT_RADIUS, "front_radius", 0, 3, 0.5, 1000, 0, 0, 0},
    {HB_PARAM_RECONNECT_DISTANCE, "reconnect_distance", 0, 1.0, 0, 10, 1, 0, 0},
    {HB_PARAM_SURFACES_FIRST, "surfaces_first", 1, 1, 0, 1, 0, 0, 0},
    {HB_PARAM_SMOOTH_SURFACE_NODES, "smooth_surface_nodes", 1, 1, 0, 1, 0, 0, 0},
    {HB_PARAM_INTERVALS_PER_TURN, "intervals_per_turn", 1, 48, 0, 1000, 0, 0, 0},
    {HB_PARAM_BLOCK_METHOD, "block_method", 1, 0, 0, HB_BLOCKS_TET_SPLIT, 0, 0, 0},
};
#define NUM_SPECS ((int)(sizeof kSpecs / sizeof kSpecs[0]))

static int setup(void **state) {
  hb_context *ctx = NULL;
  if (hb_create(&ctx) != HB_OK) return -1;
  *state = ctx;
  return 0;
}

static int teardown(void **state) {
  hb_destroy((hb_context *)*state);
  return 0;
}

/* The message of the last failure names the parameter. */
static void assert_error_names(const hb_context *ctx, const char *name) {
  const char *m = hb_last_error(ctx);
  assert_non_null(m);
  if (!strstr(m, name)) print_message("hb_last_error '%s' does not name '%s'\n", m, name);
  assert_non_null(strstr(m, name));
}

static void assert_value(const hb_context *ctx, const param_spec *s, double expect) {
  if (s->is_int) {
    int64_t v = -12345;
    assert_int_equal(hb_get_param_int(ctx, s->key, &v), HB_OK);
    assert_int_equal(v, (int64_t)expect);
  } else {
    double v = -12345;
    assert_int_equal(hb_get_param_double(ctx, s->key, &v), HB_OK);
    assert_true(v == expect);
  }
}

static hb_status set(hb_context *ctx, const param_spec *s, double v) {
  return s->is_int ? hb_set_param_int(ctx, s->key, (int64_t)v) : hb_set_param_double(ctx, s->key, v);
}

static void assert_refused(hb_context *ctx, const param_spec *s, double v, double current) {
  const hb_status st = set(ctx, s, v);
  if (st != HB_ERR_OUT_OF_RANGE) print_message("%s = %g: status %d, expected HB_ERR_OUT_OF_RANGE\n", s->name, v, st);
  assert_int_equal(st, HB_ERR_OUT_OF_RANGE);
  assert_error_names(ctx, s->name);
  assert_value(ctx, s, current);
}

static void assert_accepted(hb_context *ctx, const param_spec *s, double v) {
  const hb_status st = set(ctx, s, v);
  if (st != HB_OK) print_message("%s = %.17g: status %d (%s)\n", s->name, v, st, hb_last_error(ctx));
  assert_int_equal(st, HB_OK);
  assert_string_equal(hb_last_error(ctx), "");
  assert_value(ctx, s, v);
}

/* ------------------------------------------------------------ tests */

static void test_names(void **state) {
  int i;
  (void)state;
  for (i = 0; i < NUM_SPECS; ++i) {
    const char *n = hb_param_name(kSpecs[i].key);
    assert_non_null(n);
    assert_string_equal(n, kSpecs[i].name);
  }
  assert_null(hb_param_name((hb_param)0));
  assert_null(hb_param_name((hb_param)14)); /* the first key after the last one */
  assert_null(hb_param_name((hb_param)-1));
  assert_null(hb_param_name((hb_param)100000));
}

static void test_defaults(void **state) {
  hb_context *ctx = (hb_context *)*state;
  int i;
  for (i = 0; i < NUM_SPECS; ++i) assert_value(ctx, &kSpecs[i], kSpecs[i].def);
}

static void test_wrong_type(void **state) {
  hb_context *ctx = (hb_context *)*state;
  int i;
  for (i = 0; i < NUM_SPECS; ++i) {
    const param_spec *s = &kSpecs[i];
    int64_t iv = -7;
    double dv = -7;
    if (s->is_int) {
      assert_int_equal(hb_set_param_double(ctx, s->key, s->def), HB_ERR_WRONG_TYPE);
      assert_error_names(ctx, s->name);
      assert_int_equal(hb_get_param_double(ctx, s->key, &dv), HB_ERR_WRONG_TYPE);
      assert_true(dv == -7); /* untouched */
    } else {
      assert_int_equal(hb_set_param_int(ctx, s->key, (int64_t)s->def), HB_ERR_WRONG_TYPE);
      assert_error_names(ctx, s->name);
      assert_int_equal(hb_get_param_int(ctx, s->key, &iv), HB_ERR_WRONG_TYPE);
      assert_int_equal(iv, -7);
    }
    assert_value(ctx, s, s->def);
  }
}

static void test_unknown_keys(void **state) {
  hb_context *ctx = (hb_context *)*state;
  const int keys[4] = {0, 14, -1, 100000};
  int i;
  for (i = 0; i < 4; ++i) {
    const hb_param k = (hb_param)keys[i];
    int64_t iv = 0;
    double dv = 0;
    assert_int_equal(hb_set_param_int(ctx, k, 1), HB_ERR_UNKNOWN_KEY);
    assert_true(strlen(hb_last_error(ctx)) > 0);
    assert_int_equal(hb_set_param_double(ctx, k, 1.0), HB_ERR_UNKNOWN_KEY);
    assert_true(strlen(hb_last_error(ctx)) > 0);
    assert_int_equal(hb_get_param_int(ctx, k, &iv), HB_ERR_UNKNOWN_KEY);
    assert_int_equal(hb_get_param_double(ctx, k, &dv), HB_ERR_UNKNOWN_KEY);
  }
}

static void test_ranges(void **state) {
  hb_context *ctx = (hb_context *)*state;
  int i;
  for (i = 0; i < NUM_SPECS; ++i) {
    const param_spec *s = &kSpecs[i];
    double cur = s->def;
    /* lower end */
    if (s->lo_open) {
      assert_refused(ctx, s, s->lo, cur);
      if (!s->is_int) {
        const double just_in = s->lo == 0 ? 1e-300 : nextafter(s->lo, s->hi);
        assert_accepted(ctx, s, just_in);
        cur = just_in;
      }
    } else {
      assert_accepted(ctx, s, s->lo);
      cur = s->lo;
    }
    assert_refused(ctx, s, s->is_int ? s->lo - 1 : s->lo - fabs(s->lo) * 1e-9 - 1e-12, cur);
    assert_refused(ctx, s, s->is_int ? s->lo - 1000 : -1e300, cur);
    /* upper end */
    if (s->hi_unbounded) {
      assert_accepted(ctx, s, 1e6);
      cur = 1e6;
      if (!s->is_int) {
        assert_refused(ctx, s, HUGE_VAL, cur);
      }
    } else if (s->hi_open) {
      assert_refused(ctx, s, s->hi, cur);
      if (!s->is_int) {
        const double just_in = nextafter(s->hi, s->lo);
        assert_accepted(ctx, s, just_in);
        cur = just_in;
      }
      assert_refused(ctx, s, s->hi * 2 + 1, cur);
    } else {
      assert_accepted(ctx, s, s->hi);
      cur = s->hi;
      assert_refused(ctx, s, s->is_int ? s->hi + 1 : s->hi * (1 + 1e-9) + 1e-12, cur);
      assert_refused(ctx, s, s->hi * 1000 + 1000, cur);
    }
    if (s->is_int) {
      /* values no int can hold */
      assert_int_equal(hb_set_param_int(ctx, s->key, INT64_MAX), HB_ERR_OUT_OF_RANGE);
      assert_error_names(ctx, s->name);
      assert_int_equal(hb_set_param_int(ctx, s->key, INT64_MIN), HB_ERR_OUT_OF_RANGE);
      assert_int_equal(hb_set_param_int(ctx, s->key, (int64_t)1 << 40), HB_ERR_OUT_OF_RANGE);
      assert_value(ctx, s, cur);
    } else {
      assert_refused(ctx, s, NAN, cur);
      assert_refused(ctx, s, -NAN, cur);
      assert_refused(ctx, s, HUGE_VAL, cur);
      assert_refused(ctx, s, -HUGE_VAL, cur);
    }
    /* back to the default */
    assert_accepted(ctx, s, s->def);
  }
}

static void test_enum_values(void **state) {
  hb_context *ctx = (hb_context *)*state;
  int64_t v = -1;
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_INIT_METHOD, HB_INIT_NEAREST_BOUNDARY), HB_OK);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_INIT_METHOD, &v), HB_OK);
  assert_int_equal(v, HB_INIT_NEAREST_BOUNDARY);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_INIT_METHOD, HB_INIT_ADVANCING_FRONT_QUADRATIC), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_INIT_METHOD, 3), HB_ERR_OUT_OF_RANGE);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_INIT_METHOD, &v), HB_OK);
  assert_int_equal(v, HB_INIT_ADVANCING_FRONT_QUADRATIC);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_VARIABLES, HB_SMOOTH_ABSOLUTE_EULER), HB_OK);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_SMOOTH_VARIABLES, &v), HB_OK);
  assert_int_equal(v, HB_SMOOTH_ABSOLUTE_EULER);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_VARIABLES, 2), HB_ERR_OUT_OF_RANGE);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SURFACES_FIRST, 2), HB_ERR_OUT_OF_RANGE);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_SURFACE_NODES, -1), HB_ERR_OUT_OF_RANGE);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, HB_BLOCKS_STEPPED), HB_OK);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_BLOCK_METHOD, &v), HB_OK);
  assert_int_equal(v, HB_BLOCKS_STEPPED);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, -1), HB_ERR_OUT_OF_RANGE);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, 0), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_INIT_METHOD, HB_INIT_ADVANCING_FRONT), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_VARIABLES, HB_SMOOTH_RELATIVE_EULER), HB_OK);
}

static void test_exact_round_trip(void **state) {
  hb_context *ctx = (hb_context *)*state;
  double v = 0;
  int64_t iv = 0;
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, 33.333333333333336), HB_OK);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_FEATURE_ANGLE, &v), HB_OK);
  assert_true(v == 33.333333333333336);
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_SMOOTH_TOLERANCE, 1e-300), HB_OK);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_SMOOTH_TOLERANCE, &v), HB_OK);
  assert_true(v == 1e-300);
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, 0.0123), HB_OK);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_HEX_SIZE, &v), HB_OK);
  assert_true(v == 0.0123);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 999999), HB_OK);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, &iv), HB_OK);
  assert_int_equal(iv, 999999);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 3), HB_OK);
  assert_int_equal(hb_get_param_int(ctx, HB_PARAM_NUM_THREADS, &iv), HB_OK);
  assert_int_equal(iv, 3);
}

static void test_params_survive_set_mesh(void **state) {
  /* Parameters belong to the context, not to the mesh: hb_set_mesh keeps them. */
  hb_context *ctx = (hb_context *)*state;
  const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const int64_t tet[4] = {0, 1, 2, 3};
  double v = 0;
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_FRONT_RADIUS, 4.5), HB_OK);
  assert_int_equal(hb_set_mesh(ctx, 4, xyz, 1, tet), HB_OK);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_FRONT_RADIUS, &v), HB_OK);
  assert_true(v == 4.5);
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, 45.0), HB_OK);
  assert_int_equal(hb_get_param_double(ctx, HB_PARAM_FEATURE_ANGLE, &v), HB_OK);
  assert_true(v == 45.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_names),
      cmocka_unit_test_setup_teardown(test_defaults, setup, teardown),
      cmocka_unit_test_setup_teardown(test_wrong_type, setup, teardown),
      cmocka_unit_test_setup_teardown(test_unknown_keys, setup, teardown),
      cmocka_unit_test_setup_teardown(test_ranges, setup, teardown),
      cmocka_unit_test_setup_teardown(test_enum_values, setup, teardown),
      cmocka_unit_test_setup_teardown(test_exact_round_trip, setup, teardown),
      cmocka_unit_test_setup_teardown(test_params_survive_set_mesh, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
