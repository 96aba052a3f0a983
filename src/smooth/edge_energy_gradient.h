// Eq. 4 for one mesh edge and its exact derivatives. With M = Ri^T Rj (the rotation taking
// frame i to frame j), E(M) = sum_k H(M[., k]) + H(M[k, .]), H(v) = vx^2vy^2 + vy^2vz^2 + vz^2vx^2.
//
// The smoother never needs dE/dRi as a full matrix: every unknown of node i moves Ri along the
// rotation group, dRi = Ri [w]x for some body-frame axis w (see frame_parametrization.h), and
//   dE = <dE/dRi, Ri [w]x> = <M G^T, [w]x> = w . vee(M G^T - G M^T),   G = dE/dM,
// because dE/dRi = Rj G^T = Ri M G^T. So one 3-vector per (node, edge), the "torque"
// vee(M G^T - G M^T), carries the whole gradient. In world coordinates the torque on frame i
// is T = Ri vee(M G^T - G M^T) and the torque on frame j is -T (E does not change when both
// frames turn together), so one 3-vector per edge serves both ends. The kernels are inline:
// they are the inner loop of field_objective.cpp.
#pragma once
#include "frame/frame.h"

#if defined(__GNUC__)
#define HB_SMOOTH_INLINE inline __attribute__((always_inline))
#else
#define HB_SMOOTH_INLINE inline
#endif

namespace hb {

// Eq. 4 as a function of M (written with the squares of M's entries, exact for any matrix).
inline double edge_energy_of(const Mat3 &m) {
  const Mat3 s = m.cwiseAbs2();
  double e = 0.0;
  for (int k = 0; k < 3; ++k) {
    e += s(0, k) * s(1, k) + s(1, k) * s(2, k) + s(2, k) * s(0, k);  // H(column k)
    e += s(k, 0) * s(k, 1) + s(k, 1) * s(k, 2) + s(k, 2) * s(k, 0);  // H(row k)
  }
  return e;
}

// G = dE/dM: dH(column c)/dM_rc = 2 M_rc (sum of the other squares of column c), and likewise
// for row r, so G_rc = 2 M_rc (colsum_c + rowsum_r - 2 M_rc^2). Exact for any matrix M (not only
// rotations), which is what the matrix-level finite-difference test checks.
inline Mat3 edge_energy_dm(const Mat3 &m) {
  const Mat3 s = m.cwiseAbs2();
  const Vec3 row = s.rowwise().sum();
  const Eigen::RowVector3d col = s.colwise().sum();
  Mat3 g;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) g(r, c) = 2.0 * m(r, c) * (row[r] + col[c] - 2.0 * s(r, c));
  return g;
}

// Eq. 4 of M and the body-frame torque vee(M G^T - G M^T) of frame i, for a rotation M.
// On the rotation group rows and columns of M are unit, so H(v) = (1 - sum v^4) / 2 and Eq. 4
// equals 3 - sum M_rc^4: along the group its derivative is that of -sum M_rc^4, G = -4 M^3
// (entrywise), the exact gradient of Eq. 4 projected on the tangent space (the only part the
// chain rule through R(angles) sees), at a third of the cost of the full G. The energy itself is
// kept in the product form of Eq. 4, which has no cancellation near 0.
HB_SMOOTH_INLINE double edge_energy_and_torque(const Mat3 &m, Vec3 *torque) {
  const Mat3 s = m.cwiseAbs2();
  double e = 0.0;
  for (int k = 0; k < 3; ++k) {
    e += s(0, k) * s(1, k) + s(1, k) * s(2, k) + s(2, k) * s(0, k);
    e += s(k, 0) * s(k, 1) + s(k, 1) * s(k, 2) + s(k, 2) * s(k, 0);
  }
  const Mat3 c = s.cwiseProduct(m);
  // Antisymmetric entries of M C^T: (M C^T)(a,b) = M.row(a) . C.row(b).
  const double t0 = m.row(2).dot(c.row(1)) - m.row(1).dot(c.row(2));
  const double t1 = m.row(0).dot(c.row(2)) - m.row(2).dot(c.row(0));
  const double t2 = m.row(1).dot(c.row(0)) - m.row(0).dot(c.row(1));
  *torque = Vec3(-4.0 * t0, -4.0 * t1, -4.0 * t2);
  return e;
}

// The inner loop of field_objective.cpp: Eq. 4 of the edge (ri, rj) and the world-frame
// torque on frame i, ri * edge_energy_and_torque(ri^T rj) (the torque on frame j is its
// opposite). Forced inline: GCC at -O2 otherwise keeps it and the 3x3 product out of line.
HB_SMOOTH_INLINE double edge_energy_and_world_torque(const Mat3 &ri, const Mat3 &rj, Vec3 *world_torque) {
  // Written out in scalars: with Eigen loops GCC -O2 keeps M on the stack (store/reload
  // stalls). Same arithmetic as edge_energy_and_torque(ri^T rj).
  const double *a = ri.data(), *b = rj.data();  // column-major: column c at [3c, 3c+3)
  double m[3][3], s[3][3], c[3][3];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      m[r][k] = a[3 * r] * b[3 * k] + a[3 * r + 1] * b[3 * k + 1] + a[3 * r + 2] * b[3 * k + 2];
      s[r][k] = m[r][k] * m[r][k];
      c[r][k] = s[r][k] * m[r][k];
    }
  double e = 0.0;
  for (int k = 0; k < 3; ++k) {
    e += s[0][k] * s[1][k] + s[1][k] * s[2][k] + s[2][k] * s[0][k];
    e += s[k][0] * s[k][1] + s[k][1] * s[k][2] + s[k][2] * s[k][0];
  }
  auto mc = [&m, &c](int p, int q) { return m[p][0] * c[q][0] + m[p][1] * c[q][1] + m[p][2] * c[q][2]; };
  const double t0 = -4.0 * (mc(2, 1) - mc(1, 2)), t1 = -4.0 * (mc(0, 2) - mc(2, 0)), t2 = -4.0 * (mc(1, 0) - mc(0, 1));
  *world_torque = Vec3(a[0] * t0 + a[3] * t1 + a[6] * t2, a[1] * t0 + a[4] * t1 + a[7] * t2,
                       a[2] * t0 + a[5] * t1 + a[8] * t2);
  return e;
}

// The same torque from the full G = dE/dM (valid for any M; reference for the tests).
inline Vec3 edge_torque_exact(const Mat3 &m) {
  const Mat3 g = edge_energy_dm(m);
  const double a21 = m.row(2).dot(g.row(1)), a12 = m.row(1).dot(g.row(2));
  const double a02 = m.row(0).dot(g.row(2)), a20 = m.row(2).dot(g.row(0));
  const double a10 = m.row(1).dot(g.row(0)), a01 = m.row(0).dot(g.row(1));
  return Vec3(a21 - a12, a02 - a20, a10 - a01);
}

// Reference form, for tests and for callers that work with matrices: Eq. 4 for frames Ri, Rj
// and its gradients with respect to the entries of Ri and Rj (dE/dRi = Rj G^T, dE/dRj = Ri G).
// Either gradient pointer may be null.
double edge_energy_gradient(const Mat3 &ri, const Mat3 &rj, Mat3 *de_dri, Mat3 *de_drj);

}  // namespace hb
