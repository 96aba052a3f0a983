// Closest points on a segment and on a triangle (Ericson, Real-Time Collision Detection,
// 5.1.2 and 5.1.5): the one geometric kernel behind the boundary distance, the nearest CAD
// entity of a hex node and the projection of swept nodes onto the side surface.
#pragma once
#include <algorithm>

#include "mesh/tet_mesh.h"

namespace hb {

inline Vec3 closest_point_on_segment(const Vec3 &p, const Vec3 &a, const Vec3 &b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Regions of the plane around the triangle, tested vertex, edge, then face, with the
// barycentric numerators (no division until the region is known). A degenerate (collinear)
// triangle is its edges.
inline Vec3 closest_point_on_triangle(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return closest_point_on_segment(p, a, b);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return closest_point_on_segment(p, a, c);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return closest_point_on_segment(p, b, c);
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    const Vec3 q[3] = {closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c),
                       closest_point_on_segment(p, a, c)};
    size_t best = 0;
    for (size_t k = 1; k < 3; ++k)
      if ((q[k] - p).squaredNorm() < (q[best] - p).squaredNorm()) best = k;
    return q[best];
  }
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

}  // namespace hb
