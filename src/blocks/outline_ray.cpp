#include "blocks/outline_ray.h"

#include <cmath>

namespace hb {

RayHit first_outline_hit(const std::vector<std::vector<Vec2>> &lines, bool closed, const Vec2 &p, const Vec2 &dir,
                         double eps) {
  auto cross = [](const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); };
  RayHit hit;
  for (size_t l = 0; l < lines.size(); ++l) {
    const auto &line = lines[l];
    const size_t segments = closed ? line.size() : (line.empty() ? 0 : line.size() - 1);
    for (size_t i = 0; i < segments; ++i) {
      const Vec2 &a = line[i], ab = line[(i + 1) % line.size()] - a;
      const double den = cross(dir, ab);
      // Parallel to rounding (a relative sine of 1e-15): no single crossing point.
      if (std::abs(den) <= 1e-15 * ab.norm() * dir.norm()) continue;
      const double t = cross(a - p, ab) / den, u = cross(a - p, dir) / den;  // p + t dir = a + u ab
      if (t > eps && u >= 0 && u <= 1 && t < hit.t) hit = {t, l, i};
    }
  }
  return hit;
}

}  // namespace hb
