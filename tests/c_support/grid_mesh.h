/*
 * Structured tetrahedral meshes of a box for the C99 ABI tests (header-only, every function
 * static). A grid of nx*ny*nz cubes, each split into the 6 tetrahedra of the Freudenthal
 * (Kuhn) subdivision along its main diagonal: the split is the same in every cube, so the mesh
 * is conforming. Every tetrahedron is positively oriented.
 *
 *   hbt_grid g;
 *   hbt_grid_make(&g, 3, 3, 3, 0.0);   -- the unit cube, 64 nodes, 162 tets
 *   hb_set_mesh(ctx, g.num_nodes, g.xyz, g.num_tets, g.tets);
 *   hbt_grid_free(&g);
 *
 * taper != 0 stretches z by (1 + taper * x): the top face becomes a tilted plane, so the frame
 * field is not constant and smoothing has real work to do. All six faces stay planar, so the
 * box classification (hbt_grid_classify, hbt_grid_boundary) stays valid.
 */
#ifndef HB_TESTS_C_SUPPORT_GRID_MESH_H
#define HB_TESTS_C_SUPPORT_GRID_MESH_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* static functions a test may not all use: no -Wunused-function */
#if defined(__GNUC__)
#  define HBT_FN static __attribute__((unused))
#else
#  define HBT_FN static
#endif

typedef struct hbt_grid {
  int nx, ny, nz;
  int64_t num_nodes, num_tets;
  double *xyz;   /* [3 * num_nodes] */
  int64_t *tets; /* [4 * num_tets] */
} hbt_grid;

HBT_FN int64_t hbt_grid_node(const hbt_grid *g, int i, int j, int k) {
  return (int64_t)i + (int64_t)(g->nx + 1) * ((int64_t)j + (int64_t)(g->ny + 1) * (int64_t)k);
}

/* Signed 6 * volume of tet (a, b, c, d). */
HBT_FN double hbt_six_volume(const double *xyz, const int64_t *t) {
  const double *a = xyz + 3 * t[0], *b = xyz + 3 * t[1], *c = xyz + 3 * t[2], *d = xyz + 3 * t[3];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/* The unit box [0,1]^3 cut in nx*ny*nz cubes. Returns 0 on success, -1 on a bad size or no memory. */
HBT_FN int hbt_grid_make(hbt_grid *g, int nx, int ny, int nz, double taper) {
  /* the 6 permutations of the axes: the tet walks 000 -> +e_p0 -> +e_p1 -> 111 */
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  int i, j, k, p, q;
  int64_t t = 0;
  memset(g, 0, sizeof *g);
  if (nx < 1 || ny < 1 || nz < 1) return -1;
  g->nx = nx;
  g->ny = ny;
  g->nz = nz;
  g->num_nodes = (int64_t)(nx + 1) * (ny + 1) * (nz + 1);
  g->num_tets = (int64_t)6 * nx * ny * nz;
  g->xyz = (double *)malloc(sizeof(double) * 3 * (size_t)g->num_nodes);
  g->tets = (int64_t *)malloc(sizeof(int64_t) * 4 * (size_t)g->num_tets);
  if (!g->xyz || !g->tets) {
    free(g->xyz);
    free(g->tets);
    memset(g, 0, sizeof *g);
    return -1;
  }
  for (k = 0; k <= nz; ++k)
    for (j = 0; j <= ny; ++j)
      for (i = 0; i <= nx; ++i) {
        double *x = g->xyz + 3 * hbt_grid_node(g, i, j, k);
        x[0] = (double)i / nx;
        x[1] = (double)j / ny;
        x[2] = (double)k / nz * (1.0 + taper * x[0]);
      }
  for (k = 0; k < nz; ++k)
    for (j = 0; j < ny; ++j)
      for (i = 0; i < nx; ++i)
        for (p = 0; p < 6; ++p) {
          int c[3] = {0, 0, 0};
          int64_t *tet = g->tets + 4 * t++;
          tet[0] = hbt_grid_node(g, i, j, k);
          for (q = 0; q < 2; ++q) {
            c[perm[p][q]] = 1;
            tet[q + 1] = hbt_grid_node(g, i + c[0], j + c[1], k + c[2]);
          }
          tet[3] = hbt_grid_node(g, i + 1, j + 1, k + 1);
          if (hbt_six_volume(g->xyz, tet) < 0) {
            const int64_t s = tet[0];
            tet[0] = tet[1];
            tet[1] = s;
          }
        }
  return 0;
}

HBT_FN void hbt_grid_free(hbt_grid *g) {
  free(g->xyz);
  free(g->tets);
  memset(g, 0, sizeof *g);
}

/* Bits of the box faces a node lies on: bit 2*axis for the low face, 2*axis+1 for the high one. */
HBT_FN unsigned hbt_grid_faces_of(const hbt_grid *g, int64_t node) {
  const int64_t sx = g->nx + 1, sy = g->ny + 1;
  const int i = (int)(node % sx), j = (int)((node / sx) % sy), k = (int)(node / (sx * sy));
  const int c[3] = {i, j, k}, n[3] = {g->nx, g->ny, g->nz};
  unsigned bits = 0;
  int a;
  for (a = 0; a < 3; ++a) {
    if (c[a] == 0) bits |= 1u << (2 * a);
    if (c[a] == n[a]) bits |= 1u << (2 * a + 1);
  }
  return bits;
}

HBT_FN int hbt_popcount6(unsigned b) {
  int n = 0;
  for (; b; b >>= 1) n += (int)(b & 1u);
  return n;
}

/* The CAD classification of the box: dim[n], tag[n] per node. Surface tags 1..6 (the face
 * with bit b has tag b+1), curve tags 100 + the bit pair, corner tags 200 + the bit triple (unique per entity),
 * volume tag 1. */
HBT_FN void hbt_grid_classify(const hbt_grid *g, int32_t *dim, int32_t *tag) {
  int64_t v;
  for (v = 0; v < g->num_nodes; ++v) {
    const unsigned bits = hbt_grid_faces_of(g, v);
    const int nb = hbt_popcount6(bits);
    int b = 0;
    while (nb == 1 && !(bits & (1u << b))) ++b;
    dim[v] = 3 - nb;
    tag[v] = nb == 0 ? 1 : nb == 1 ? b + 1 : nb == 2 ? 100 + (int32_t)bits : 200 + (int32_t)bits;
  }
}

/* The boundary triangles of the grid and their surface tag (as hbt_grid_classify). tri and tag
 * must hold 3 * hbt_grid_num_boundary(g) and hbt_grid_num_boundary(g) values. */
HBT_FN int64_t hbt_grid_num_boundary(const hbt_grid *g) {
  return (int64_t)4 * ((int64_t)g->nx * g->ny + (int64_t)g->ny * g->nz + (int64_t)g->nx * g->nz);
}

HBT_FN int64_t hbt_grid_boundary(const hbt_grid *g, int64_t *tri, int32_t *tag) {
  static const int face_of_tet[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  int64_t t, n = 0;
  int f, k;
  for (t = 0; t < g->num_tets; ++t)
    for (f = 0; f < 4; ++f) {
      unsigned common = 0x3f;
      int64_t v[3];
      for (k = 0; k < 3; ++k) {
        v[k] = g->tets[4 * t + face_of_tet[f][k]];
        common &= hbt_grid_faces_of(g, v[k]);
      }
      if (common) {
        int b = 0;
        while (!(common & (1u << b))) ++b;
        tri[3 * n] = v[0];
        tri[3 * n + 1] = v[1];
        tri[3 * n + 2] = v[2];
        tag[n++] = b + 1;
      }
    }
  return n;
}

/* Rotation matrix (row-major) of the unit quaternion (w, x, y, z); its columns are the axes. */
HBT_FN void hbt_quat_matrix(const double *q, double R[3][3]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  R[0][0] = 1 - 2 * (y * y + z * z);
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = 1 - 2 * (x * x + z * z);
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = 1 - 2 * (x * x + y * y);
}

/* How far two frames are from being the same cross (same three axes up to sign and order):
 * 0 when R1^T R2 is a signed permutation matrix, up to 1 - 1/sqrt(3) otherwise. */
HBT_FN double hbt_cross_distance(const double *q1, const double *q2) {
  double A[3][3], B[3][3], worst = 0;
  int i, j, k;
  hbt_quat_matrix(q1, A);
  hbt_quat_matrix(q2, B);
  for (j = 0; j < 3; ++j) {
    double best = 0;
    for (i = 0; i < 3; ++i) {
      double d = 0;
      for (k = 0; k < 3; ++k) d += A[k][i] * B[k][j];
      if (d < 0) d = -d;
      if (d > best) best = d;
    }
    if (1 - best > worst) worst = 1 - best;
  }
  return worst;
}

#endif /* HB_TESTS_C_SUPPORT_GRID_MESH_H */
