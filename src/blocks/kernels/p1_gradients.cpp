#include "blocks/kernels/p1_gradients.h"

#include <Eigen/LU>

namespace hb {

double p1_gradients(const Vec3 &p0, const Vec3 &p1, const Vec3 &p2, const Vec3 &p3, std::array<Vec3, 4> &grad) {
  Mat3 j;
  j.col(0) = p1 - p0;
  j.col(1) = p2 - p0;
  j.col(2) = p3 - p0;
  const Mat3 inv = j.inverse();  // rows: gradients of lambda_1..3
  grad[0] = -(inv.row(0) + inv.row(1) + inv.row(2)).transpose();
  for (int c = 0; c < 3; ++c) grad[size_t(c + 1)] = inv.row(c).transpose();
  return j.determinant() / 6.0;
}

}  // namespace hb
