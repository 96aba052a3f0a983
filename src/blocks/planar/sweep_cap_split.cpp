// The midpoint split of a cap's 2D block layout: the fallback for sections whose layout has
// blocks with 3, 5, 6... corners (a triangle with a hole cut to its sides, a hexagon). Each
// such block becomes as many quads as it has corners around a centre (a singular vertex of
// valence n in the sweep: valence 3 in a triangle, as the field itself would put it), and
// every other block 4 quads, so that the sides shared by two blocks are split alike.
#include <algorithm>
#include <map>
#include <string>

#include "blocks/planar/sweep_cap_internal.h"

namespace hb {
namespace cap_detail {

namespace {

// The point at about half the arc length of polyline p, and the unit tangent there. It is
// kept off the polyline's own vertices (within the middle 80% of its segment): a spoke crossing
// the side exactly at a vertex would only touch its two segments, no proper crossing.
Vec2 midpoint(const std::vector<Vec2> &p, Vec2 *tangent = nullptr) {
  const double half = 0.5 * poly_length(p);
  double s = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    const double l = (p[i] - p[i - 1]).norm();
    if (s + l >= half && l > 0) {
      if (tangent) *tangent = (p[i] - p[i - 1]) / l;
      return p[i - 1] + std::clamp((half - s) / l, 0.1, 0.9) * (p[i] - p[i - 1]);
    }
    s += l;
  }
  if (tangent) *tangent = (p.back() - p.front()).normalized();
  return p.back();
}

struct Side {
  size_t face;
  std::vector<Vec2> poly;
  bool outline;
};

}  // namespace

std::string plan_midpoint_split(const CapGraph &g, const std::vector<CapFace> &faces,
                                const std::vector<std::vector<size_t>> &corners, double hex_size, MidpointSplit &out) {
  out = MidpointSplit();
  // Sides by the edges they are made of: a side shared by two faces has the same edges in both.
  std::map<std::vector<int>, std::vector<Side>> sides;
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto &he = faces[f].half_edges;
    const auto &c = corners[f];
    const size_t n = c.size(), k = he.size();
    if (n < 3) return "2D block " + std::to_string(f) + " has " + std::to_string(n) + " corners";
    std::vector<Vec2> boundary, mids;
    std::vector<std::vector<int>> keys;
    for (size_t i = 0; i < n; ++i) {
      Side s{f, {}, true};
      std::vector<int> key;
      for (size_t j = c[i]; j != c[(i + 1) % n]; j = (j + 1) % k) {
        const int h = he[j];
        key.push_back(h / 2);
        s.outline = s.outline && g.edges[size_t(h / 2)].outline;
        const std::vector<Vec2> p = half_poly(g, h);
        s.poly.insert(s.poly.end(), s.poly.empty() ? p.begin() : p.begin() + 1, p.end());
      }
      boundary.insert(boundary.end(), s.poly.begin(), s.poly.end() - 1);
      mids.push_back(midpoint(s.poly));
      std::sort(key.begin(), key.end());
      keys.push_back(key);
      sides[key].push_back(std::move(s));
    }
    Vec2 centre = Vec2::Zero();
    for (const Vec2 &m : mids) centre += m / double(n);
    if (!inside_polygon(boundary, centre))
      return "the centre of 2D block " + std::to_string(f) + " falls outside it (a non-convex block)";
    out.centres.push_back(centre);
  }
  // Spokes: centre to an outline side's midpoint, or centre to centre through a shared side's
  // midpoint, straddling it by a short segment across the side (a proper crossing, at right
  // angles whatever the centres' places).
  for (const auto &kv : sides) {
    const std::vector<Side> &s = kv.second;
    Vec2 t;
    const Vec2 m = midpoint(s[0].poly, &t);
    Run r;
    if (s.size() == 1 && s[0].outline) {
      r.poly = {out.centres[s[0].face], m};
      r.vertex = {{int(s[0].face), -1}};
    } else if (s.size() == 2) {
      const Vec2 a = out.centres[s[0].face], b = out.centres[s[1].face];
      Vec2 normal(-t.y(), t.x());
      if (normal.dot(b - a) < 0) normal = -normal;
      const double d = std::min({0.05 * hex_size, 0.2 * (a - m).norm(), 0.2 * (b - m).norm()});
      r.poly = {a, m - d * normal, m + d * normal, b};
      r.vertex = {{int(s[0].face), int(s[1].face)}};
    } else {
      return "a side of 2D block " + std::to_string(s[0].face) + " is not shared whole with one other block";
    }
    out.spokes.push_back(std::move(r));
  }
  return "";
}

}  // namespace cap_detail
}  // namespace hb
