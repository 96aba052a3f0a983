// Interval counts from the boundary's curvature (the counterpart of Gmsh's
// MeshSizeFromCurvature), for every block edge that lies on the boundary: besides its length
// over the hex size, a block edge gets at least as many intervals as it needs to turn by no
// more than max_turn_per_interval(Params::intervals_per_turn) per interval.
//
// Why an angle, and this one: a hex's boundary quad is a chord of the surface. Across a chord
// of a surface of radius R that turns by theta, the surface stands off by R theta^2 / 8 at the
// middle and by R theta^2 / 12 on average, so the volume lost to one curved direction is
// A R theta^2 / 12 (A the curved area): relative to the volume V, (A R / V) theta^2 / 12 per
// curved direction, whatever the hex size. A ball (A R / V = 3, curved both ways) loses
// theta^2 / 2, a cylinder's side theta^2 / 6. The issue asks for a hex volume within 1% of the
// tets': on the ball that is theta < 0.14. Half a degree of margin below it, 48 intervals per
// full turn (7.5 degrees), leaves the ball at 0.86% in the worst case and a cylinder at 0.29%:
// that is the default of HB_PARAM_INTERVALS_PER_TURN. A user who wants coarse hexes on a
// curved part sets fewer (the loss grows as theta^2) or 0: no bound, the hex size alone decides.
// The hex size still bounds the intervals of flat and gently curved edges; the bound only adds
// intervals where the boundary turns faster than the bound per hex size.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "blocks/planar/arc_length.h"
#include "core/clamped_count.h"
#include "core/params.h"

namespace hb {

// The turn one interval may take, in radians: a full turn over Params::intervals_per_turn;
// 0 when that is 0 (no bound).
inline double max_turn_per_interval(const Params &params) {
  return params.intervals_per_turn > 0 ? 2.0 * 3.14159265358979323846 / params.intervals_per_turn : 0.0;
}

// Total turning of a polyline (2D or 3D), estimated from its resampling by arc length into
// chords of about the hex size (at least 4): with N chords the sum of the N - 1 angles between
// consecutive ones is (N - 1) / N of the turning of a circular arc (each end chord's half turn
// is lost), so the sum is scaled by N / (N - 1). At that resolution the wiggles of a traced
// line, or of a line projected onto the faceted surface, do not count as curvature: on the
// sphere at h = 0.1, chords of a quarter of the hex size see 1.3 to 1.6 times the turning of
// a face's middle line, chords of the hex size within 10% of it.
template <class P>
double polyline_turning(const std::vector<P> &p, double hex_size) {
  if (p.size() < 3) return 0.0;
  double length = 0;
  for (size_t i = 1; i < p.size(); ++i) length += (p[i] - p[i - 1]).norm();
  if (!(length > 0) || !(hex_size > 0)) return 0.0;
  const int chords = clamped_count(std::ceil(length / hex_size), 4, 4096);
  const std::vector<P> q = by_arc_length(p, chords);
  double turning = 0;
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    const P a = q[i] - q[i - 1], b = q[i + 1] - q[i];
    const double la = a.norm(), lb = b.norm();
    if (la > 0 && lb > 0) turning += std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
  }
  return turning * chords / (chords - 1.0);
}

// The fewest intervals that keep the polyline's turning per interval within max_turn (radians,
// max_turn_per_interval); 1 when max_turn is 0 (no bound: the caller's hex size count decides).
template <class P>
int curvature_intervals(const std::vector<P> &p, double hex_size, double max_turn) {
  if (!(max_turn > 0)) return 1;
  return std::max(1, int(std::ceil(polyline_turning(p, hex_size) / max_turn - 1e-9)));
}

}  // namespace hb
