#include <cstdio>
#include <cstdlib>

#include "blocks/planar/outline_ray.h"
#include "blocks/planar/sweep_cap_internal.h"

namespace hb {
namespace cap_detail {

namespace {

// Whether polyline p stays in the cap: none of its segments crosses the outline.
bool stays_inside(const Outline &outline, const std::vector<Vec2> &p) {
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    const double l = (p[k + 1] - p[k]).norm();
    if (l > 0 && first_outline_hit(outline.loops, true, p[k], (p[k + 1] - p[k]) / l, 0.0).t < l) return false;
  }
  return true;
}

// The path of a separatrix lost between singular points p and q: the straight segment, or,
// where it crosses the outline (two points beside a hole, whose separatrix bends round it),
// the curve that keeps the points' distances from the loop they are both nearest to
// (interpolated) along the shorter arc between their nearest spots on it. Empty when neither
// stays in the cap.
std::vector<Vec2> lost_separatrix_path(const Outline &outline, const Vec2 &p, const Vec2 &q) {
  std::vector<Vec2> path;
  for (int k = 0; k <= 8; ++k) path.push_back(p + (k / 8.0) * (q - p));
  if (stays_inside(outline, path)) return path;
  OutlineSpot sp, sq;
  const double dp = outline.nearest(p, sp), dq = outline.nearest(q, sq);
  if (sp.loop != sq.loop) return {};
  const auto &loop = outline.loops[size_t(sp.loop)];
  const auto &arc = outline.arc[size_t(sp.loop)];
  const size_t n = loop.size();
  const double total = arc.back(), a = outline.arclength(sp);
  const double delta = std::remainder(outline.arclength(sq) - a, total);
  // Unit normal into the cap (on the outline's left) at node i: the mean of its segments'.
  auto node_normal = [&](size_t i) {
    const Vec2 t = (loop[(i + 1) % n] - loop[(i + n - 1) % n]).normalized();
    return Vec2(-t.y(), t.x());
  };
  const int samples = 16;
  path.clear();
  for (int k = 0; k <= samples; ++k) {
    const double f = double(k) / samples;
    double s = std::fmod(a + f * delta + 2 * total, total);
    size_t i = size_t(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    i = std::min(n, std::max<size_t>(i, 1)) - 1;
    const double seg = arc[i + 1] - arc[i], u = seg > 0 ? std::clamp((s - arc[i]) / seg, 0.0, 1.0) : 0.0;
    const Vec2 on_loop = (1 - u) * loop[i] + u * loop[(i + 1) % n];
    const Vec2 normal = ((1 - u) * node_normal(i) + u * node_normal((i + 1) % n)).normalized();
    path.push_back(on_loop + ((1 - f) * dp + f * dq) * normal);
  }
  // Exact ends: what the offset misses of p and q (a nearest spot at a polygon node) is spread
  // along the path.
  const Vec2 miss_p = p - path.front(), miss_q = q - path.back();
  for (int k = 0; k <= samples; ++k) path[size_t(k)] += (1 - double(k) / samples) * miss_p + (double(k) / samples) * miss_q;
  return stays_inside(outline, path) ? path : std::vector<Vec2>();
}

}  // namespace

void restore_lost_separatrices(const std::vector<CapVertex> &vertices, const Outline &outline, double reconnect,
                               std::vector<Run> &runs) {
  struct Gap {
    size_t vertex;
    double start = 0, width = 0;  // the gap runs counter-clockwise from start over width
    bool done = false;
  };
  std::vector<Gap> gaps;
  for (size_t vi = 0; vi < vertices.size(); ++vi) {
    const CapVertex &sv = vertices[vi];
    if (!sv.singular || sv.valence < 3) continue;
    // Its separatrices, each once: a separatrix found twice (traced from both of its ends, or
    // from both caps' points) starts in nearly the same direction or ends at the same place.
    std::vector<double> dirs;
    std::vector<Vec2> far_ends;
    for (const Run &r : runs)
      for (int e = 0; e < 2; ++e) {
        if (r.vertex[size_t(e)] != int(vi)) continue;
        const Vec2 q = r.poly[e ? (r.poly.size() > 3 ? r.poly.size() - 4 : 0) : std::min<size_t>(3, r.poly.size() - 1)];
        const Vec2 far = e ? r.poly.front() : r.poly.back();
        const double a = std::atan2(q.y() - sv.p.y(), q.x() - sv.p.x());
        bool dup = false;
        for (size_t k = 0; k < dirs.size(); ++k)
          dup = dup || std::abs(std::remainder(a - dirs[k], 2 * kPi)) < 10.0 * kPi / 180.0 ||
                (far - far_ends[k]).norm() < reconnect;
        if (!dup) {
          dirs.push_back(a);
          far_ends.push_back(far);
        }
      }
    if (int(dirs.size()) != sv.valence - 1) continue;
    std::sort(dirs.begin(), dirs.end());
    Gap g{vi};
    for (size_t i = 0; i < dirs.size(); ++i) {
      const double w = i + 1 < dirs.size() ? dirs[i + 1] - dirs[i] : dirs[0] + 2 * kPi - dirs[i];
      if (w > g.width) {
        g.width = w;
        g.start = dirs[i];
      }
    }
    const double sector = 2 * kPi / sv.valence;
    if (std::abs(g.width - 2 * sector) <= 0.5 * sector) gaps.push_back(g);
  }
  // Whether direction a points into gap g, at least a quarter sector from its sides.
  auto points_into = [&](const Gap &g, double a) {
    const double margin = 0.25 * (2 * kPi / vertices[g.vertex].valence);
    const double off = std::fmod(a - g.start + 4 * kPi, 2 * kPi);
    return off > margin && off < g.width - margin;
  };
  auto restored = [&](Run r) { runs.push_back(std::move(r)); };
  // Two points already joined by a separatrix miss other ones: a second link between them would
  // close a 2-sided block (four valence-5 points around an L's hole each lost the one to the
  // hole, and neighbours were paired).
  auto joined = [&](size_t a, size_t b) {
    for (const Run &r : runs)
      if ((r.vertex[0] == int(a) && r.vertex[1] == int(b)) || (r.vertex[0] == int(b) && r.vertex[1] == int(a)))
        return true;
    return false;
  };
  for (Gap &g : gaps) {
    if (g.done) continue;
    const Vec2 p = vertices[g.vertex].p;
    Gap *best = nullptr;
    std::vector<Vec2> best_path;
    for (Gap &h : gaps) {
      if (&h == &g || h.done || joined(g.vertex, h.vertex)) continue;
      const Vec2 q = vertices[h.vertex].p;
      if (best && (q - p).norm() >= (vertices[best->vertex].p - p).norm()) continue;
      // Inside the cap: two points across a hole (each lost the one to the hole, their gaps
      // facing across it) are not joined through it, nor round it (the path leaves them
      // outside their gaps).
      std::vector<Vec2> path = lost_separatrix_path(outline, p, q);
      if (path.empty()) continue;
      const Vec2 out_p = path[2] - p, out_q = path[path.size() - 3] - q;
      if (!points_into(g, std::atan2(out_p.y(), out_p.x())) || !points_into(h, std::atan2(out_q.y(), out_q.x())))
        continue;
      best = &h;
      best_path = std::move(path);
    }
    if (!best) continue;
    Run r;
    r.poly = std::move(best_path);
    r.vertex = {{int(g.vertex), int(best->vertex)}};
    g.done = best->done = true;
    restored(std::move(r));
  }
  for (Gap &g : gaps) {
    if (g.done) continue;
    const Vec2 p = vertices[g.vertex].p;
    const Vec2 dir(std::cos(g.start + 0.5 * g.width), std::sin(g.start + 0.5 * g.width));
    const RayHit hit = first_outline_hit(outline.loops, true, p, dir, 0.0);
    if (!hit.found()) continue;
    const double tmin = hit.t;
    Run r;
    for (int k = 0; k <= 8; ++k) r.poly.push_back(p + (tmin * k / 8.0) * dir);
    r.vertex[0] = int(g.vertex);
    outline.nearest(r.poly.back(), r.spot[1]);
    restored(std::move(r));
  }
}

void continue_concave_corners(const Outline &outline, const std::vector<OutlineSpot> &sharp_spots, double length_scale,
                              std::vector<Run> &runs) {
  for (const OutlineSpot &c : sharp_spots) {
    const auto &loop = outline.loops[size_t(c.loop)];
    const size_t n = loop.size(), i = size_t(c.s);
    const Vec2 in = (loop[i] - loop[(i + n - 1) % n]).normalized(), out_dir = (loop[(i + 1) % n] - loop[i]).normalized();
    if (cross2(in, out_dir) > -std::sin(45.0 * kPi / 180.0)) continue;  // not a right turn: convex
    for (const Vec2 &dir : {in, Vec2(-out_dir)}) {
      const RayHit hit = first_outline_hit(outline.loops, true, loop[i], dir, 1e-9 * length_scale);
      if (!hit.found()) continue;
      const double tmin = hit.t;
      Run r;
      for (int k = 0; k <= 16; ++k) r.poly.push_back(loop[i] + (tmin * k / 16.0) * dir);
      r.spot[0] = c;
      outline.nearest(r.poly.back(), r.spot[1]);
      runs.push_back(std::move(r));
    }
  }
}

std::string split_crossings(CapGraph &out, double hex_size, int cap) {
  const size_t num_separatrices = out.edges.size();
  struct Crossing {
    double pos;  // segment index + fraction along the separatrix's polyline
    int vertex;
  };
  std::vector<std::vector<Crossing>> crossings(num_separatrices);
  for (size_t i = 0; i < num_separatrices; ++i)
    for (size_t j = i + 1; j < num_separatrices; ++j) {
      const auto &p = out.edges[i].poly, &q = out.edges[j].poly;
      for (size_t a = 0; a + 1 < p.size(); ++a)
        for (size_t b = 0; b + 1 < q.size(); ++b) {
          if (!segments_cross(p[a], p[a + 1], q[b], q[b + 1])) continue;
          const Vec2 r = p[a + 1] - p[a], d = q[b + 1] - q[b];
          // Two separatrices of one point crossing close to it: tracing noise where they start,
          // invisible to the block structure, which orders them by direction half a hex out.
          bool near_common_end = false;
          for (int ei = 0; ei < 2; ++ei)
            for (int ej = 0; ej < 2; ++ej) {
              const int v = out.edges[i].v[size_t(ei)];
              near_common_end = near_common_end || (v == out.edges[j].v[size_t(ej)] &&
                                                    (out.vertices[size_t(v)].p - p[a]).norm() < 0.5 * hex_size);
            }
          if (near_common_end) continue;
          const double sine = std::abs(cross2(r.normalized(), d.normalized()));
          if (sine < std::sin(45.0 * kPi / 180.0))
            return "separatrices cross at a shallow angle on cap " + std::to_string(cap) + " near (" +
                   std::to_string(p[a].x()) + ", " + std::to_string(p[a].y()) + ")";
          const double s_ab = cross2(q[b] - p[a], d) / cross2(r, d), t_cd = cross2(q[b] - p[a], r) / cross2(r, d);
          CapVertex v;
          v.p = p[a] + s_ab * r;
          crossings[i].push_back({double(a) + s_ab, int(out.vertices.size())});
          crossings[j].push_back({double(b) + t_cd, int(out.vertices.size())});
          out.vertices.push_back(v);
        }
    }
  {
    std::vector<CapEdge> split;
    for (size_t e = 0; e < num_separatrices; ++e) {
      auto &c = crossings[e];
      const CapEdge &whole = out.edges[e];
      if (c.empty()) {
        split.push_back(whole);
        continue;
      }
      std::sort(c.begin(), c.end(), [](const Crossing &x, const Crossing &y) { return x.pos < y.pos; });
      const auto &p = whole.poly;
      int from = whole.v[0];
      double from_pos = 0.0;
      std::vector<Vec2> piece{p.front()};
      auto close_piece = [&](double to_pos, int to, const Vec2 &at) {
        for (size_t k = size_t(std::floor(from_pos)) + 1; k < p.size() && double(k) < to_pos; ++k) piece.push_back(p[k]);
        piece.push_back(at);
        CapEdge ed;
        ed.v = {{from, to}};
        ed.poly = std::move(piece);
        split.push_back(std::move(ed));
        piece = {at};
        from = to;
        from_pos = to_pos;
      };
      for (const Crossing &x : c) close_piece(x.pos, x.vertex, out.vertices[size_t(x.vertex)].p);
      close_piece(double(p.size() - 1), whole.v[1], p.back());
    }
    out.edges = std::move(split);
  }
  return "";
}

}  // namespace cap_detail
}  // namespace hb
