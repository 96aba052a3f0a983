#include "blocks/planar/sweep_cap_graph.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <map>

#include "blocks/planar/sweep_cap_cuts.h"
#include "blocks/planar/sweep_cap_links.h"
#include "blocks/planar/sweep_cap_internal.h"
#include "core/disjoint_sets.h"

namespace hb {

using namespace cap_detail;

int half_tail(const CapGraph &g, int h) { return g.edges[size_t(h / 2)].v[size_t(h % 2)]; }
int half_head(const CapGraph &g, int h) { return g.edges[size_t(h / 2)].v[size_t(1 - h % 2)]; }
std::vector<Vec2> half_poly(const CapGraph &g, int h) {
  std::vector<Vec2> p = g.edges[size_t(h / 2)].poly;
  if (h % 2) std::reverse(p.begin(), p.end());
  return p;
}

namespace {

// One construction of the cap graph (build_pass), its steps sharing this state in order.
struct CapPass {
  const TetMesh &mesh;
  const SingularityGraph &graph;
  const Extrusion &ex;
  int cap;
  double reconnect, hex_size;
  const std::vector<char> &skip_points;
  const MidpointSplit *split;
  MidpointSplit *plan;
  CapGraph &out;
  double level = 0, point_tol = 0, line_tol = 0;
  Outline outline;
  std::vector<OutlineSpot> sharp_spots;
  std::map<int64_t, int> singular_vertex;  // graph point -> cap vertex
  int first_centre = 0;                    // the first midpoint-split centre among the vertices
  std::vector<Run> runs;
  struct Split {
    double s;
    int vertex;
  };
  std::vector<std::vector<Split>> splits;  // per outline loop, its vertices by arc position

  CapPass(const TetMesh &m, const SingularityGraph &g, const Extrusion &e, int c, double reconnect_distance, double h,
          const std::vector<char> &skip, const MidpointSplit *second_pass, MidpointSplit *first_pass, CapGraph &graph_out)
      : mesh(m), graph(g), ex(e), cap(c), reconnect(reconnect_distance), hex_size(h), skip_points(skip),
        split(second_pass), plan(first_pass), out(graph_out) {}
  bool skipped(int64_t p) const { return p >= 0 && size_t(p) < skip_points.size() && skip_points[size_t(p)]; }
  // On the cap: on its plane and over it (the plane may meet the domain elsewhere too: the two
  // sides of a ring cut open, a U-bend's caps).
  bool on_plane(const Vec3 &p) const {
    return std::abs(ex.level(p) - level) < line_tol && outline.covers(ex.to2d(p), line_tol);
  }
};

// The outline, and its geometric corners: sharp mesh corners (CAD corners, or where feature
// curves meet, at an angle: a fillet's tangent end is none), or kinks of a curve sharper than 60
// degrees (a polygon through a smooth curve turns by less unless it has fewer than 6 segments
// around; 30 made every node of a small hole's polygon a corner).
void trace_outline(CapPass &s) {
  for (const auto &loop : s.ex.outline[s.cap]) {
    const size_t n = loop.size();
    s.outline.loops.emplace_back();
    for (Index v : loop) s.outline.loops.back().push_back(s.ex.to2d(s.mesh.points[size_t(v)]));
    const auto &p = s.outline.loops.back();
    s.outline.arc.emplace_back(1, 0.0);
    for (size_t i = 0; i < n; ++i)
      s.outline.arc.back().push_back(s.outline.arc.back().back() + (p[(i + 1) % n] - p[i]).norm());
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = (p[i] - p[(i + n - 1) % n]).normalized(), b = (p[(i + 1) % n] - p[i]).normalized();
      const bool turn = a.dot(b) < std::cos(60.0 * kPi / 180.0);
      if (turn || s.mesh.node_sharp_corner[size_t(loop[i])])
        s.sharp_spots.push_back({int(s.outline.loops.size() - 1), double(i)});
    }
  }
}

// Singular vertices: boundary singular points on this cap that end a graph line; then the
// centres of a midpoint split (second pass).
void add_singular_vertices(CapPass &s) {
  for (const GraphLine &l : s.graph.lines) {
    if (l.kind == LineKind::Feature) continue;
    for (int64_t p : l.end) {
      if (p < 0 || s.singular_vertex.count(p) || s.skipped(p)) continue;
      const GraphPoint &gp = s.graph.points[size_t(p)];
      if (gp.kind != PointKind::Boundary || gp.face < 0 || std::abs(s.ex.level(gp.position) - s.level) > s.point_tol ||
          !s.outline.covers(s.ex.to2d(gp.position), s.line_tol))
        continue;
      s.singular_vertex[p] = int(s.out.vertices.size());
      CapVertex v;
      v.p = s.ex.to2d(gp.position);
      v.singular = true;
      v.valence = gp.valence;
      s.out.vertices.push_back(v);
      ++s.out.num_singular;
    }
  }
  s.first_centre = int(s.out.vertices.size());
  if (s.split)
    for (const Vec2 &c : s.split->centres) {
      CapVertex v;
      v.p = c;
      s.out.vertices.push_back(v);
    }
}

// The run of line l's points a..b (all on the cap plane), its ends at singular vertices or
// on the outline. Empty string on success (r kept when it is no missed separatrix).
std::string add_run(CapPass &s, const GraphLine &l, size_t a, size_t b) {
  const size_t n = l.polyline.size();
  Run r;
  for (size_t i = a; i <= b; ++i) r.poly.push_back(s.ex.to2d(l.polyline[i]));
  const size_t idx[2] = {a, b};
  for (int e = 0; e < 2; ++e) {
    const bool line_end = idx[e] == (e ? n - 1 : 0);
    const int64_t gp = l.end[e];
    if (line_end && gp >= 0 && s.singular_vertex.count(gp)) {
      r.vertex[size_t(e)] = s.singular_vertex[gp];
      continue;
    }
    const Vec2 q = r.poly[e ? r.poly.size() - 1 : 0];
    const double dist = s.outline.nearest(q, r.spot[size_t(e)]);
    if (dist > s.reconnect)
      return "a separatrix on cap " + std::to_string(s.cap) + " ends at (" + std::to_string(q.x()) + ", " +
             std::to_string(q.y()) + "), away from singular points and from the outline";
  }
  // A piece from outline to outline passing close to a singular point is a separatrix that
  // missed its end there (traced from the other cap): the point's own separatrices cover its
  // path, and keeping it would cross them.
  bool missed = false;
  if (r.vertex[0] < 0 && r.vertex[1] < 0)
    for (const CapVertex &v : s.out.vertices)
      for (const Vec2 &q : r.poly) missed = missed || (q - v.p).norm() < 2 * s.reconnect;
  if (!missed && poly_length(r.poly) > 1e-9 * s.mesh.bbox_diagonal) s.runs.push_back(std::move(r));
  return "";
}

// Separatrix pieces: maximal runs of boundary-line points on the cap plane.
std::string collect_runs(CapPass &s) {
  for (const GraphLine &l : s.graph.lines) {
    if (l.kind != LineKind::Boundary || s.skipped(l.end[0]) || s.skipped(l.end[1])) continue;
    const size_t n = l.polyline.size();
    size_t a = 0;
    while (a < n) {
      if (!s.on_plane(l.polyline[a])) {
        ++a;
        continue;
      }
      size_t b = a;
      while (b + 1 < n && s.on_plane(l.polyline[b + 1])) ++b;
      if (b > a) {
        const std::string why = add_run(s, l, a, b);
        if (!why.empty()) return why;
      }
      a = b + 1;
    }
  }
  return "";
}

// Holes that no separatrix links to the outer outline (a ring-shaped face otherwise): two or
// more are linked to the loops they face (sweep_cap_links.h), one is cut to the outline along
// its normals (sweep_cap_cuts.h).
std::string link_holes(CapPass &s) {
  const size_t nl = s.outline.loops.size();
  DisjointSets<> joined(nl + s.out.vertices.size());
  auto find = [&](int x) { return joined.find(x); };
  auto end_node = [&](const Run &r, int e) {
    return r.vertex[size_t(e)] >= 0 ? int(nl) + r.vertex[size_t(e)] : r.spot[size_t(e)].loop;
  };
  for (const Run &r : s.runs) joined.unite(end_node(r, 0), end_node(r, 1));
  size_t outer = 0;
  for (size_t l = 1; l < nl; ++l)
    if (loop_signed_area(s.outline.loops[l]) > loop_signed_area(s.outline.loops[outer])) outer = l;
  std::vector<char> linked(nl, 0);
  for (size_t l = 0; l < nl; ++l) linked[l] = find(int(l)) == find(int(outer));
  std::vector<std::vector<Vec2>> obstacles;
  for (const Run &r : s.runs) obstacles.push_back(r.poly);
  std::vector<CapCut> cuts;
  link_isolated_holes(s.outline.loops, linked, obstacles, cuts);
  const std::string why = cut_isolated_holes(s.outline.loops, linked, obstacles, cuts);
  if (!why.empty()) return "cap " + std::to_string(s.cap) + ": " + why;
  for (CapCut &c : cuts) {
    Run r;
    r.poly = std::move(c.poly);
    s.outline.nearest(r.poly.front(), r.spot[0]);
    s.outline.nearest(r.poly.back(), r.spot[1]);
    s.runs.push_back(std::move(r));
  }
  return "";
}

// A mark on the outline: a sharp corner, or end `end` of run `run`.
struct Mark {
  OutlineSpot spot;
  bool sharp;
  int run, end;
};

// Clusters of consecutive marks closer than `merge` along the loop (sorted by position); the
// last cluster may wrap onto the first.
std::vector<std::vector<size_t>> mark_clusters(const CapPass &s, const std::vector<Mark> &m, size_t loop, double merge) {
  const double total = s.outline.arc[loop].back();
  std::vector<std::vector<size_t>> clusters;
  for (size_t i = 0; i < m.size(); ++i) {
    if (!clusters.empty() && s.outline.arclength(m[i].spot) - s.outline.arclength(m[clusters.back().back()].spot) < merge)
      clusters.back().push_back(i);
    else
      clusters.push_back({i});
  }
  if (clusters.size() > 1 &&
      s.outline.arclength(m[clusters.front().front()].spot) + total - s.outline.arclength(m[clusters.back().back()].spot) <
          merge) {
    for (size_t i : clusters.front()) clusters.back().push_back(i);
    clusters.erase(clusters.begin());
  }
  return clusters;
}

// Outline vertices: the sharp corners and the separatrix ends, merged when closer along the
// outline than a quarter hex (a separatrix reaching a corner ends there).
std::string add_outline_vertices(CapPass &s) {
  std::vector<std::vector<Mark>> marks(s.outline.loops.size());
  for (const OutlineSpot &sp : s.sharp_spots) marks[size_t(sp.loop)].push_back({sp, true, -1, -1});
  for (size_t r = 0; r < s.runs.size(); ++r)
    for (int e = 0; e < 2; ++e)
      if (s.runs[r].vertex[size_t(e)] < 0)
        marks[size_t(s.runs[r].spot[size_t(e)].loop)].push_back({s.runs[r].spot[size_t(e)], false, int(r), e});
  const double merge = 0.25 * s.hex_size;
  s.splits.assign(s.outline.loops.size(), {});
  for (size_t l = 0; l < marks.size(); ++l) {
    auto &m = marks[l];
    if (m.empty()) {
      const std::string why = "an outline loop of cap " + std::to_string(s.cap) + " meets no separatrix and has no corner";
      // With no line to follow, a lone such loop (a disc) gets the O-grid instead.
      if (s.plan && s.outline.loops.size() == 1 && s.runs.empty()) {
        const std::string no_grid = plan_o_grid(s.outline.loops[0], *s.plan);
        if (!no_grid.empty()) return why + "; no O-grid: " + no_grid;
      }
      return why;
    }
    std::sort(m.begin(), m.end(), [](const Mark &x, const Mark &y) { return x.spot.s < y.spot.s; });
    for (const auto &c : mark_clusters(s, m, l, merge)) {
      size_t rep = c.front();
      for (size_t i : c)
        if (m[i].sharp) rep = i;
      CapVertex v;
      v.p = s.outline.at(m[rep].spot);
      v.on_outline = true;
      v.sharp = m[rep].sharp;
      const int id = int(s.out.vertices.size());
      s.out.vertices.push_back(v);
      s.splits[l].push_back({m[rep].spot.s, id});
      for (size_t i : c)
        if (m[i].run >= 0) {
          Run &r = s.runs[size_t(m[i].run)];
          r.vertex[size_t(m[i].end)] = id;
          (m[i].end ? r.poly.back() : r.poly.front()) = v.p;
        }
    }
    std::sort(s.splits[l].begin(), s.splits[l].end(),
              [](const CapPass::Split &x, const CapPass::Split &y) { return x.s < y.s; });
  }
  return "";
}

// Whether edge e and run r leave the same singular vertex for two outline vertices (reversed:
// in opposite directions).
bool same_from_singular(const CapGraph &out, const CapEdge &e, const Run &r, bool &reversed) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const int c = e.v[size_t(i)], o = e.v[size_t(1 - i)], ro = r.vertex[size_t(1 - j)];
      if (c < 0 || c != r.vertex[size_t(j)] || !out.vertices[size_t(c)].singular || o == ro || o < 0 || ro < 0)
        continue;
      if (!out.vertices[size_t(o)].on_outline || !out.vertices[size_t(ro)].on_outline) continue;
      reversed = i != j;
      return true;
    }
  return false;
}

// Whether run r repeats an edge already made: the same ends (or a shallow-angle double trace
// from one singular point) and within a reconnection distance on average.
bool duplicates_an_edge(const CapPass &s, const Run &r) {
  const std::vector<Vec2> a = by_arc_length(r.poly, 15);
  bool dup = false;
  for (const CapEdge &e : s.out.edges) {
    const bool same = e.v[0] == r.vertex[0] && e.v[1] == r.vertex[1];
    bool rev = e.v[0] == r.vertex[1] && e.v[1] == r.vertex[0];
    const bool shallow = !same && !rev && same_from_singular(s.out, e, r, rev);
    if (!same && !rev && !shallow) continue;
    std::vector<Vec2> b = by_arc_length(e.poly, 15);
    if (rev) std::reverse(b.begin(), b.end());
    if (shallow) {
      // a and b both start at the singular point, or both end there.
      const bool at_start = (a.front() - b.front()).norm() < (a.back() - b.back()).norm();
      const Vec2 c = at_start ? a.front() : a.back(), da = (at_start ? a[2] : a[13]) - c,
                 db = (at_start ? b[2] : b[13]) - c;
      if (!(da.normalized().dot(db.normalized()) > std::cos(10.0 * kPi / 180.0))) continue;
    }
    double gap = 0;
    for (size_t k = 0; k < 16; ++k) gap += (a[k] - b[k]).norm() / 16.0;
    dup = dup || gap < s.reconnect;
  }
  return dup;
}

// Separatrix edges; a separatrix found twice (same ends, close) is kept once. So is one traced
// twice from its singular point to two nearby outline points (a shallow-angle double trace: 6
// degrees apart on an L with a hole): both leave the point within 10 degrees and stay within
// a reconnection distance of each other, where distinct separatrices of a point leave it 72
// degrees or more apart. Then the outline edges between consecutive outline vertices, along
// the outline's mesh edges.
std::string add_edges(CapPass &s) {
  for (const Run &r : s.runs) {
    if (r.vertex[0] == r.vertex[1] && poly_length(r.poly) < 2 * s.reconnect) continue;  // a stub
    if (duplicates_an_edge(s, r)) continue;
    CapEdge e;
    e.v = r.vertex;
    e.poly = r.poly;
    s.out.edges.push_back(std::move(e));
  }
  const std::string crossing_why = split_crossings(s.out, s.hex_size, s.cap);
  if (!crossing_why.empty()) return crossing_why;
  for (size_t l = 0; l < s.splits.size(); ++l) {
    const auto &sp = s.splits[l];
    const auto &pts = s.outline.loops[l];
    const double n = double(pts.size());
    for (size_t k = 0; k < sp.size(); ++k) {
      const CapPass::Split &a = sp[k], &b = sp[(k + 1) % sp.size()];
      double sb = b.s;
      if (sb <= a.s) sb += n;  // wraps (or a single vertex: the whole loop)
      CapEdge e;
      e.v = {{a.vertex, b.vertex}};
      e.outline = true;
      e.poly.push_back(s.out.vertices[size_t(a.vertex)].p);
      for (double i = std::floor(a.s) + 1; i < sb - 1e-9; i += 1.0)
        if (i > a.s + 1e-9) e.poly.push_back(pts[size_t(std::fmod(i, n))]);
      e.poly.push_back(s.out.vertices[size_t(b.vertex)].p);
      s.out.edges.push_back(std::move(e));
    }
  }
  return "";
}

// Half-edges around each vertex, counter-clockwise by their direction a little way out: the
// direction of each half-edge (angle) and, per vertex, its outgoing half-edges (around).
void order_half_edges(CapPass &s, std::vector<double> &angle, std::vector<std::vector<int>> &around) {
  const int nh = int(2 * s.out.edges.size());
  angle.assign(static_cast<size_t>(nh), 0.0);
  around.assign(s.out.vertices.size(), {});
  for (int h = 0; h < nh; ++h) {
    const std::vector<Vec2> p = half_poly(s.out, h);
    const double reach = std::min(0.5 * s.hex_size, 0.4 * poly_length(p));
    Vec2 dir = p.back() - p.front();
    double arc = 0;
    for (size_t i = 1; i < p.size(); ++i) {
      arc += (p[i] - p[i - 1]).norm();
      if (arc >= reach) {
        dir = p[i] - p.front();
        break;
      }
    }
    angle[size_t(h)] = std::atan2(dir.y(), dir.x());
    around[size_t(half_tail(s.out, h))].push_back(h);
  }
  for (size_t v = 0; v < around.size(); ++v) {
    auto &a = around[v];
    std::sort(a.begin(), a.end(), [&](int x, int y) { return angle[size_t(x)] < angle[size_t(y)]; });
    s.out.vertices[v].degree = int(a.size());
  }
}

// Corners of face f: forced where 3 or more sides meet or at a singular point, else where the
// face turns by more than 45 degrees (interior angle below 135).
std::vector<size_t> face_corners(const CapGraph &out, const CapFace &f, const std::vector<double> &angle) {
  const size_t k = f.half_edges.size();
  std::vector<size_t> corners;
  for (size_t i = 0; i < k; ++i) {
    const int hout = f.half_edges[i], hin = f.half_edges[(i + k - 1) % k];
    const CapVertex &v = out.vertices[size_t(half_tail(out, hout))];
    double interior = std::fmod(angle[size_t(hin ^ 1)] - angle[size_t(hout)] + 4 * kPi, 2 * kPi);
    if (interior < 1e-9) interior = 2 * kPi;
    if (v.degree >= 3 || v.singular || interior < 135.0 * kPi / 180.0) corners.push_back(i);
  }
  return corners;
}

// The faces of the planar graph inside the outline, each a 2D block when it has 4 corners;
// else the first without them refuses (planned for a midpoint split in a first pass).
std::string trace_faces(CapPass &s) {
  CapGraph &out = s.out;
  const int cap = s.cap;
  DisjointSets<> components(out.vertices.size());
  auto find = [&](int x) { return components.find(x); };
  for (const CapEdge &e : out.edges) components.unite(e.v[0], e.v[1]);
  for (size_t v = 0; v < out.vertices.size(); ++v)
    if (find(int(v)) != find(0)) return "the block structure of cap " + std::to_string(cap) + " is not connected";
  std::vector<double> angle;
  std::vector<std::vector<int>> around;
  order_half_edges(s, angle, around);
  const int nh = int(2 * out.edges.size());
  // next(h): at the head, the outgoing half-edge just clockwise of the twin.
  auto next = [&](int h) {
    const auto &a = around[size_t(half_head(out, h))];
    const size_t i = size_t(std::find(a.begin(), a.end(), h ^ 1) - a.begin());
    return a[(i + a.size() - 1) % a.size()];
  };
  std::vector<char> seen(size_t(nh), 0);
  std::string bad_face;  // the first face without 4 corners
  std::vector<CapFace> all_faces;
  std::vector<std::vector<size_t>> all_corners;
  for (int h0 = 0; h0 < nh; ++h0) {
    if (seen[size_t(h0)]) continue;
    CapFace f;
    bool inside = true;
    int h = h0;
    do {
      seen[size_t(h)] = 1;
      f.half_edges.push_back(h);
      inside = inside && !(out.edges[size_t(h / 2)].outline && h % 2 == 1);
      h = next(h);
    } while (h != h0 && int(f.half_edges.size()) <= nh);
    if (h != h0) return "the block structure of cap " + std::to_string(cap) + " is not a planar graph";
    if (!inside) continue;
    const std::vector<size_t> corners = face_corners(out, f, angle);
    if (corners.size() != 4 && bad_face.empty()) {
      const Vec2 c = out.vertices[size_t(half_tail(out, f.half_edges[0]))].p;
      bad_face = "2D block " + std::to_string(all_faces.size()) + " of cap " + std::to_string(cap) + " (near (" +
                 std::to_string(c.x()) + ", " + std::to_string(c.y()) + ")) has " + std::to_string(corners.size()) +
                 " corners, not 4";
    }
    all_faces.push_back(f);
    all_corners.push_back(corners);
    if (corners.size() != 4) continue;
    for (int c = 0; c < 4; ++c) f.corner[size_t(c)] = int(corners[size_t(c)]);
    out.faces.push_back(std::move(f));
  }
  if (!bad_face.empty()) {
    if (s.plan) {
      const std::string why = plan_midpoint_split(out, all_faces, all_corners, s.hex_size, *s.plan);
      if (!why.empty()) return bad_face + "; no midpoint split: " + why;
    }
    return bad_face;
  }
  return "";
}

// One construction of the cap graph. With `split` (the second pass), its centres join the
// vertices and its spokes the separatrices, after the cuts and the concave continuations (so
// that those are the first pass's). With `plan` (the first pass of a split), faces that do
// not have 4 corners are planned for the midpoint split rather than refused at once.
std::string build_pass(const TetMesh &mesh, const SingularityGraph &graph, const Extrusion &ex, int cap,
                       double reconnect, double hex_size, const std::vector<char> &skip_points,
                       const MidpointSplit *split, MidpointSplit *plan, CapGraph &out) {
  out = CapGraph();
  CapPass s(mesh, graph, ex, cap, reconnect, hex_size, skip_points, split, plan, out);
  s.level = cap ? ex.height : 0.0;
  // Singular points are exact; separatrix points less so: a line traced from both ends is the
  // blend of two traces, which cuts the cap-to-side turn a little above the cap.
  s.point_tol = 1e-3 * mesh.bbox_diagonal;
  s.line_tol = 0.25 * hex_size;
  trace_outline(s);
  add_singular_vertices(s);
  std::string why = collect_runs(s);
  if (!why.empty()) return why;
  restore_lost_separatrices(out.vertices, s.outline, reconnect, s.runs);
  why = link_holes(s);
  if (!why.empty()) return why;
  continue_concave_corners(s.outline, s.sharp_spots, mesh.bbox_diagonal, s.runs);
  if (split)
    for (Run r : split->spokes) {
      for (int e = 0; e < 2; ++e)
        if (r.vertex[size_t(e)] >= 0) r.vertex[size_t(e)] += s.first_centre;
        else s.outline.nearest(r.poly[e ? r.poly.size() - 1 : 0], r.spot[size_t(e)]);
      s.runs.push_back(std::move(r));
    }
  why = add_outline_vertices(s);
  if (why.empty()) why = add_edges(s);
  if (why.empty()) why = trace_faces(s);
  if (!why.empty()) return why;
  if (out.faces.empty()) return "cap " + std::to_string(cap) + " has no 2D block";
  // A singular point missing a separatrix (lost in tracing) would merge two blocks.
  for (const CapVertex &v : out.vertices)
    if (v.singular && v.degree != v.valence)
      return "on cap " + std::to_string(cap) + " the singular point at (" + std::to_string(v.p.x()) + ", " +
             std::to_string(v.p.y()) + ") of valence " + std::to_string(v.valence) + " has " + std::to_string(v.degree) +
             " separatrices";
  return "";
}

}  // namespace

std::string build_cap_graph(const TetMesh &mesh, const SingularityGraph &graph, const Extrusion &ex, int cap,
                            double reconnect, double hex_size, const std::vector<char> &skip_points,
                            bool midpoint_split, CapGraph &out) {
  MidpointSplit split;
  const std::string why =
      build_pass(mesh, graph, ex, cap, reconnect, hex_size, skip_points, nullptr, midpoint_split ? &split : nullptr, out);
  if (why.empty() || split.centres.empty()) return why;
  const std::string again = build_pass(mesh, graph, ex, cap, reconnect, hex_size, skip_points, &split, nullptr, out);
  return again.empty() ? "" : why + "; split at side midpoints: " + again;
}

}  // namespace hb
