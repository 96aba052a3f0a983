/*
 * HB_ARRAY_HEX_NODE_ENTITY through the C ABI (C99): the CAD tag of the entity each hex node
 * lies on. On a tapered box (its top face a tilted plane) with the box classification of
 * c_support/grid_mesh.h (surfaces 1..6, curves 100 + bits, corners 200 + bits), every
 * surface node must lie on the plane of its surface's tag and on that surface's triangles, every
 * curve node on both planes of its curve and on its segments, every corner at its corner; tags
 * appear only for what the classification calls gave (all -1 without any).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include <cmocka.h>

#include "c_support/grid_mesh.h"
#include "hexblocks/hexblocks.h"

#define TAPER 0.4
#define N 4 /* cubes per axis */

enum { WITH_NODES = 1, WITH_TRIANGLES = 2, WITH_SEGMENTS = 4 };

typedef struct box {
  hbt_grid g;
  int64_t ntri, nseg;
  int64_t *tri, *seg;
  int32_t *tri_tag, *seg_tag, *dim, *tag;
} box;

/* The box and its whole classification (segments: the grid edges along the 12 box edges). */
static void box_make(box *b) {
  int64_t v;
  int a;
  memset(b, 0, sizeof *b);
  assert_int_equal(hbt_grid_make(&b->g, N, N, N, TAPER), 0);
  b->ntri = hbt_grid_num_boundary(&b->g);
  b->tri = malloc(sizeof(int64_t) * 3 * (size_t)b->ntri);
  b->tri_tag = malloc(sizeof(int32_t) * (size_t)b->ntri);
  b->seg = malloc(sizeof(int64_t) * 2 * 12 * N);
  b->seg_tag = malloc(sizeof(int32_t) * 12 * N);
  b->dim = malloc(sizeof(int32_t) * (size_t)b->g.num_nodes);
  b->tag = malloc(sizeof(int32_t) * (size_t)b->g.num_nodes);
  assert_true(b->tri && b->tri_tag && b->seg && b->seg_tag && b->dim && b->tag);
  assert_int_equal(hbt_grid_boundary(&b->g, b->tri, b->tri_tag), b->ntri);
  hbt_grid_classify(&b->g, b->dim, b->tag);
  for (v = 0; v < b->g.num_nodes; ++v)
    for (a = 0; a < 3; ++a) {
      const int64_t stride = a == 0 ? 1 : a == 1 ? N + 1 : (int64_t)(N + 1) * (N + 1);
      const int64_t c = (v / stride) % (N + 1);
      unsigned common;
      if (c == N) continue;
      common = hbt_grid_faces_of(&b->g, v) & hbt_grid_faces_of(&b->g, v + stride);
      if (hbt_popcount6(common) != 2) continue;
      b->seg[2 * b->nseg] = v;
      b->seg[2 * b->nseg + 1] = v + stride;
      b->seg_tag[b->nseg++] = 100 + (int32_t)common;
    }
  assert_int_equal(b->nseg, 12 * N);
}

static void box_free(box *b) {
  hbt_grid_free(&b->g);
  free(b->tri);
  free(b->tri_tag);
  free(b->seg);
  free(b->seg_tag);
  free(b->dim);
  free(b->tag);
}

/* Signed distance-like residual of point p to face bit f of the tapered box. */
static double plane_residual(int f, const double *p) {
  const int axis = f / 2, high = f % 2;
  if (!high) return p[axis];
  if (axis < 2) return p[axis] - 1.0;
  return (p[2] - (1.0 + TAPER * p[0])) / sqrt(1.0 + TAPER * TAPER);
}

static double sq(double x) { return x * x; }

static double point_segment_d2(const double *p, const double *a, const double *b) {
  double ab[3], ap[3], l2 = 0, t = 0, d2 = 0;
  int k;
  for (k = 0; k < 3; ++k) {
    ab[k] = b[k] - a[k];
    ap[k] = p[k] - a[k];
    l2 += ab[k] * ab[k];
    t += ap[k] * ab[k];
  }
  t = l2 > 0 ? t / l2 : 0;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  for (k = 0; k < 3; ++k) d2 += sq(a[k] + t * ab[k] - p[k]);
  return d2;
}

/* Distance from p to triangle (a, b, c): inside the prism over it the plane distance, else the
 * nearest edge (a brute-force reference independent of the engine's). */
static double point_triangle_d(const double *p, const double *a, const double *b, const double *c) {
  double u[3], v[3], w[3], n[3], nn, s0, s1, s2, d2;
  int k;
  for (k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = p[k] - a[k];
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  nn = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  {
    /* barycentric signs through the sub-triangle normals */
    const double *P[3] = {a, b, c};
    double s[3];
    int i;
    for (i = 0; i < 3; ++i) {
      const double *q0 = P[i], *q1 = P[(i + 1) % 3];
      double e[3], r[3], x[3];
      for (k = 0; k < 3; ++k) {
        e[k] = q1[k] - q0[k];
        r[k] = p[k] - q0[k];
      }
      x[0] = e[1] * r[2] - e[2] * r[1];
      x[1] = e[2] * r[0] - e[0] * r[2];
      x[2] = e[0] * r[1] - e[1] * r[0];
      s[i] = x[0] * n[0] + x[1] * n[1] + x[2] * n[2];
    }
    s0 = s[0];
    s1 = s[1];
    s2 = s[2];
  }
  if (s0 >= 0 && s1 >= 0 && s2 >= 0) return fabs(w[0] * n[0] + w[1] * n[1] + w[2] * n[2]) / nn;
  d2 = point_segment_d2(p, a, b);
  if (point_segment_d2(p, b, c) < d2) d2 = point_segment_d2(p, b, c);
  if (point_segment_d2(p, a, c) < d2) d2 = point_segment_d2(p, a, c);
  return sqrt(d2);
}

typedef struct hexes {
  const double *xyz;
  const int32_t *cls, *ent;
  int64_t m;
} hexes;

/* Runs every stage on the box with the given parts of its classification. */
static hb_context *run_box(const box *b, int parts, hexes *h) {
  hb_context *ctx = NULL;
  int64_t n3 = 0, nc = 0, ne = 0;
  hb_status s;
  assert_int_equal(hb_create(&ctx), HB_OK);
  assert_int_equal(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 2), HB_OK);
  /* hexes smaller than the tets: boundary nodes inside triangles, not only at tet nodes */
  assert_int_equal(hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, 0.09), HB_OK);
  assert_int_equal(hb_set_mesh(ctx, b->g.num_nodes, b->g.xyz, b->g.num_tets, b->g.tets), HB_OK);
  if (parts & WITH_NODES) assert_int_equal(hb_set_node_classification(ctx, b->dim, b->tag), HB_OK);
  if (parts & WITH_TRIANGLES) assert_int_equal(hb_set_boundary_triangles(ctx, b->ntri, b->tri, b->tri_tag), HB_OK);
  if (parts & WITH_SEGMENTS) assert_int_equal(hb_set_feature_segments(ctx, b->nseg, b->seg, b->seg_tag), HB_OK);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_extract_graph(ctx), HB_OK);
  s = hb_mesh_blocks(ctx);
  if (s != HB_OK) print_message("hb_mesh_blocks: %s (%s)\n", hb_status_string(s), hb_last_error(ctx));
  assert_int_equal(s, HB_OK);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, &h->xyz, &n3), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_CLASS, &h->cls, &nc), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_ENTITY, &h->ent, &ne), HB_OK);
  h->m = nc;
  assert_true(nc > 0);
  assert_int_equal(n3, 3 * nc);
  assert_int_equal(ne, nc);
  return ctx;
}

static int bit_of_surface_tag(int32_t t) { return t - 1; }

/* Checks every tag against the geometry; returns the number of nodes of each class seen. */
static void check_tags(const box *b, const hexes *h, int curves_tagged, int corners_tagged, int64_t count[5]) {
  double worst_plane = 0, worst_tri = 0, worst_seg = 0, worst_corner = 0;
  int64_t i, t;
  memset(count, 0, 5 * sizeof count[0]);
  for (i = 0; i < h->m; ++i) {
    const double *p = h->xyz + 3 * i;
    const int32_t tag = h->ent[i];
    ++count[h->cls[i]];
    switch (h->cls[i]) {
      case HB_HEX_NODE_BLOCK_INTERIOR:
      case HB_HEX_NODE_BLOCK_FACE:
        assert_int_equal(tag, -1);
        break;
      case HB_HEX_NODE_SURFACE: {
        double own = 1e300, other = 1e300;
        if (tag < 1 || tag > 6) print_message("surface node %ld: tag %d\n", (long)i, (int)tag);
        assert_in_range(tag, 1, 6);
        worst_plane = fmax(worst_plane, fabs(plane_residual(bit_of_surface_tag(tag), p)));
        for (t = 0; t < b->ntri; ++t) {
          const int64_t *v = b->tri + 3 * t;
          const double d = point_triangle_d(p, b->g.xyz + 3 * v[0], b->g.xyz + 3 * v[1], b->g.xyz + 3 * v[2]);
          if (b->tri_tag[t] == tag) own = fmin(own, d);
          else other = fmin(other, d);
        }
        worst_tri = fmax(worst_tri, own);
        /* the reported surface is the nearest one (both ~0 only on a curve, not here) */
        assert_true(own <= other);
        break;
      }
      case HB_HEX_NODE_CURVE: {
        double own = 1e300;
        int f;
        if (!curves_tagged) {
          assert_int_equal(tag, -1);
          break;
        }
        assert_true(tag > 100 && tag < 200 && hbt_popcount6((unsigned)(tag - 100)) == 2);
        for (f = 0; f < 6; ++f)
          if ((unsigned)(tag - 100) & (1u << f)) worst_plane = fmax(worst_plane, fabs(plane_residual(f, p)));
        for (t = 0; t < b->nseg; ++t)
          if (b->seg_tag[t] == tag)
            own = fmin(own, sqrt(point_segment_d2(p, b->g.xyz + 3 * b->seg[2 * t], b->g.xyz + 3 * b->seg[2 * t + 1])));
        worst_seg = fmax(worst_seg, own);
        break;
      }
      case HB_HEX_NODE_CORNER: {
        const unsigned bits = (unsigned)(tag - 200);
        double c[3];
        int a;
        if (!corners_tagged) {
          assert_int_equal(tag, -1);
          break;
        }
        assert_true(tag > 200 && hbt_popcount6(bits) == 3);
        for (a = 0; a < 3; ++a) c[a] = (bits & (1u << (2 * a + 1))) ? 1.0 : 0.0;
        if (bits & (1u << 5)) c[2] = 1.0 + TAPER * c[0];
        worst_corner = fmax(worst_corner, sqrt(sq(p[0] - c[0]) + sq(p[1] - c[1]) + sq(p[2] - c[2])));
        break;
      }
      default:
        fail_msg("hex node %ld has class %d", (long)i, (int)h->cls[i]);
    }
  }
  print_message("%ld nodes (%ld surface, %ld curve, %ld corner): plane residual %.1e, triangle distance "
                "%.1e, segment distance %.1e, corner distance %.1e\n",
                (long)h->m, (long)count[2], (long)count[3], (long)count[4], worst_plane, worst_tri, worst_seg,
                worst_corner);
  assert_true(worst_plane < 1e-9);
  assert_true(worst_tri < 1e-9);
  assert_true(worst_seg < 1e-9);
  assert_true(worst_corner < 1e-9);
}

/* Every hex node without a CAD tag (-1), and some of them on the boundary. */
static void check_untagged(const hexes *h) {
  int64_t i, boundary = 0;
  for (i = 0; i < h->m; ++i) {
    assert_int_equal(h->ent[i], -1);
    boundary += h->cls[i] >= HB_HEX_NODE_SURFACE;
  }
  assert_true(boundary > 0);
}

/* ------------------------------------------------------------ tests */

/* One classification given to the engine and the tags its hex nodes must then carry. */
typedef struct tag_case {
  const char *name;
  int parts;                         /* WITH_*: the classification calls made */
  int surfaces_tagged;               /* 0: no tag anywhere (check_untagged) */
  int curves_tagged, corners_tagged; /* check_tags: curve / corner nodes carry their CAD tag */
  int64_t corners;                   /* corner nodes expected; -1: not checked */
} tag_case;

static tag_case kTagCases[] = {
    {"test_full_classification", WITH_NODES | WITH_TRIANGLES | WITH_SEGMENTS, 1, 1, 1, 8},
    /* Node tags alone: the surfaces follow from the tags of their nodes, the curves from theirs. */
    {"test_node_tags_only", WITH_NODES, 1, 1, 1, -1},
    /* Tagged triangles alone: surface tags, but the curves and corners the engine derived have none. */
    {"test_triangle_tags_only", WITH_TRIANGLES, 1, 0, 0, -1},
    /* No classification: the engine's own surfaces have no CAD tag, every value is -1. */
    {"test_unclassified", 0, 0, 0, 0, -1},
};

static void test_tag_case(void **state) {
  const tag_case *c = *state;
  box b;
  hexes h;
  int64_t count[5];
  hb_context *ctx;
  box_make(&b);
  ctx = run_box(&b, c->parts, &h);
  if (c->surfaces_tagged) {
    check_tags(&b, &h, c->curves_tagged, c->corners_tagged, count);
    assert_true(count[HB_HEX_NODE_SURFACE] > 0);
    assert_true(count[HB_HEX_NODE_CURVE] > 0);
    if (c->corners >= 0) assert_int_equal(count[HB_HEX_NODE_CORNER], c->corners);
  } else {
    check_untagged(&h);
  }
  hb_destroy(ctx);
  box_free(&b);
}

/* One per row of kTagCases, under the row's name. */
#define TAG_CASE(i) {kTagCases[i].name, test_tag_case, NULL, NULL, &kTagCases[i]}

/* The array's type and lifetime: int32, a blocks result, discarded with a new classification. */
static void test_availability(void **state) {
  box b;
  hexes h;
  const double *dp;
  const int64_t *ip64;
  const int32_t *ip32;
  int64_t count;
  hb_context *ctx;
  (void)state;
  box_make(&b);
  ctx = run_box(&b, WITH_NODES | WITH_TRIANGLES | WITH_SEGMENTS, &h);
  assert_int_equal(hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_ENTITY, &dp, &count), HB_ERR_WRONG_TYPE);
  assert_int_equal(hb_get_array_int64(ctx, HB_ARRAY_HEX_NODE_ENTITY, &ip64, &count), HB_ERR_WRONG_TYPE);
  assert_int_equal(hb_set_node_classification(ctx, b.dim, b.tag), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_ENTITY, &ip32, &count), HB_ERR_NO_RESULT);
  assert_int_equal(count, 0);
  assert_int_equal(hb_init_field(ctx), HB_OK);
  assert_int_equal(hb_smooth(ctx), HB_OK);
  assert_int_equal(hb_extract_graph(ctx), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_ENTITY, &ip32, &count), HB_ERR_NO_RESULT);
  assert_int_equal(hb_mesh_blocks(ctx), HB_OK);
  assert_int_equal(hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_ENTITY, &ip32, &count), HB_OK);
  assert_int_equal(count, h.m);
  hb_destroy(ctx);
  box_free(&b);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      TAG_CASE(0), TAG_CASE(1), TAG_CASE(2), TAG_CASE(3), cmocka_unit_test(test_availability),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
