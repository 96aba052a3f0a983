// The first point where a straight ray meets a set of polylines: the one intersection behind
// the cap's straight continuations (concave corners, restored separatrices, hole cuts) and the
// stepped layout's corner continuations.
#pragma once
#include <cstddef>
#include <vector>

#include "blocks/sweep_extrusion.h"  // Vec2

namespace hb {

struct RayHit {
  double t = 1e300;  // p + t dir is the hit; 1e300 when the ray meets nothing
  size_t line = 0;   // which polyline, and which of its segments (seg to seg + 1, wrapping if closed)
  size_t seg = 0;
  bool found() const { return t < 1e299; }
};

// First hit of p + t dir with t > eps on the segments of lines. closed: each line is a loop
// (its last node joins its first, as the outline loops); else open polylines. eps keeps the
// ray off the segments it starts on. Segments parallel to dir (to rounding) are not hit.
RayHit first_outline_hit(const std::vector<std::vector<Vec2>> &lines, bool closed, const Vec2 &p, const Vec2 &dir,
                         double eps);

}  // namespace hb
