// Quaternions, rotation matrices and XYZ Euler angles.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "frame/frame.h"

namespace hb {

Mat3 to_matrix(const Quat &q) { return q.normalized().toRotationMatrix(); }

Quat from_matrix(const Mat3 &m) {
  Mat3 r = m;
  // Tolerate round-off: project onto the nearest rotation when m is not orthonormal.
  if ((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-12) {
    Eigen::JacobiSVD<Mat3> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 u = svd.matrixU();
    const Mat3 v = svd.matrixV();
    if ((u * v.transpose()).determinant() < 0) u.col(2) = -u.col(2);
    r = u * v.transpose();
  }
  Quat q(r);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}

Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Mat3 from_euler_xyz(const Vec3 &abc) { return rot_x(abc[0]) * rot_y(abc[1]) * rot_z(abc[2]); }

Vec3 to_euler_xyz(const Mat3 &m) {
  // M = Rx(a) Ry(b) Rz(c): M02 = sin b, M12 = -sin a cos b, M22 = cos a cos b,
  // M01 = -cos b sin c, M00 = cos b cos c.
  const double sb = std::clamp(m(0, 2), -1.0, 1.0);
  const double b = std::asin(sb);
  if (std::abs(sb) < 1.0 - 1e-12) return Vec3(std::atan2(-m(1, 2), m(2, 2)), b, std::atan2(-m(0, 1), m(0, 0)));
  // Gimbal lock: only a +- c is defined; put it all in a.
  return Vec3(std::atan2(m(2, 1), m(1, 1)), b, 0.0);
}

Quat away_from_gimbal_lock(const Quat &q) {
  const auto &group = cube_group();
  Quat best = q;
  double best_lock = 2.0;
  for (int g = 0; g < 24; ++g) {
    const Quat candidate = q * group[g];
    const double lock = std::abs(to_matrix(candidate)(0, 2));
    if (lock < best_lock - 1e-15) {
      best_lock = lock;
      best = candidate;
    }
  }
  return best;
}

}  // namespace hb
