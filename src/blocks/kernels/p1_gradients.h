// Gradients of the four P1 (barycentric) hat functions of a tetrahedron, and its volume.
//   Inputs: the corners p0..p3 of the tet.
//   Output: grad[i] = the constant gradient of lambda_i (lambda_i = 1 at p_i, 0 at the others):
//           with J = [p1 - p0, p2 - p0, p3 - p0] (columns), grad[1..3] are the rows of J^-1 and
//           grad[0] = -(grad[1] + grad[2] + grad[3]).
//   Returns: the signed volume det(J) / 6 (positive for a positively oriented tet).
#pragma once
#include <array>

#include "core/small_types.h"

namespace hb {

double p1_gradients(const Vec3 &p0, const Vec3 &p1, const Vec3 &p2, const Vec3 &p3, std::array<Vec3, 4> &grad);

}  // namespace hb
