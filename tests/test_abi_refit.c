/* hb_refit_hex_nodes: a caller moves the hex mesh's boundary nodes (as onto its CAD) and the
 * nodes inside follow. On the unit cube's hex mesh: inner nodes thrown off their grid go back
 * to hexes of scaled Jacobian near 1 with the boundary untouched; a top face dented deeper than
 * a layer of hexes stays exactly where it was put, and the hexes below it, inverted by the move
 * alone, come out valid; a NaN, a NULL, a call before the blocks stage and a boundary node pushed through
 * the mesh are refused and change nothing. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "hexblocks/hexblocks.h"

typedef struct hex_mesh {
  double *xyz; /* a copy of HB_ARRAY_HEX_NODE_XYZ */
  const int32_t *node_class;
  const int64_t *hexes;
  int64_t num_nodes, num_hexes;
} hex_mesh;

static hb_context *meshed_cube(hex_mesh *m) {
  hb_context *ctx = NULL;
  hbt_grid g;
  const double *xyz;
  int64_t n;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hbt_grid_make(&g, 4, 4, 4, 0.0), 0);
  assert_int_equal(hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets), HB_OK);
  hbt_grid_free(&g);
  assert_int_equal(hb_refit_hex_nodes(ctx, NULL), HB_ERR_STATE); /* before the blocks stage */
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_extract_graph(ctx), HB_OK);
  assert_int_equal(hb_mesh_blocks(ctx), HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &xyz, &n), HB_OK);
  m->num_nodes = n / 3;
  m->xyz = malloc(sizeof(double) * (size_t)n);
  assert_non_null(m->xyz);
  memcpy(m->xyz, xyz, sizeof(double) * (size_t)n);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_CLASS, &m->node_class, &n), HB_OK);
  assert_int_equal(n, m->num_nodes);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_HEXES, &m->hexes, &n), HB_OK);
  m->num_hexes = n / 8;
  return ctx;
}

static int on_boundary(const hex_mesh *m, int64_t v) { return m->node_class[v] >= HB_HEX_NODE_SURFACE; }

static double min_sj(hb_context *ctx) {
  double v = 0;
  assert_int_equal(hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, &v), HB_OK);
  return v;
}

/* The engine's node positions equal x exactly at every node where `which` holds. */
static void nodes_equal(hb_context *ctx, const hex_mesh *m, const double *x, int (*which)(const hex_mesh *, int64_t)) {
  const double *now;
  int64_t n, v;
  int k;
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &now, &n), HB_OK);
  assert_int_equal(n, 3 * m->num_nodes);
  for (v = 0; v < m->num_nodes; ++v)
    if (!which || which(m, v))
      for (k = 0; k < 3; ++k) assert_true(now[3 * v + k] == x[3 * v + k]);
}

static void thrown_inner_nodes_go_back(void **state) {
  hex_mesh m;
  hb_context *ctx = meshed_cube(&m);
  double *x = malloc(sizeof(double) * 3 * (size_t)m.num_nodes);
  int64_t v, inner = 0;
  (void)state;
  assert_non_null(x);
  assert_true(min_sj(ctx) > 0.999);
  memcpy(x, m.xyz, sizeof(double) * 3 * (size_t)m.num_nodes);
  for (v = 0; v < m.num_nodes; ++v) /* a fixed pattern, a tenth of the cube's 1/4 cells at most */
    if (!on_boundary(&m, v)) {
      x[3 * v] += 0.02 * sin(1.0 + (double)v), x[3 * v + 1] += 0.02 * cos(2.0 * (double)v);
      ++inner;
    }
  assert_true(inner > 0);
  assert_int_equal(hb_refit_hex_nodes(ctx, x), HB_OK);
  nodes_equal(ctx, &m, x, on_boundary);
  assert_true(min_sj(ctx) > 0.95);
  free(x);
  free(m.xyz);
  hb_destroy(ctx);
}

static int on_top(const hex_mesh *m, int64_t v) { return on_boundary(m, v) && m->xyz[3 * v + 2] > 1 - 1e-9; }

static void dented_top_stays_and_hexes_follow(void **state) {
  hex_mesh m;
  hb_context *ctx = meshed_cube(&m);
  double *x = malloc(sizeof(double) * 3 * (size_t)m.num_nodes), dented_alone = 1;
  int64_t v, h;
  (void)state;
  assert_non_null(x);
  memcpy(x, m.xyz, sizeof(double) * 3 * (size_t)m.num_nodes);
  /* The top face dents: its nodes sink by up to 0.45 at its centre, through the top layers,
   * which the move alone inverts. */
  for (v = 0; v < m.num_nodes; ++v)
    if (on_top(&m, v)) x[3 * v + 2] -= 0.45 * 16 * x[3 * v] * (1 - x[3 * v]) * x[3 * v + 1] * (1 - x[3 * v + 1]);
  for (h = 0; h < m.num_hexes; ++h) { /* the hexes' worst corner with the move alone */
    /* corner c: edges to its three neighbours in Gmsh order */
    static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
    int c, k;
    for (c = 0; c < 8; ++c) {
      double e[3][3], len[3], det;
      for (k = 0; k < 3; ++k) {
        int d;
        len[k] = 0;
        for (d = 0; d < 3; ++d) {
          e[k][d] = x[3 * m.hexes[8 * h + nb[c][k]] + d] - x[3 * m.hexes[8 * h + c] + d];
          len[k] += e[k][d] * e[k][d];
        }
        len[k] = sqrt(len[k]);
      }
      det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
            e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      det /= len[0] * len[1] * len[2];
      if (det < dented_alone) dented_alone = det;
    }
  }
  assert_int_equal(hb_refit_hex_nodes(ctx, x), HB_OK);
  nodes_equal(ctx, &m, x, on_boundary);
  assert_true(dented_alone <= 0);
  assert_true(min_sj(ctx) > 0.3);
  free(x);
  free(m.xyz);
  hb_destroy(ctx);
}

static void bad_positions_change_nothing(void **state) {
  hex_mesh m;
  hb_context *ctx = meshed_cube(&m);
  double *x = malloc(sizeof(double) * 3 * (size_t)m.num_nodes);
  const double before = min_sj(ctx);
  int64_t v, corner = -1;
  (void)state;
  assert_non_null(x);
  memcpy(x, m.xyz, sizeof(double) * 3 * (size_t)m.num_nodes);
  x[3 * (m.num_nodes / 2)] = NAN;
  assert_int_equal(hb_refit_hex_nodes(ctx, x), HB_ERR_INVALID_ARGUMENT);
  assert_non_null(strstr(hb_last_error(ctx), "NaN"));
  memcpy(x, m.xyz, sizeof(double) * 3 * (size_t)m.num_nodes);
  for (v = 0; v < m.num_nodes && corner < 0; ++v)
    if (m.node_class[v] == HB_HEX_NODE_CORNER) corner = v;
  assert_true(corner >= 0);
  for (v = 0; v < 3; ++v) x[3 * corner + v] = 1.5 - x[3 * corner + v]; /* through the cube */
  assert_int_equal(hb_refit_hex_nodes(ctx, x), HB_ERR_BLOCKS);
  nodes_equal(ctx, &m, m.xyz, NULL);
  assert_true(min_sj(ctx) == before);
  assert_int_equal(hb_refit_hex_nodes(ctx, NULL), HB_ERR_NULL_ARGUMENT);
  assert_int_equal(hb_refit_hex_nodes(NULL, x), HB_ERR_NULL_ARGUMENT);
  free(x);
  free(m.xyz);
  hb_destroy(ctx);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(thrown_inner_nodes_go_back),
      cmocka_unit_test(dented_top_stays_and_hexes_follow),
      cmocka_unit_test(bad_positions_change_nothing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
