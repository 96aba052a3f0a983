#include "blocks/planar/sweep_cap_cuts.h"

#include <cmath>

#include "blocks/planar/outline_ray.h"
#include "blocks/planar/sweep_cap_internal.h"
#include "core/disjoint_sets.h"

namespace hb {

using cap_detail::cross2;

double loop_signed_area(const std::vector<Vec2> &loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) a += cross2(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * a;
}

std::string cut_isolated_holes(const std::vector<std::vector<Vec2>> &loops, const std::vector<char> &linked_in,
                               const std::vector<std::vector<Vec2>> &obstacles, std::vector<CapCut> &cuts) {
  const size_t nl = loops.size();
  // Components of loops joined by cuts; the outer loop's component is the linked one.
  DisjointSets<size_t> joined(nl);
  auto find = [&](size_t x) { return joined.find(x); };
  std::vector<char> linked = linked_in;
  auto is_linked = [&](size_t l) {
    for (size_t k = 0; k < nl; ++k)
      if (linked[k] && find(k) == find(l)) return true;
    return false;
  };
  for (size_t l = 0; l < nl; ++l) {
    const auto &p = loops[l];
    const size_t n = p.size();
    if (is_linked(l) || n < 3 || loop_signed_area(p) >= 0) continue;  // linked, or the outer loop
    // The cuts sit a quarter of the perimeter apart, the first at the sharpest turn (a hole
    // with corners is cut at a corner), each along the loop's normal there (interpolated
    // between the nodes' normals) into the cap, which lies on the left.
    size_t start = 0;
    double sharpest = -1;
    std::vector<Vec2> normal(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = p[i] - p[(i + n - 1) % n], b = p[(i + 1) % n] - p[i];
      const double turn = std::abs(std::atan2(cross2(a, b), a.dot(b)));
      if (turn > sharpest + 1e-12) {
        sharpest = turn;
        start = i;
      }
      const Vec2 tangent = (p[(i + 1) % n] - p[(i + n - 1) % n]).normalized();
      normal[i] = Vec2(-tangent.y(), tangent.x());
    }
    std::vector<double> arc(n + 1, 0.0);  // from the start node
    for (size_t k = 0; k < n; ++k) arc[k + 1] = arc[k] + (p[(start + k + 1) % n] - p[(start + k) % n]).norm();
    const double perimeter = arc[n];
    int made = 0;
    for (int c = 0; c < 4; ++c) {
      const double target = perimeter * c / 4.0;
      size_t k = 0;
      while (k + 1 < n && arc[k + 1] <= target) ++k;
      const double f = arc[k + 1] > arc[k] ? (target - arc[k]) / (arc[k + 1] - arc[k]) : 0.0;
      const size_t i0 = (start + k) % n, i1 = (start + k + 1) % n;
      const Vec2 from = (1 - f) * p[i0] + f * p[i1];
      const Vec2 dir = ((1 - f) * normal[i0] + f * normal[i1]).normalized();
      const double min_t = 1e-9 * perimeter;  // not the segments the cut starts on
      struct {
        double t;
        int loop;  // -1 with t finite: an obstacle
      } hit{1e300, -1};
      const RayHit on_loop = first_outline_hit(loops, true, from, dir, min_t);
      const RayHit on_obstacle = first_outline_hit(obstacles, false, from, dir, min_t);
      if (on_loop.found()) hit = {on_loop.t, int(on_loop.line)};
      if (on_obstacle.t < hit.t) hit = {on_obstacle.t, -1};
      const std::string at = "(" + std::to_string(from.x()) + ", " + std::to_string(from.y()) + ")";
      if (hit.t > 1e299) return "a cut from the hole at " + at + " leaves the cap";
      if (hit.loop < 0) return "a cut from the hole at " + at + " meets a separatrix";
      if (size_t(hit.loop) == l) continue;  // back onto its own hole (a concave hole): no link
      CapCut cut;
      for (int s = 0; s <= 8; ++s) cut.poly.push_back(from + (hit.t * s / 8.0) * dir);
      // Two holes cut towards each other would give two overlapping cuts: only one of them.
      bool overlaps = false;
      for (const CapCut &o : cuts)
        overlaps = overlaps || ((o.poly.front() - cut.poly.back()).norm() < 0.25 * hit.t &&
                                (o.poly.back() - cut.poly.front()).norm() < 0.25 * hit.t);
      if (overlaps) {
        ++made;  // that cut ends here: it counts for this hole too
        continue;
      }
      cuts.push_back(std::move(cut));
      joined.unite(l, size_t(hit.loop));
      ++made;
    }
    if (made < 2)
      return "the hole at (" + std::to_string(p[0].x()) + ", " + std::to_string(p[0].y()) +
             ") has no separatrix and fewer than two cuts reach another outline loop";
  }
  for (size_t l = 0; l < nl; ++l)
    if (!is_linked(l)) return "an outline loop is linked to the rest of the cap by no separatrix and no cut";
  return "";
}

}  // namespace hb
