// Internals of the cap's 2D block structure (sweep_cap_graph.cpp), shared with the steps that
// complete what the traced separatrices miss (sweep_cap_completion.cpp): where a point sits on
// the outline, the outline itself, a separatrix piece, and small 2D helpers.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "blocks/planar/arc_length.h"
#include "blocks/planar/sweep_cap_graph.h"

namespace hb {
namespace cap_detail {

inline double cross2(const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); }

inline double poly_length(const std::vector<Vec2> &p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

using ::hb::by_arc_length;  // blocks/arc_length.h

// Where a point sits on the outline: loop, and s = segment index + fraction along it.
struct OutlineSpot {
  int loop = -1;
  double s = 0;
};

// Whether q is inside the closed polygon (even-odd rule).
inline bool inside_polygon(const std::vector<Vec2> &poly, const Vec2 &q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > q.y()) != (poly[j].y() > q.y()) &&
        q.x() < poly[j].x() + (q.y() - poly[j].y()) * (poly[i].x() - poly[j].x()) / (poly[i].y() - poly[j].y()))
      in = !in;
  return in;
}

struct Outline {
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::vector<double>> arc;  // cumulative arc length at each node, size n+1
  Vec2 at(const OutlineSpot &o) const {
    const auto &l = loops[size_t(o.loop)];
    const size_t i = size_t(std::floor(o.s)) % l.size();
    const double t = o.s - std::floor(o.s);
    return (1 - t) * l[i] + t * l[(i + 1) % l.size()];
  }
  double arclength(const OutlineSpot &o) const {
    const auto &a = arc[size_t(o.loop)];
    const size_t i = size_t(std::floor(o.s));
    return a[i] + (o.s - double(i)) * (a[i + 1] - a[i]);
  }
  // Inside the loops (even-odd), or within tol of them.
  bool covers(const Vec2 &q, double tol) const {
    bool in = false;
    for (const auto &l : loops) in = in != inside_polygon(l, q);
    OutlineSpot unused;
    return in || nearest(q, unused) < tol;
  }
  double nearest(const Vec2 &q, OutlineSpot &o) const {
    double best = 1e300;
    for (size_t l = 0; l < loops.size(); ++l)
      for (size_t i = 0; i < loops[l].size(); ++i) {
        const Vec2 &a = loops[l][i], &b = loops[l][(i + 1) % loops[l].size()];
        const Vec2 ab = b - a;
        const double t = ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (a + t * ab - q).norm();
        if (d < best) {
          best = d;
          o.loop = int(l);
          o.s = std::min(double(i) + t, double(loops[l].size()) - 1e-12);
        }
      }
    return best;
  }
};

// A separatrix piece on the cap; an end is a vertex, or (vertex -1) a spot on the outline.
struct Run {
  std::vector<Vec2> poly;
  std::array<int, 2> vertex{{-1, -1}};
  std::array<OutlineSpot, 2> spot;
};

// Proper crossing of segments ab and cd (touching does not count).
inline bool segments_cross(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d) {
  const double eps = 1e-12 * ((b - a).squaredNorm() + (d - c).squaredNorm());
  const double o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a);
  const double o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
  return ((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps));
}


// Steps that complete the traced separatrices (sweep_cap_completion.cpp).

// A separatrix lost in tracing (two graph lines sharing one path on the cap): when a singular
// point has exactly one direction fewer than its valence and the widest gap between its
// directions is about two sectors, the missing one is restored as a straight segment: to
// another singular point missing one whose gap faces back (the separatrix joining two points,
// traced from neither; round the hole the two sit beside where the chord would cross it, never
// through it), else along the gap's bisector to the outline.
void restore_lost_separatrices(const std::vector<CapVertex> &vertices, const Outline &outline, double reconnect,
                               std::vector<Run> &runs);

// Concave corners of the outline (a re-entrant edge of the prism): three blocks meet there, so
// the two outline edges continue into the cap (the boundary surfaces continue into the volume,
// Section 4.3), straight, through the separatrices they cross, to the outline.
void continue_concave_corners(const Outline &outline, const std::vector<OutlineSpot> &sharp_spots, double length_scale,
                              std::vector<Run> &runs);

// Separatrices of the two families cross at right angles (a u-line of one singular point and
// a v-line of another, as in a motorcycle graph): each crossing of out.edges (all separatrices
// so far) becomes a vertex where four blocks meet, and both separatrices are split there.
// Empty string, or why not (two that cross at a shallow angle are one separatrix traced twice).
std::string split_crossings(CapGraph &out, double hex_size, int cap);

// The midpoint split of a cap graph whose faces do not all have 4 corners (Catmull-Clark on the
// block layout): each face with n >= 3 corners gets a centre and n spokes to its sides'
// midpoints, n quads. A side shared by two faces gets one spoke through it, from centre to
// centre (split_crossings makes the crossing a vertex). Spoke ends: an index into centres, or
// -1 on the outline (its spot found when the spokes are added).
struct MidpointSplit {
  std::vector<Vec2> centres;
  std::vector<Run> spokes;
};
// corners[f]: positions in faces[f].half_edges whose tail is a corner. Empty string, or why
// the split cannot be made (a face with fewer than 3 corners, a side not shared whole, a centre
// outside its face).
std::string plan_midpoint_split(const CapGraph &g, const std::vector<CapFace> &faces,
                                const std::vector<std::vector<size_t>> &corners, double hex_size, MidpointSplit &out);

// The O-grid of a cap with one outline loop and nothing on it (no corner, no separatrix, no
// hole; sweep_cap_ogrid.cpp): an inner quadrilateral (centres = its corners) and four spokes
// from them to the outline, as a split for the second pass. Empty string, or why not.
std::string plan_o_grid(const std::vector<Vec2> &loop, MidpointSplit &out);

}  // namespace cap_detail
}  // namespace hb
