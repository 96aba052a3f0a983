// Where a straight ray meets polylines: every crossing of one polyline (the stepped O-grid's
// rays, which cross several loops on their way out), and the first one over a set of
// polylines, the one intersection behind the cap's straight continuations (concave corners,
// restored separatrices, hole cuts) and the stepped layout's corner continuations.
#pragma once
#include <cstddef>
#include <vector>

#include "blocks/planar/sweep_extrusion.h"  // Vec2

namespace hb {

// One crossing of the ray p + t dir with segment seg of a polyline, from node seg to the next:
// p + t dir = a + u (b - a).
struct SegmentHit {
  double t = 0;
  size_t seg = 0;
  double u = 0;
};

// Every crossing with t > min_t of the ray p + t dir with the segments of line, in segment
// order. closed: the last node joins the first (the outline loops); else an open polyline.
// min_t keeps the ray off the segments it starts on. end_slack: a crossing that misses a
// segment's ends by up to this length still counts (u then lies up to end_slack / |b - a|
// outside [0, 1]): a ray aimed at a corner meets it there, where round-off may put it just
// beyond both sides' ends; 0: the segments themselves. Segments parallel to dir to rounding
// (a relative sine of 1e-15) have no single crossing point and are not crossed.
std::vector<SegmentHit> ray_hits(const std::vector<Vec2> &line, bool closed, const Vec2 &p, const Vec2 &dir,
                                 double min_t, double end_slack = 0);

struct RayHit {
  double t = 1e300;  // p + t dir is the hit; 1e300 when the ray meets nothing
  size_t line = 0;   // which polyline, and which of its segments (seg to seg + 1, wrapping if closed)
  size_t seg = 0;
  bool found() const { return t < 1e299; }
};

// First hit of p + t dir with t > eps on the segments of lines (ray_hits without slack, the
// smallest t; on a tie the first line and segment). closed: each line is a loop; else open
// polylines.
RayHit first_outline_hit(const std::vector<std::vector<Vec2>> &lines, bool closed, const Vec2 &p, const Vec2 &dir,
                         double eps);

}  // namespace hb
