// Eq. 1 of the paper (distance between frames through G), alignment and interpolation.
#include <algorithm>
#include <cmath>
#include <utility>

#include "frame/frame.h"

namespace hb {

FrameMatch match_frames(const Quat &qi, const Quat &qj) {
  // |<qi, qj g>| = |<qj^-1 qi, g>|: left multiplication by a unit quaternion keeps the inner
  // product, so the best g is the element of G nearest to r = qj^-1 qi.
  const Quat r = qj.conjugate() * qi;
  double abs_dot = 0.0;
  const int g = nearest_cube_rotation(r, &abs_dot);
  return {std::max(0.0, 1.0 - abs_dot), g};
}

double frame_distance(const Quat &qi, const Quat &qj) {
  const Quat r = qj.conjugate() * qi;
  double c[4] = {std::abs(r.w()), std::abs(r.x()), std::abs(r.y()), std::abs(r.z())};
  // Sort descending with a fixed network of compare-exchanges.
  auto cx = [&](int i, int j) {
    if (c[i] < c[j]) std::swap(c[i], c[j]);
  };
  cx(0, 1), cx(2, 3), cx(0, 2), cx(1, 3), cx(1, 2);
  const double best = std::max({c[0], (c[0] + c[1]) * 0.70710678118654752440, 0.5 * (c[0] + c[1] + c[2] + c[3])});
  return std::max(0.0, 1.0 - best);
}

Quat align_to(const Quat &ref, const Quat &q) {
  Quat result = q * cube_group()[match_frames(ref, q).g];
  if (ref.coeffs().dot(result.coeffs()) < 0) result.coeffs() = -result.coeffs();
  return result;
}

Quat interpolate_frames(const Quat *frames, const double *weights, int n) {
  if (n <= 0) return Quat::Identity();
  int heaviest = 0;
  for (int k = 1; k < n; ++k)
    if (weights[k] > weights[heaviest]) heaviest = k;
  Quat mean = frames[heaviest];
  // Matching each frame to the running mean, not only to one reference, keeps the average
  // right when the frames spread over more than the matching's basin.
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (int k = 0; k < n; ++k) sum += weights[k] * align_to(mean, frames[k]).coeffs();
    const double norm = sum.norm();
    if (!(norm > 1e-12)) break;  // frames cancel out: keep the current mean
    Quat next;
    next.coeffs() = sum / norm;
    const bool settled = std::abs(std::abs(next.coeffs().dot(mean.coeffs())) - 1.0) < 1e-15;
    mean = next;
    if (settled) break;
  }
  return mean;
}

}  // namespace hb
