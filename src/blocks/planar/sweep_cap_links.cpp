#include "blocks/planar/sweep_cap_links.h"

#include <algorithm>
#include <cmath>

#include "blocks/planar/outline_ray.h"
#include "blocks/planar/sweep_cap_internal.h"
#include "core/disjoint_sets.h"

namespace hb {

namespace {

struct Link {
  size_t from, to;  // loops
  Vec2 p, q;        // on loop `from`, on loop `to`
  double length;
};

// The closest pair of points between two closed loops (node to segment, both ways).
Link closest_points(const std::vector<Vec2> &a, const std::vector<Vec2> &b, size_t ia, size_t ib) {
  Link best{ia, ib, a[0], b[0], 1e300};
  auto scan = [&](const std::vector<Vec2> &nodes, const std::vector<Vec2> &segs, bool swapped) {
    for (const Vec2 &v : nodes)
      for (size_t i = 0; i < segs.size(); ++i) {
        const Vec2 &s0 = segs[i], &s1 = segs[(i + 1) % segs.size()];
        const Vec2 e = s1 - s0;
        const double t = e.squaredNorm() > 0 ? std::clamp((v - s0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        const Vec2 w = s0 + t * e;
        const double d = (w - v).norm();
        if (d < best.length) best = swapped ? Link{ia, ib, w, v, d} : Link{ia, ib, v, w, d};
      }
  };
  scan(a, b, false);
  scan(b, a, true);
  return best;
}

// Arc length along closed loop p (from its node 0) of the point q on it, and the loop's
// length.
double arc_position(const std::vector<Vec2> &p, const Vec2 &q, double &perimeter) {
  double best = 1e300, at = 0, s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % p.size()];
    const Vec2 e = b - a;
    const double t = e.squaredNorm() > 0 ? std::clamp((q - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (a + t * e - q).norm();
    if (d < best) {
      best = d;
      at = s + t * e.norm();
    }
    s += e.norm();
  }
  perimeter = s;
  return at;
}

// The point at arc length s along closed loop p, and the unit normal into the cap there (on the
// loop's left), interpolated between the nodes' normals (a polygon's own segment normals jump
// by 40 degrees on a 9-gon).
Vec2 point_at(const std::vector<Vec2> &p, double s, Vec2 &normal) {
  const size_t n = p.size();
  auto node_normal = [&](size_t i) {
    const Vec2 t = (p[(i + 1) % n] - p[(i + n - 1) % n]).normalized();
    return Vec2(-t.y(), t.x());
  };
  for (size_t i = 0;; ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % n];
    const double l = (b - a).norm();
    if (s <= l || i + 1 == n) {
      const double f = l > 0 ? std::clamp(s / l, 0.0, 1.0) : 0.0;
      normal = ((1 - f) * node_normal(i) + f * node_normal((i + 1) % n)).normalized();
      return a + f * (b - a);
    }
    s -= l;
  }
}

}  // namespace

void link_isolated_holes(const std::vector<std::vector<Vec2>> &loops, std::vector<char> &linked,
                         const std::vector<std::vector<Vec2>> &obstacles, std::vector<CapCut> &cuts) {
  const size_t nl = loops.size();
  std::vector<char> isolated(nl, 0);
  size_t count = 0;
  for (size_t l = 0; l < nl; ++l) {
    isolated[l] = !linked[l] && loops[l].size() >= 3 && loop_signed_area(loops[l]) < 0;
    count += isolated[l] ? 1 : 0;
  }
  if (count < 2) return;  // one hole: its four cuts are the ring's O-grid (cut_isolated_holes)

  // Candidates: each isolated hole to every other loop (each pair of isolated holes once), along
  // the shortest segment between them, where that segment runs inside the cap to the other
  // loop (no third loop in between) and crosses no separatrix.
  std::vector<Link> candidates;
  for (size_t i = 0; i < nl; ++i) {
    if (!isolated[i]) continue;
    for (size_t j = 0; j < nl; ++j) {
      if (j == i || (isolated[j] && j < i) || loops[j].size() < 2) continue;
      const Link k = closest_points(loops[i], loops[j], i, j);
      if (!(k.length > 0)) continue;
      const Vec2 dir = (k.q - k.p) / k.length;
      const double eps = 1e-6 * k.length;
      const RayHit on_loop = first_outline_hit(loops, true, k.p, dir, eps);
      if (!on_loop.found() || on_loop.line != j || on_loop.t < k.length - 1e3 * eps) continue;
      if (first_outline_hit(obstacles, false, k.p, dir, eps).t < k.length) continue;
      candidates.push_back(k);
    }
  }
  // Shortest first; a link crossing a shorter one is left out (the shorter wall is cut).
  std::sort(candidates.begin(), candidates.end(), [](const Link &x, const Link &y) { return x.length < y.length; });
  DisjointSets<size_t> joined_by(nl);
  auto find = [&](size_t x) { return joined_by.find(x); };
  std::vector<Link> kept;
  for (const Link &k : candidates) {
    bool crosses = false;
    for (const Link &o : kept) crosses = crosses || cap_detail::segments_cross(k.p, k.q, o.p, o.q);
    if (!crosses) kept.push_back(k);
  }
  // A hole with one link would be a slit, the face on both of its sides: such holes lose their
  // link and are left to the four cuts (and so may their neighbours, in turn).
  for (bool changed = true; changed;) {
    std::vector<int> degree(nl, 0);
    for (const Link &k : kept) ++degree[k.from], ++degree[k.to];
    const auto slit = [&](const Link &k) {
      return (isolated[k.from] && degree[k.from] < 2) || (isolated[k.to] && degree[k.to] < 2);
    };
    const size_t before = kept.size();
    kept.erase(std::remove_if(kept.begin(), kept.end(), slit), kept.end());
    changed = kept.size() != before;
  }
  for (const Link &k : kept) {
    CapCut cut;
    for (int s = 0; s <= 8; ++s) cut.poly.push_back(k.p + (s / 8.0) * (k.q - k.p));
    cuts.push_back(std::move(cut));
    joined_by.unite(k.from, k.to);
  }
  // A hole's side between two links that turns by more than a ring's quarter (three links
  // leave two 150-degree arcs on a round hole) would be one block side, met by the midpoint
  // split's spoke far off its normal: it is cut along its normal, evenly, into arcs of at most
  // a quarter of the hole, to the first loop the cut reaches past no link.
  std::vector<std::vector<Vec2>> walls = obstacles;
  for (const Link &k : kept) walls.push_back({k.p, k.q});
  std::vector<CapCut> quarter_cuts;
  for (size_t i = 0; i < nl; ++i) {
    if (!isolated[i]) continue;
    double perimeter = 0;
    std::vector<double> ends;
    for (const Link &k : kept)
      if (k.from == i || k.to == i) ends.push_back(arc_position(loops[i], k.from == i ? k.p : k.q, perimeter));
    if (ends.size() < 2) continue;
    std::sort(ends.begin(), ends.end());
    for (size_t e = 0; e < ends.size(); ++e) {
      const double a = ends[e], arc = (e + 1 < ends.size() ? ends[e + 1] : ends[0] + perimeter) - a;
      const int pieces = int(std::ceil(arc / (0.25 * perimeter) - 1e-6));
      for (int c = 1; c < pieces; ++c) {
        Vec2 normal;
        const Vec2 from = point_at(loops[i], std::fmod(a + arc * c / pieces, perimeter), normal);
        const double eps = 1e-9 * perimeter;
        const RayHit on_loop = first_outline_hit(loops, true, from, normal, eps);
        if (!on_loop.found() || on_loop.line == i || first_outline_hit(walls, false, from, normal, eps).t < on_loop.t)
          continue;
        CapCut cut;
        for (int s = 0; s <= 8; ++s) cut.poly.push_back(from + (on_loop.t * s / 8.0) * normal);
        quarter_cuts.push_back(std::move(cut));
      }
    }
  }
  std::vector<char> joined(nl, 0);
  for (size_t l = 0; l < nl; ++l)
    if (linked[l]) joined[find(l)] = 1;
  for (size_t l = 0; l < nl; ++l) linked[l] = linked[l] || joined[find(l)];
  for (CapCut &c : quarter_cuts) cuts.push_back(std::move(c));
}

}  // namespace hb
