// The 24 rotations of the cube group G as quaternions, and the nearest element to a rotation.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "frame/frame.h"

namespace hb {

namespace {

// One sign for each rotation: w > 0, or else the first non-zero component positive.
Quat canonical_sign(Quat q) {
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double v : c) {
    if (std::abs(v) > 1e-12) {
      if (v < 0) q.coeffs() = -q.coeffs();
      break;
    }
  }
  return q;
}

// G is the set of signed permutation matrices of determinant +1; build it from them rather
// than from a table so that it is right by construction.
std::array<Quat, 24> build_cube_group() {
  std::array<Quat, 24> group;
  int count = 0;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto &p : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 m = Mat3::Zero();
      for (int col = 0; col < 3; ++col) m(p[col], col) = (signs >> col & 1) ? -1.0 : 1.0;
      if (m.determinant() < 0) continue;
      Quat q(m);
      q.normalize();
      group[count++] = canonical_sign(q);
    }
  }
  // Identity first, then a fixed order.
  std::stable_sort(group.begin(), group.end(), [](const Quat &a, const Quat &b) { return a.w() > b.w(); });
  return group;
}

}  // namespace

const std::array<Quat, 24> &cube_group() {
  static const std::array<Quat, 24> group = build_cube_group();
  return group;
}

namespace {
struct Tables {
  int product[24][24];
  int inverse[24];
  int angle[24];
};
const Tables &tables() {
  static const Tables t = [] {
    Tables x{};
    const auto &g = cube_group();
    for (int a = 0; a < 24; ++a) {
      for (int b = 0; b < 24; ++b) x.product[a][b] = nearest_cube_rotation(g[a] * g[b]);
      x.inverse[a] = nearest_cube_rotation(g[a].conjugate());
      const double half = std::acos(std::min(1.0, std::abs(g[a].w())));
      x.angle[a] = int(std::lround(2.0 * half * 180.0 / M_PI));
    }
    return x;
  }();
  return t;
}
}  // namespace

int cube_product(int a, int b) { return tables().product[a][b]; }
int cube_inverse(int a) { return tables().inverse[a]; }
int cube_rotation_angle(int a) { return tables().angle[a]; }

int nearest_cube_rotation(const Quat &r, double *abs_dot) {
  const auto &group = cube_group();
  int best = 0;
  double best_dot = -1.0;
  for (int g = 0; g < 24; ++g) {
    const double d = std::abs(r.coeffs().dot(group[g].coeffs()));
    if (d > best_dot + 1e-15) {  // ties keep the lowest index: deterministic
      best_dot = d;
      best = g;
    }
  }
  if (abs_dot) *abs_dot = best_dot;
  return best;
}

}  // namespace hb
