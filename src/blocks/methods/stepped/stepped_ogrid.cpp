#include "blocks/methods/stepped/stepped_ogrid.h"

#include <algorithm>
#include <cmath>

#include "blocks/planar/outline_ray.h"
#include "blocks/planar/polyline_cut.h"
#include "blocks/planar/sweep_cap_cuts.h"
#include "blocks/planar/sweep_cap_internal.h"

namespace hb {

using namespace cap_detail;  // cross2, inside_polygon, kPi

namespace {

// The square's corners sit at this fraction of the innermost loop's inradius from its centre:
// the blocks around the square then turn by 45 degrees at its corners (scaled Jacobian 0.71,
// the O-grid's worst angle); their radial sides are half the inradius, the square's sides
// 0.71 of it, so neither the square nor the first ring is squeezed.
constexpr double kSquareFraction = 0.5;

struct Hit {
  double t = 0;    // along the ray
  int curve = 0;   // the round loops first (0 .. nr - 1), then the other curves (nr + i)
  Vec2 p;
  double pos = 0;  // on a round loop: segment index + fraction along it
};

// Crossings of the ray from p along unit dir (beyond tol) with curve id, polyline q (closed:
// its last point joins its first), appended to hits. Within tol of a segment's ends still
// counts: a ray aimed at an outline corner meets it there.
void add_ray_hits(const Vec2 &p, const Vec2 &dir, const std::vector<Vec2> &q, bool closed, double tol, int id,
                  std::vector<Hit> &hits) {
  for (const SegmentHit &h : ray_hits(q, closed, p, dir, tol, tol))
    hits.push_back({h.t, id, p + h.t * dir, double(h.seg) + std::clamp(h.u, 0.0, 1.0 - 1e-12)});
}

// Round loop cut at its hits into the arcs between consecutive ones (along the loop).
void cut_round_loop(const std::vector<Vec2> &loop, std::vector<Hit> hits, double tol,
                    std::vector<std::vector<Vec2>> &arcs) {
  std::sort(hits.begin(), hits.end(), [](const Hit &a, const Hit &b) { return a.pos < b.pos; });
  const size_t n = loop.size(), k = hits.size();
  for (size_t j = 0; j < k; ++j) {
    const Hit &a = hits[j], &b = hits[(j + 1) % k];
    const size_t ia = size_t(a.pos), ib = size_t(b.pos);
    const size_t steps = b.pos > a.pos ? ib - ia : ib + n - ia;
    std::vector<Vec2> arc{a.p};
    for (size_t m = 1; m <= steps; ++m) {
      const Vec2 &q = loop[(ia + m) % n];
      if ((q - arc.back()).norm() >= tol && (q - b.p).norm() >= tol) arc.push_back(q);
    }
    arc.push_back(b.p);
    arcs.push_back(std::move(arc));
  }
}

// The curve passing within tol of p cut there in two (nothing when p is one of its ends);
// returns the point the ray ends at: p, or the end it is at.
Vec2 cut_curve_at(std::vector<std::vector<Vec2>> &curves, const Vec2 &p, double tol) {
  for (size_t c = 0; c < curves.size(); ++c) {
    std::vector<Vec2> &q = curves[c];
    for (const Vec2 &end : {q.front(), q.back()})
      if ((end - p).norm() < tol) return end;
  }
  for (size_t c = 0; c < curves.size(); ++c) {
    std::vector<Vec2> &q = curves[c];
    for (size_t i = 0; i + 1 < q.size(); ++i) {
      const Vec2 ab = q[i + 1] - q[i];
      const double u = ab.squaredNorm() > 0 ? std::clamp((p - q[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      if ((q[i] + u * ab - p).norm() >= tol) continue;
      PolylineCut cut = cut_polyline(q, i, p, tol);
      q = std::move(cut.head);
      curves.push_back(std::move(cut.tail));
      return p;
    }
  }
  return p;
}

// Whether the ray from c to an outline corner t meets every outline side at t at 30 degrees
// or more (the regions it bounds keep a scaled Jacobian of 0.5 there): a ray along a long side
// of a plate to its far corner does not.
bool meets_corner_steeply(const Vec2 &c, const Vec2 &t, const std::vector<std::vector<Vec2>> &curves, double tol) {
  const Vec2 back = (c - t).normalized();
  for (const auto &q : curves) {
    Vec2 side;
    if ((q.front() - t).norm() < tol) side = q[1] - q.front();
    else if ((q.back() - t).norm() < tol) side = q[q.size() - 2] - q.back();
    else continue;
    if (side.normalized().dot(back) > std::cos(kPi / 6)) return false;
  }
  return true;
}

// The O-grid's square around c (its corners kSquareFraction * radius out) and its rays' unit
// directions: at 45 degrees to the frame's axes (a square outline centred on the round ones
// is met at its corners), or, when each of those has an outline corner (a target) within 45
// degrees that it meets steeply enough, to the nearest in angle: then a rectangle around an
// off-centre circle is cut at its corners too, into 4-cornered regions, where rays to its
// sides would leave 5-cornered ones to split.
void square_rays(const Vec2 &c, double radius, const std::vector<Vec2> &targets,
                 const std::vector<std::vector<Vec2>> &curves, double tol, std::vector<Vec2> &start,
                 std::vector<Vec2> &dirs) {
  dirs.resize(4);
  for (int k = 0; k < 4; ++k) dirs[size_t(k)] = Vec2(std::cos(0.25 * kPi + 0.5 * kPi * k), std::sin(0.25 * kPi + 0.5 * kPi * k));
  std::vector<Vec2> aimed(4);
  std::vector<int> pick(4, -1);
  for (int k = 0; k < 4; ++k) {
    double best = std::cos(0.25 * kPi);
    for (size_t t = 0; t < targets.size(); ++t) {
      const Vec2 d = targets[t] - c;
      if (!(d.norm() > tol)) continue;
      const double cosine = d.normalized().dot(dirs[size_t(k)]);
      if (cosine > best && meets_corner_steeply(c, targets[t], curves, tol)) {
        best = cosine;
        pick[size_t(k)] = int(t);
        aimed[size_t(k)] = d.normalized();
      }
    }
  }
  bool all = true;
  for (int k = 0; k < 4; ++k) all = all && pick[size_t(k)] >= 0 && pick[size_t(k)] != pick[size_t((k + 1) % 4)];
  if (all) dirs = aimed;
  start.clear();
  for (const Vec2 &d : dirs) start.push_back(c + kSquareFraction * radius * d);
}

// One loop for a round outline that several slabs share (every node of one on the other).
std::vector<std::vector<Vec2>> distinct_round_loops(const std::vector<std::vector<Vec2>> &loops, double side_tol) {
  std::vector<std::vector<Vec2>> round;
  for (const auto &l : loops) {
    bool dup = false;
    for (const auto &u : round) {
      bool on = true;
      for (const Vec2 &q : l) on = on && distance_to_loops({u}, q) < side_tol;
      dup = dup || on;
    }
    if (!dup) round.push_back(l);
  }
  return round;
}

// Round loops meet neither the cornered outlines' curves nor each other; else why not.
std::string round_loops_apart(const std::vector<std::vector<Vec2>> &round, const std::vector<std::vector<Vec2>> &curves,
                              double side_tol) {
  for (const auto &curve : curves)
    for (size_t i = 0; i < curve.size(); ++i) {
      if (distance_to_loops(round, curve[i]) < side_tol) return "a cornered outline touches a round one";
      for (const auto &l : round)
        for (size_t j = 0; i + 1 < curve.size() && j < l.size(); ++j)
          if (segments_cross(curve[i], curve[i + 1], l[j], l[(j + 1) % l.size()])) return "a cornered outline crosses a round one";
    }
  for (size_t a = 0; a < round.size(); ++a)
    for (size_t b = 0; b < round.size(); ++b)
      if (a != b && distance_to_loops({round[b]}, round[a].front()) < side_tol) return "two round outlines touch";
  return "";
}

}  // namespace

std::string add_round_ogrid(const std::vector<std::vector<Vec2>> &loops,
                            const std::vector<std::vector<std::vector<Vec2>>> &sections,
                            const std::vector<Vec2> &targets, double tol, double side_tol,
                            std::vector<std::vector<Vec2>> &curves) {
  const std::vector<std::vector<Vec2>> round = distinct_round_loops(loops, side_tol);
  const int nr = int(round.size());
  if (nr == 0) return "";
  const std::string apart = round_loops_apart(round, curves, side_tol);
  if (!apart.empty()) return apart;
  auto in_domain = [&](const Vec2 &q) {
    for (const auto &section : sections) {
      bool inside = false;
      for (const auto &l : section) inside = inside != inside_polygon(l, q);
      if (inside) return true;
    }
    return false;
  };

  // Nests, smallest loop first: the loops around its centroid not in a nest yet (two holes in
  // a plate are two nests; the plate's round outline, around both, joins the first). A nest's
  // rays pass its own loops and end on the first other curve: another nest's loop (cut there
  // too), an earlier nest's ray, a cornered outline, or where they leave the domain.
  std::vector<size_t> order(round.size());
  for (size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return std::abs(loop_signed_area(round[x])) < std::abs(loop_signed_area(round[y]));
  });
  std::vector<int> nest(round.size(), -1);
  std::vector<std::vector<Hit>> loop_hits(round.size());
  int num_nests = 0;
  for (size_t inner : order) {
    if (nest[inner] >= 0) continue;
    const int id = num_nests++;
    const std::vector<Vec2> &in = round[inner];
    Vec2 c = Vec2::Zero();
    double area = 0;
    for (size_t i = 0; i < in.size(); ++i) {
      const Vec2 &a = in[i], &b = in[(i + 1) % in.size()];
      area += 0.5 * cross2(a, b);
      c += cross2(a, b) * (a + b) / 6.0;
    }
    c /= area;
    for (size_t r = 0; r < round.size(); ++r)
      if (nest[r] < 0 && inside_polygon(round[r], c)) nest[r] = id;
    // A cornered outline inside the innermost round one (a square boss on a round flange)
    // takes the square's place: the rays leave its corners, away from their mean.
    std::vector<Vec2> inner_corners;
    for (const auto &curve : curves) {
      if (!inside_polygon(in, curve.front())) continue;
      for (const Vec2 &q : {curve.front(), curve.back()}) {
        bool known = false;
        for (const Vec2 &k : inner_corners) known = known || (k - q).norm() < tol;
        if (!known) inner_corners.push_back(q);
      }
    }
    std::vector<Vec2> start, dirs;
    if (inner_corners.empty()) {
      square_rays(c, distance_to_loops({in}, c), targets, curves, tol, start, dirs);
    } else {
      Vec2 mean = Vec2::Zero();
      for (const Vec2 &q : inner_corners) mean += q / double(inner_corners.size());
      start = inner_corners;
      for (const Vec2 &q : start) {
        if (!((q - mean).norm() > tol)) return "a cornered outline inside a round one with its corners at one point";
        dirs.push_back((q - mean).normalized());
      }
    }
    std::vector<std::vector<Vec2>> pieces;
    std::vector<size_t> ends_on_curve;  // pieces whose far end is on a curve
    for (size_t k = 0; k < start.size(); ++k) {
      const Vec2 dir = dirs[k];
      std::vector<Hit> hits;
      for (int r = 0; r < nr; ++r) add_ray_hits(start[k], dir, round[size_t(r)], true, tol, r, hits);
      for (size_t i = 0; i < curves.size(); ++i) add_ray_hits(start[k], dir, curves[i], false, tol, nr + int(i), hits);
      std::sort(hits.begin(), hits.end(), [](const Hit &x, const Hit &y) { return x.t < y.t; });
      Vec2 from = start[k];
      std::vector<int> crossed(round.size(), 0);
      bool ended = false;
      for (size_t j = 0; j < hits.size() && !ended; ++j) {
        const Hit &h = hits[j];
        // A ray through a polyline's node meets both segments there: one crossing.
        if (j > 0 && hits[j - 1].curve == h.curve && (hits[j - 1].p - h.p).norm() < tol) continue;
        pieces.push_back({from, h.p});
        if (h.curve >= nr) {
          ends_on_curve.push_back(pieces.size() - 1);
          ended = true;
          break;
        }
        if (++crossed[size_t(h.curve)] > 1) return "a round outline that a ray from the O-grid's centre crosses twice";
        loop_hits[size_t(h.curve)].push_back(h);
        from = h.p;
        ended = nest[size_t(h.curve)] != id || !in_domain(h.p + 2 * tol * dir);
      }
      if (!ended) return "a ray of the O-grid ends inside the domain";
    }
    for (size_t p : ends_on_curve) pieces[p].back() = cut_curve_at(curves, pieces[p].back(), tol);
    if (inner_corners.empty())
      for (size_t k = 0; k < 4; ++k) curves.push_back({start[k], start[(k + 1) % 4]});
    for (auto &p : pieces) curves.push_back(std::move(p));
  }
  for (size_t r = 0; r < round.size(); ++r)
    if (loop_hits[r].size() < 2) return "a round outline that fewer than two rays of the O-grid reach";
  for (size_t r = 0; r < round.size(); ++r) cut_round_loop(round[r], loop_hits[r], tol, curves);
  return "";
}

}  // namespace hb
