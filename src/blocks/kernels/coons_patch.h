// Coons patch (bilinearly blended transfinite interpolation) of a four-sided patch.
//   Inputs: (u, v) in [0, 1]^2; the boundary points b = X(u, 0), t = X(u, 1), l = X(0, v),
//           r = X(1, v); the corners c00 = X(0, 0), c10 = X(1, 0), c11 = X(1, 1), c01 = X(0, 1).
//   Output: X(u, v) = (1-v) b + v t + (1-u) l + u r
//                     - [(1-u)(1-v) c00 + u(1-v) c10 + u v c11 + (1-u) v c01],
//           the sums taken in this order (the same round-off wherever it is used).
// P: any vector type with + - and scalar * (Vec2, Vec3). Used for the face grids of the graph
// cells, their sampled patches, and the cap quad meshes of the sweeps and stepped extrusions.
#pragma once

namespace hb {

template <class P>
P coons_patch(double u, double v, const P &b, const P &t, const P &l, const P &r, const P &c00, const P &c10,
              const P &c11, const P &c01) {
  return (1 - v) * b + v * t + (1 - u) * l + u * r -
         ((1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + u * v * c11 + (1 - u) * v * c01);
}

}  // namespace hb
