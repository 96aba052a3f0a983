// Frames constrained by the boundary: an axis on a normal, curve frames from two normals.
#include <cmath>

#include "frame/frame.h"

namespace hb {

Quat snap_axis_to(const Quat &q, const Vec3 &n) {
  const Mat3 r = to_matrix(q);
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(r.col(c).dot(n)) > std::abs(r.col(k).dot(n))) k = c;
  const Vec3 axis = r.col(k).dot(n) >= 0 ? Vec3(r.col(k)) : Vec3(-r.col(k));
  // The minimal rotation taking that axis onto n keeps the other two axes as close as possible.
  const Quat turn = Quat::FromTwoVectors(axis, n);
  Quat out = turn * q;
  out.normalize();
  return out;
}

Quat frame_from_normal(const Vec3 &n) {
  // The coordinate axis least aligned with n gives a well-conditioned first tangent.
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(n[c]) < std::abs(n[k])) k = c;
  const Vec3 t1 = n.cross(Vec3::Unit(k)).normalized();
  const Vec3 t2 = n.cross(t1);
  Mat3 m;
  m.col(0) = t1;
  m.col(1) = t2;
  m.col(2) = n;
  return from_matrix(m);
}

Quat curve_frame(const Vec3 &t, const Vec3 &n1, const Vec3 &n2) {
  // Work in the plane orthogonal to t, with e1 along the first normal's projection.
  Vec3 m1 = n1 - n1.dot(t) * t;
  Vec3 m2 = n2 - n2.dot(t) * t;
  if (m1.norm() < 1e-12) m1 = m2;
  if (m1.norm() < 1e-12) return frame_from_normal(t);
  m1.normalize();
  const Vec3 e1 = m1, e2 = t.cross(m1);
  double phi = 0.0;
  if (m2.norm() > 1e-12) {
    m2.normalize();
    // A cross is invariant under quarter turns: average the two crosses through the angle 4*phi,
    // so that a 90, 180 or 270 degree dihedral angle gives both normals exactly.
    const double phi2 = std::atan2(m2.dot(e2), m2.dot(e1));
    const double cx = 1.0 + std::cos(4.0 * phi2), sy = std::sin(4.0 * phi2);
    if (std::hypot(cx, sy) > 1e-9) phi = 0.25 * std::atan2(sy, cx);
  }
  const Vec3 a1 = std::cos(phi) * e1 + std::sin(phi) * e2;
  const Vec3 a2 = t.cross(a1);
  Mat3 m;
  m.col(0) = a1;
  m.col(1) = a2;
  m.col(2) = t;
  return from_matrix(m);
}

}  // namespace hb
