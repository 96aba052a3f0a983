#include "blocks/methods/stepped/stepped_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "blocks/planar/outline_ray.h"
#include "blocks/planar/polyline_cut.h"
#include "blocks/methods/stepped/stepped_ogrid.h"
#include "blocks/planar/sweep_cap_internal.h"
#include "core/disjoint_sets.h"

namespace hb {

using namespace cap_detail;  // cross2, poly_length, segments_cross, Outline, kPi

namespace {

// A section outline turns at a corner by more than the cap graph's kink angle (60 degrees: a
// polygon through a smooth curve turns by less), or by more than 10 degrees where it crosses
// a feature curve of the mesh (a prism edge of an obtuse corner).
constexpr double kKinkDeg = 60.0, kFeatureTurnDeg = 10.0;
// A region's side passes a vertex when it turns there by less than this: no corner.
constexpr double kFlatDeg = 30.0;

double cos_deg(double deg) { return std::cos(deg * kPi / 180.0); }

// Nearest point of polyline p to q: segment index and its distance.
double nearest_on(const std::vector<Vec2> &p, const Vec2 &q, size_t &seg) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 ab = p[i + 1] - p[i];
    const double t = ab.squaredNorm() > 0 ? std::clamp((q - p[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (p[i] + t * ab - q).norm();
    if (d < best) {
      best = d;
      seg = i;
    }
  }
  return best;
}

// The point at arc length s along p (clamped).
Vec2 point_at(const std::vector<Vec2> &p, double s) {
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const double l = (p[i + 1] - p[i]).norm();
    if (s <= l && l > 0) return p[i] + (s / l) * (p[i + 1] - p[i]);
    s -= l;
  }
  return p.back();
}

// p cut at half its arc length into its two halves.
void split_half(const std::vector<Vec2> &p, std::vector<Vec2> &a, std::vector<Vec2> &b) {
  double s = 0.5 * poly_length(p);
  a = {p.front()};
  size_t i = 0;
  for (; i + 1 < p.size(); ++i) {
    const double l = (p[i + 1] - p[i]).norm();
    if (s < l) break;
    s -= l;
    a.push_back(p[i + 1]);
  }
  if (i + 1 >= p.size()) i = p.size() - 2;
  const double l = (p[i + 1] - p[i]).norm();
  const Vec2 m = l > 0 ? Vec2(p[i] + std::min(1.0, s / l) * (p[i + 1] - p[i])) : p[i];
  if ((m - a.back()).norm() > 0) a.push_back(m);
  b = {m};
  for (size_t j = i + 1; j < p.size(); ++j)
    if ((p[j] - b.back()).norm() > 0) b.push_back(p[j]);
  if (b.size() < 2) b.push_back(p.back());
  if (a.size() < 2) a.push_back(m);
}

// A loop cut at its corners into curves (corner to corner); its corners appended to corners.
// A loop without corners is appended to round (stepped_ogrid.h).
std::string loop_curves(const std::vector<Vec2> &p, const std::vector<char> &feature,
                        std::vector<std::vector<Vec2>> &curves, std::vector<Vec2> &corners,
                        std::vector<std::vector<Vec2>> &round) {
  const size_t n = p.size();
  std::vector<size_t> c;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = (p[i] - p[(i + n - 1) % n]).normalized(), b = (p[(i + 1) % n] - p[i]).normalized();
    const double cosine = a.dot(b);
    if (cosine < cos_deg(kKinkDeg) || (feature[i] && cosine < cos_deg(kFeatureTurnDeg))) c.push_back(i);
  }
  if (c.empty()) {
    round.push_back(p);
    return "";
  }
  if (c.size() < 2) return "a section outline loop has 1 corner";
  for (size_t k = 0; k < c.size(); ++k) {
    std::vector<Vec2> curve;
    const size_t end = c[(k + 1) % c.size()];
    for (size_t i = c[k];; i = (i + 1) % n) {
      curve.push_back(p[i]);
      if (i == end && curve.size() > 1) break;
    }
    curves.push_back(std::move(curve));
    corners.push_back(p[c[k]]);
  }
  return "";
}

// The segment from p along unit direction dir to the nearest curve it meets (beyond tol),
// added to curves, the curve met cut there. False when it meets none.
bool continue_concave_corner(const Vec2 &p, const Vec2 &dir, double tol, std::vector<std::vector<Vec2>> &curves) {
  const RayHit first = first_outline_hit(curves, false, p, dir, tol);
  if (!first.found()) return false;
  const double best = first.t;
  const size_t best_curve = first.line, best_seg = first.seg;
  const Vec2 hit = p + best * dir;
  std::vector<Vec2> &c = curves[best_curve];
  Vec2 end = hit;
  if ((hit - c.front()).norm() < tol) {
    end = c.front();
  } else if ((hit - c.back()).norm() < tol) {
    end = c.back();
  } else {
    PolylineCut cut = cut_polyline(c, best_seg, hit, tol);
    c = std::move(cut.head);
    curves.push_back(std::move(cut.tail));
  }
  curves.push_back({p, end});
  return true;
}

bool inside(const std::vector<std::vector<Vec2>> &loops, const Vec2 &q) {
  Outline o;
  o.loops = loops;
  return o.covers(q, 0.0);
}

// 1.-3.: every slab's outline cut at its corners, imprinted at the others' corners, each piece
// the slabs share kept once, and the round loops' O-grid (unique: the curves; all_corners: the
// outlines' corners). Empty string on success.
std::string overlay_curves(const SteppedExtrusion &ex, double tol, double side_tol, SteppedLayout &out,
                           std::vector<std::vector<Vec2>> &unique, std::vector<Vec2> &all_corners) {
  const size_t slabs = ex.sections.size();
  // 1. Every slab's outline cut at its corners.
  std::vector<std::vector<Vec2>> curves, round_loops;
  out.slab_corners.resize(slabs);
  for (size_t s = 0; s < slabs; ++s)
    for (size_t l = 0; l < ex.sections[s].size(); ++l) {
      const std::string r = loop_curves(ex.sections[s][l], ex.on_feature[s][l], curves, out.slab_corners[s], round_loops);
      if (!r.empty()) return "slab " + std::to_string(s) + ": " + r;
    }
  for (const auto &c : out.slab_corners) all_corners.insert(all_corners.end(), c.begin(), c.end());

  // 2. Imprint: a curve passing another outline's corner is cut there (a T-junction).
  for (size_t i = 0; i < curves.size(); ++i)
    for (const Vec2 &p : all_corners) {
      auto &c = curves[i];
      if ((p - c.front()).norm() < tol || (p - c.back()).norm() < tol) continue;
      size_t seg = 0;
      if (nearest_on(c, p, seg) > side_tol) continue;
      PolylineCut cut = cut_polyline(c, seg, p, tol);
      if ((cut.tail.back() - p).norm() < tol) return "an outline corner sits at a curve's end and inside it";
      c = std::move(cut.head);
      curves.push_back(std::move(cut.tail));
    }
  // 3. One curve for the outline pieces several slabs share (same ends, same path within
  // the sagitta).
  auto midpoint = [](const std::vector<Vec2> &c) { return point_at(c, 0.5 * poly_length(c)); };
  for (auto &c : curves) {
    bool dup = false;
    for (const auto &u : unique) {
      const bool ends = ((c.front() - u.front()).norm() < tol && (c.back() - u.back()).norm() < tol) ||
                        ((c.front() - u.back()).norm() < tol && (c.back() - u.front()).norm() < tol);
      size_t seg = 0;
      dup = dup || (ends && nearest_on(u, midpoint(c), seg) < side_tol);
    }
    if (!dup) unique.push_back(std::move(c));
  }
  // Outlines that cross or overlap without sharing their corners are not cut by this overlay.
  for (size_t i = 0; i < unique.size(); ++i)
    for (size_t j = 0; j < unique.size(); ++j) {
      if (i == j) continue;
      size_t seg = 0;
      if (nearest_on(unique[j], midpoint(unique[i]), seg) < side_tol)
        return "two section outlines overlap along a piece that is not cut at the same corners";
      if (j < i) continue;
      for (size_t a = 0; a + 1 < unique[i].size(); ++a)
        for (size_t b = 0; b + 1 < unique[j].size(); ++b)
          if (segments_cross(unique[i][a], unique[i][a + 1], unique[j][b], unique[j][b + 1]))
            return "two section outlines cross";
    }
  // Round loops: one O-grid for them all, whose curves join the others.
  return add_round_ogrid(round_loops, ex.sections, all_corners, tol, side_tol, unique);
}

// 4. The planar graph of the curves: their ends merged into vertices; half-edge h = 2 * edge +
// dir, its polyline and its direction leaving its tail.
struct Overlay {
  struct Edge {
    int v[2];
    std::vector<Vec2> poly;
  };
  std::vector<Vec2> vpos;
  std::vector<Edge> edges;
  std::vector<std::vector<int>> outgoing;  // per vertex, its half-edges by angle

  int vertex_at(const Vec2 &p, double tol) {
    for (size_t v = 0; v < vpos.size(); ++v)
      if ((vpos[v] - p).norm() < tol) return int(v);
    vpos.push_back(p);
    return int(vpos.size() - 1);
  }
  std::vector<Vec2> hpoly(int h) const {
    std::vector<Vec2> p = edges[size_t(h / 2)].poly;
    if (h % 2) std::reverse(p.begin(), p.end());
    return p;
  }
  Vec2 hdir(int h) const {
    const std::vector<Vec2> p = hpoly(h);
    return Vec2((point_at(p, 0.25 * poly_length(p)) - p.front()).normalized());
  }
  int tail(int h) const { return edges[size_t(h / 2)].v[h % 2]; }
  int head(int h) const { return edges[size_t(h / 2)].v[1 - h % 2]; }
  // Regions lie on the left of their half-edges: after h, the outgoing half-edge just
  // clockwise of h's twin.
  int next(int h) const {
    const auto &o = outgoing[size_t(head(h))];
    const size_t i = size_t(std::find(o.begin(), o.end(), h ^ 1) - o.begin());
    return o[(i + o.size() - 1) % o.size()];
  }
  void order_outgoing() {
    outgoing.assign(vpos.size(), {});
    for (int h = 0; h < int(2 * edges.size()); ++h) outgoing[size_t(tail(h))].push_back(h);
    for (auto &o : outgoing)
      std::sort(o.begin(), o.end(), [&](int a, int b) {
        const Vec2 da = hdir(a), db = hdir(b);
        return std::atan2(da.y(), da.x()) < std::atan2(db.y(), db.x());
      });
  }
};

std::string make_overlay(const std::vector<std::vector<Vec2>> &unique, double tol, Overlay &g) {
  for (const auto &c : unique) {
    Overlay::Edge e{{g.vertex_at(c.front(), tol), g.vertex_at(c.back(), tol)}, c};
    if (e.v[0] == e.v[1]) return "an outline curve closes on itself at one corner";
    e.poly.front() = g.vpos[size_t(e.v[0])];
    e.poly.back() = g.vpos[size_t(e.v[1])];
    g.edges.push_back(std::move(e));
  }
  return "";
}

// A hole: outlines that touch no other (the leftmost vertex is on the outer ones). The sides
// through its corners are continued outwards to the first curve they meet, as at a concave
// corner (a hole's corner is one, seen from the domain around it): a rectangular pocket becomes
// the middle of a 3 x 3 grid, linked to the outline. again: a side was continued (the overlay
// is made once more). Else refused when an outline loop stays apart with no corner.
std::string continue_hole_sides(const Overlay &g, const std::vector<Vec2> &all_corners, double tol,
                                std::vector<std::vector<Vec2>> &unique, bool &again) {
  DisjointSets<> components(g.vpos.size());
  auto find = [&](int x) { return components.find(x); };
  for (const Overlay::Edge &e : g.edges) components.unite(e.v[0], e.v[1]);
  size_t left = 0;
  for (size_t v = 1; v < g.vpos.size(); ++v)
    if (g.vpos[v].x() < g.vpos[left].x()) left = v;
  for (size_t v = 0; v < g.vpos.size(); ++v) {
    bool corner = false;
    for (const Vec2 &c : all_corners) corner = corner || (c - g.vpos[v]).norm() < tol;
    if (find(int(v)) == find(int(left)) || !corner) continue;
    std::vector<Vec2> dirs;  // of the curves leaving v
    for (const Overlay::Edge &e : g.edges)
      for (int k = 0; k < 2; ++k) {
        if (e.v[k] != int(v)) continue;
        std::vector<Vec2> p = e.poly;
        if (k) std::reverse(p.begin(), p.end());
        dirs.push_back((point_at(p, 0.25 * poly_length(p)) - p.front()).normalized());
      }
    for (const Vec2 &d : dirs) {
      bool through = false;  // another curve runs on where this one's continuation would
      for (const Vec2 &o : dirs) through = through || o.dot(-d) > cos_deg(kFlatDeg);
      if (through) continue;
      if (!continue_concave_corner(g.vpos[v], -d, tol, unique)) return "the continuation of a hole's side meets no outline";
      again = true;
    }
  }
  if (again) return "";
  for (size_t v = 0; v < g.vpos.size(); ++v)
    if (find(int(v)) != find(int(left))) return "a section outline loop touches no other and has no corner to cut from";
  return "";
}

struct Region {
  std::vector<int> cycle;  // half-edges, counter-clockwise; each tail a corner
  std::vector<Vec2> poly;
  Vec2 centre;
  std::vector<char> in;    // per slab
};

// A concave corner of region r: the region is cut along the continuations of both sides
// through it, each to the first curve it meets (cut there), and the overlay is made again (one
// continuation alone would leave a side running straight through the corner). again: cut.
std::string cut_concave_corners(const Overlay &g, const Region &r, double tol, std::vector<std::vector<Vec2>> &unique,
                                bool &again) {
  const size_t n = r.cycle.size();
  for (size_t k = 0; k < n && !again; ++k) {
    const int hin = r.cycle[(k + n - 1) % n], hout = r.cycle[k];
    const Vec2 a = -g.hdir(hin ^ 1), b = g.hdir(hout);
    if (!(cross2(a, b) < 0 && a.dot(b) < cos_deg(kFlatDeg))) continue;
    again = continue_concave_corner(g.vpos[size_t(g.tail(hout))], a, tol, unique) &&
            continue_concave_corner(g.vpos[size_t(g.tail(hout))], -b, tol, unique);
    if (!again) return "the continuation of a concave corner meets no outline";
  }
  return "";
}

// Which slabs' sections hold region r, from a point inside it: its centroid, else (a thin
// ring's quarter of an O-grid curves around its centroid) the point halfway between the
// midpoints of two opposite sides, which a 4-cornered region needs no centre for.
std::string region_slabs(const Overlay &g, const SteppedExtrusion &ex, Region &r) {
  Vec2 probe = r.centre;
  for (size_t k = 0; k < 2 && r.cycle.size() == 4 && !inside({r.poly}, probe); ++k) {
    const std::vector<Vec2> a = g.hpoly(r.cycle[k]), b = g.hpoly(r.cycle[k + 2]);
    probe = 0.5 * (point_at(a, 0.5 * poly_length(a)) + point_at(b, 0.5 * poly_length(b)));
  }
  if (!inside({r.poly}, probe)) return "the centroid of a 2D region is outside it";
  r.in.assign(ex.sections.size(), 0);
  for (size_t s = 0; s < ex.sections.size(); ++s) r.in[s] = inside(ex.sections[s], probe);
  return "";
}

// 5. Regions (bounded, inside some section). again: a concave corner was cut (the overlay is
// made once more).
std::string collect_regions(const Overlay &g, const SteppedExtrusion &ex, double tol,
                            std::vector<std::vector<Vec2>> &unique, std::vector<Region> &regions, bool &again) {
  std::vector<char> seen(2 * g.edges.size(), 0);
  for (int h0 = 0; h0 < int(2 * g.edges.size()); ++h0) {
    if (seen[size_t(h0)]) continue;
    Region r;
    for (int h = h0; !seen[size_t(h)]; h = g.next(h)) {
      seen[size_t(h)] = 1;
      r.cycle.push_back(h);
    }
    for (int h : r.cycle) {
      const std::vector<Vec2> p = g.hpoly(h);
      r.poly.insert(r.poly.end(), p.begin(), p.end() - 1);
    }
    double area = 0;
    Vec2 centre = Vec2::Zero();
    for (size_t i = 0; i < r.poly.size(); ++i) {
      const Vec2 &a = r.poly[i], &b = r.poly[(i + 1) % r.poly.size()];
      area += 0.5 * cross2(a, b);
      centre += cross2(a, b) * (a + b) / 6.0;
    }
    if (!(area > 0)) continue;  // the outer region
    const std::string concave = cut_concave_corners(g, r, tol, unique, again);
    if (!concave.empty() || again) return concave;
    r.centre = centre / area;
    const std::string outside = region_slabs(g, ex, r);
    if (!outside.empty()) return outside;
    if (std::find(r.in.begin(), r.in.end(), char(1)) == r.in.end()) continue;  // between the sections
    const size_t n = r.cycle.size();
    if (n < 3) return "a 2D region has " + std::to_string(n) + " corners";
    for (size_t k = 0; k < n; ++k) {
      const Vec2 a = -g.hdir(r.cycle[(k + n - 1) % n] ^ 1), b = g.hdir(r.cycle[k]);
      if (a.dot(b) > cos_deg(kFlatDeg)) return "a 2D region's side passes another outline's corner without turning";
    }
    regions.push_back(std::move(r));
  }
  return "";
}

// Which regions are split into quads: every one without 4 corners and, since splitting halves
// its sides, every neighbour across a halved side (until no block has a side through a
// midpoint). edge_regions: per overlay edge, the regions it bounds.
std::vector<char> regions_to_split(const std::vector<Region> &regions, const std::vector<std::vector<int>> &edge_regions) {
  std::vector<char> split(regions.size());
  for (size_t r = 0; r < regions.size(); ++r) split[r] = regions[r].cycle.size() != 4;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t r = 0; r < regions.size(); ++r)
      for (int h : regions[r].cycle)
        for (int o : edge_regions[size_t(h / 2)])
          if (!split[r] && split[size_t(o)]) split[r] = changed = true;
  }
  return split;
}

// The overlay's edges as cap edges: each one whole (half_first), or as two halves (v[0] side
// first: half_first, half_second) about its midpoint where it bounds a split region.
void add_overlay_edges(const Overlay &o, const std::vector<std::vector<int>> &edge_regions, const std::vector<char> &split,
                       CapGraph &g, std::vector<int> &half_first, std::vector<int> &half_second) {
  for (const Vec2 &p : o.vpos) {
    CapVertex v;
    v.p = p;
    v.on_outline = v.sharp = true;
    g.vertices.push_back(v);
  }
  half_first.assign(o.edges.size(), 0);
  half_second.assign(o.edges.size(), -1);
  for (size_t e = 0; e < o.edges.size(); ++e) {
    bool halve = false;
    for (int r : edge_regions[e]) halve = halve || split[size_t(r)];
    if (!halve) {
      CapEdge whole;
      whole.v = {{o.edges[e].v[0], o.edges[e].v[1]}};
      whole.poly = o.edges[e].poly;
      whole.outline = true;
      half_first[e] = int(g.edges.size());
      g.edges.push_back(whole);
      continue;
    }
    std::vector<Vec2> a, b;
    split_half(o.edges[e].poly, a, b);
    CapVertex m;
    m.p = a.back();
    m.on_outline = true;
    g.vertices.push_back(m);
    const int mid = int(g.vertices.size() - 1);
    CapEdge ea, eb;
    ea.v = {{o.edges[e].v[0], mid}};
    ea.poly = a;
    eb.v = {{mid, o.edges[e].v[1]}};
    eb.poly = b;
    ea.outline = eb.outline = true;
    half_first[e] = int(g.edges.size());
    g.edges.push_back(ea);
    half_second[e] = int(g.edges.size());
    g.edges.push_back(eb);
  }
}

// 6. A 4-cornered region is one block; any other is split into quads around its centre,
// which splits its sides at their midpoints, and so its neighbours across them: they are
// split too.
std::string lay_out_blocks(const Overlay &o, const std::vector<Region> &regions, SteppedLayout &out) {
  std::vector<std::vector<int>> edge_regions(o.edges.size());
  for (size_t r = 0; r < regions.size(); ++r)
    for (int h : regions[r].cycle) edge_regions[size_t(h / 2)].push_back(int(r));
  const std::vector<char> split = regions_to_split(regions, edge_regions);
  CapGraph &g = out.graph;
  std::vector<int> half_first, half_second;
  add_overlay_edges(o, edge_regions, split, g, half_first, half_second);
  auto mid_vertex = [&](int e) { return g.edges[size_t(half_first[size_t(e)])].v[1]; };
  auto first_half = [&](int h) { return h % 2 ? 2 * half_second[size_t(h / 2)] + 1 : 2 * half_first[size_t(h / 2)]; };
  auto second_half = [&](int h) { return h % 2 ? 2 * half_first[size_t(h / 2)] + 1 : 2 * half_second[size_t(h / 2)]; };
  for (size_t ri = 0; ri < regions.size(); ++ri) {
    const Region &r = regions[ri];
    const size_t n = r.cycle.size();
    if (!split[ri]) {
      CapFace f;
      for (int h : r.cycle) f.half_edges.push_back(2 * half_first[size_t(h / 2)] + h % 2);
      f.corner = {{0, 1, 2, 3}};
      g.faces.push_back(f);
      out.in_slab.push_back(r.in);
      continue;
    }
    // The spokes: centre to each side's midpoint, inside the region.
    CapVertex c;
    c.p = r.centre;
    g.vertices.push_back(c);
    const int cv = int(g.vertices.size() - 1);
    std::vector<int> spoke(n);
    for (size_t k = 0; k < n; ++k) {
      const Vec2 m = g.vertices[size_t(mid_vertex(r.cycle[k] / 2))].p;
      for (size_t i = 0; i < r.poly.size(); ++i)
        if (segments_cross(r.centre, m, r.poly[i], r.poly[(i + 1) % r.poly.size()]))
          return "the centre of a 2D region does not see the midpoints of its sides";
      CapEdge e;
      e.v = {{cv, mid_vertex(r.cycle[k] / 2)}};
      e.poly = {r.centre, m};
      spoke[k] = int(g.edges.size());
      g.edges.push_back(e);
    }
    // Quad k: corner k, midpoint of side k, centre, midpoint of side k - 1.
    for (size_t k = 0; k < n; ++k) {
      CapFace f;
      f.half_edges = {first_half(r.cycle[k]), 2 * spoke[k] + 1, 2 * spoke[(k + n - 1) % n],
                      second_half(r.cycle[(k + n - 1) % n])};
      f.corner = {{0, 1, 2, 3}};
      g.faces.push_back(f);
      out.in_slab.push_back(r.in);
    }
  }
  return "";
}

}  // namespace

std::string build_stepped_layout(const SteppedExtrusion &ex, double tol, SteppedLayout &out) {
  out = SteppedLayout();
  double side_tol = tol;
  for (double m : ex.max_segment) side_tol = std::max(side_tol, tol + 0.1 * m);
  std::vector<std::vector<Vec2>> unique;
  std::vector<Vec2> all_corners;
  const std::string curves = overlay_curves(ex, tol, side_tol, out, unique, all_corners);
  if (!curves.empty()) return curves;
  // 4.-6. once more after each concave corner's continuation.
  for (int round = 0;; ++round) {
    if (round > 64) return "too many concave corners";
    bool again = false;
    out.graph = CapGraph();
    out.in_slab.clear();
    out.num_regions = 0;
    Overlay o;
    std::string why = make_overlay(unique, tol, o);
    if (why.empty()) why = continue_hole_sides(o, all_corners, tol, unique, again);
    if (!why.empty()) return why;
    if (again) continue;
    o.order_outgoing();
    std::vector<Region> regions;
    why = collect_regions(o, ex, tol, unique, regions, again);
    if (!why.empty()) return why;
    if (again) continue;
    out.num_regions = int(regions.size());
    why = lay_out_blocks(o, regions, out);
    if (!why.empty()) return why;
    break;
  }
  CapGraph &g = out.graph;
  if (g.faces.empty()) return "the overlay has no region inside the sections";
  for (const CapEdge &e : g.edges)
    for (int v : e.v) ++g.vertices[size_t(v)].degree;
  return "";
}

}  // namespace hb
