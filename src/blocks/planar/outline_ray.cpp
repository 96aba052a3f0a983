#include "blocks/planar/outline_ray.h"

#include <cmath>

namespace hb {

std::vector<SegmentHit> ray_hits(const std::vector<Vec2> &line, bool closed, const Vec2 &p, const Vec2 &dir,
                                 double min_t, double end_slack) {
  auto cross = [](const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); };
  std::vector<SegmentHit> hits;
  const size_t segments = closed ? line.size() : (line.empty() ? 0 : line.size() - 1);
  for (size_t i = 0; i < segments; ++i) {
    const Vec2 &a = line[i], ab = line[(i + 1) % line.size()] - a;
    const double den = cross(dir, ab);
    // Parallel to rounding (a relative sine of 1e-15): no single crossing point.
    if (std::abs(den) <= 1e-15 * ab.norm() * dir.norm()) continue;
    const double t = cross(a - p, ab) / den, u = cross(a - p, dir) / den;  // p + t dir = a + u ab
    const double slack = end_slack / ab.norm();
    if (t > min_t && u >= -slack && u <= 1 + slack) hits.push_back({t, i, u});
  }
  return hits;
}

RayHit first_outline_hit(const std::vector<std::vector<Vec2>> &lines, bool closed, const Vec2 &p, const Vec2 &dir,
                         double eps) {
  RayHit hit;
  for (size_t l = 0; l < lines.size(); ++l)
    for (const SegmentHit &h : ray_hits(lines[l], closed, p, dir, eps))
      if (h.t < hit.t) hit = {h.t, l, h.seg};
  return hit;
}

}  // namespace hb
