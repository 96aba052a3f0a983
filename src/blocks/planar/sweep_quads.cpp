#include "blocks/planar/sweep_quads.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <map>

#include "blocks/hexing/curvature_intervals.h"
#include "blocks/kernels/coons_patch.h"
#include "blocks/planar/sweep_cap_internal.h"
#include "blocks/hexing/winslow_grid.h"
#include "core/checked_size.h"
#include "core/clamped_count.h"
#include "core/disjoint_sets.h"

namespace hb {

namespace {
constexpr const char *kSmallHexSize = "the hex size is too small for this part: choose a larger one";
}  // namespace

using namespace cap_detail;  // poly_length, by_arc_length, cross2

double quad_quality(const std::array<Vec2, 4> &x) {
  double worst = 1.0;
  for (int c = 0; c < 4; ++c) {
    const Vec2 a = x[size_t((c + 1) % 4)] - x[size_t(c)], b = x[size_t((c + 3) % 4)] - x[size_t(c)];
    if (!(a.norm() > 0 && b.norm() > 0)) return -1.0;
    worst = std::min(worst, cross2(a.normalized(), b.normalized()));
  }
  return worst;
}

namespace {

// A side of a 2D block: its half-edges between two consecutive corners.
struct Side {
  std::vector<int> half_edges;
};

// The interval classes of the cap graph's edges: a side's edges and opposite sides share one.
struct CapSides {
  std::vector<std::array<Side, 4>> sides;  // per face
  DisjointSets<> classes;
  std::map<int, std::pair<double, int>> class_len;  // root -> (longest side length, intervals for turning)
  explicit CapSides(size_t num_edges) : classes(num_edges) {}
  int root(const Side &s) { return classes.find(s.half_edges.front() / 2); }
};

std::vector<Vec2> side_poly(const CapGraph &g, const Side &s) {
  std::vector<Vec2> p;
  for (int h : s.half_edges) {
    std::vector<Vec2> q = half_poly(g, h);
    p.insert(p.end(), q.begin() + (p.empty() ? 0 : 1), q.end());
  }
  return p;
}

// Every face's 4 sides, and the classes they make.
std::string collect_sides(const CapGraph &g, CapSides &cs) {
  cs.sides.resize(g.faces.size());
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const CapFace &face = g.faces[f];
    const size_t k = face.half_edges.size();
    for (int s = 0; s < 4; ++s) {
      size_t i = size_t(face.corner[size_t(s)]);
      const size_t end = size_t(face.corner[size_t((s + 1) % 4)]);
      do {
        cs.sides[f][size_t(s)].half_edges.push_back(face.half_edges[i]);
        i = (i + 1) % k;
      } while (i != end);
      const auto &he = cs.sides[f][size_t(s)].half_edges;
      // A side of several edges passes degree-2 vertices, which only the outline has.
      if (he.size() > 1)
        for (int h : he)
          if (!g.edges[size_t(h / 2)].outline) return "a 2D block side runs through a vertex that is not a corner";
      for (int h : he) cs.classes.unite(h / 2, he.front() / 2);
    }
  }
  // Opposite sides: one interval class.
  for (const auto &fs : cs.sides) {
    cs.classes.unite(fs[0].half_edges.front() / 2, fs[2].half_edges.front() / 2);
    cs.classes.unite(fs[1].half_edges.front() / 2, fs[3].half_edges.front() / 2);
  }
  return "";
}

// Per class the longest side sets the count, not the mean: an outline arc paired with a
// shorter separatrix (the O-grid's outer blocks) keeps intervals of about the hex size, so the
// swept side surface is as fine as the tet mesh's (volume within 1% on a coarse cylinder). A
// curved outline side also needs as many intervals as its turning asks for
// (curvature_intervals.h): the swept side surface's quads are chords of the side.
void class_lengths(const CapGraph &g, double hex_size, double max_turn, CapSides &cs) {
  for (const auto &fs : cs.sides)
    for (const Side &s : fs) {
      auto &c = cs.class_len[cs.root(s)];
      // A curved outline side is divided at least as finely as the tet mesh divides it: the
      // hexes' chords then lose no more volume than the tets' chords do. Like the turning, this
      // holds the chords' volume loss: with the curvature bound off (max_turn 0, the user asked
      // for the hex size alone) neither applies.
      const std::vector<Vec2> p = side_poly(g, s);
      const double len = poly_length(p);
      double need = len;
      const bool outline = g.edges[size_t(s.half_edges.front() / 2)].outline;
      if (max_turn > 0 && outline && p.size() > 2 && (p.back() - p.front()).norm() < 0.999 * len)
        need = len * hex_size / std::min(hex_size, len / double(p.size() - 1));
      c.first = std::max(c.first, need);
      c.second = std::max({1, c.second, outline ? curvature_intervals(p, hex_size, max_turn) : 1});
    }
}

// The quad mesh's nodes as they are made: graph vertices, then per side its inner points, then
// block interiors.
struct QuadNodes {
  const CapGraph &g;
  CapQuadMesh &out;
  std::vector<int> vertex_node;
  std::map<int, std::vector<int>> edge_nodes;  // single-edge sides, nodes along v[0] -> v[1]

  int add_node(const Vec2 &p, bool outline, bool sharp, bool side) {
    out.nodes.push_back(p);
    out.on_outline.push_back(outline);
    out.sharp.push_back(sharp);
    out.on_side.push_back(side);
    return int(out.nodes.size() - 1);
  }
  void add_vertices() {
    vertex_node.resize(g.vertices.size());
    for (size_t v = 0; v < g.vertices.size(); ++v)
      vertex_node[v] = add_node(g.vertices[v].p, g.vertices[v].on_outline, g.vertices[v].sharp, true);
  }
  // The count + 1 nodes of side s, made once per edge; empty when an edge already has another
  // count.
  std::vector<int> side_nodes(const Side &s, int count) {
    const int h0 = s.half_edges.front();
    const bool outline = g.edges[size_t(h0 / 2)].outline;
    if (s.half_edges.size() == 1) {
      auto it = edge_nodes.find(h0 / 2);
      if (it == edge_nodes.end()) {
        const CapEdge &e = g.edges[size_t(h0 / 2)];
        const std::vector<Vec2> p = by_arc_length(e.poly, count);
        std::vector<int> ids{vertex_node[size_t(e.v[0])]};
        for (int i = 1; i < count; ++i) ids.push_back(add_node(p[size_t(i)], outline, false, true));
        ids.push_back(vertex_node[size_t(e.v[1])]);
        it = edge_nodes.emplace(h0 / 2, ids).first;
        if (outline) ++out.num_outline_sides;
        else ++out.num_inner_sides;
      }
      std::vector<int> ids = it->second;
      if (int(ids.size()) != count + 1) return std::vector<int>();  // inconsistent counts
      if (h0 % 2) std::reverse(ids.begin(), ids.end());
      return ids;
    }
    // Several outline edges: this face is their only user.
    const std::vector<Vec2> p = by_arc_length(side_poly(g, s), count);
    std::vector<int> ids{vertex_node[size_t(half_tail(g, h0))]};
    for (int i = 1; i < count; ++i) ids.push_back(add_node(p[size_t(i)], true, false, true));
    ids.push_back(vertex_node[size_t(half_head(g, s.half_edges.back()))]);
    ++out.num_outline_sides;
    return ids;
  }
};

// The n x m grid of face f from its sides' nodes (b, r, t, l): Coons interpolation, or where a
// strongly concave side makes it fold, Winslow's grid (the inverse harmonic map,
// winslow_grid.h) with the same sides if its worst quad is better.
void grid_face(QuadNodes &qn, size_t f, int n, int m, const std::vector<int> &b, const std::vector<int> &r,
               const std::vector<int> &t, const std::vector<int> &l) {
  CapQuadMesh &out = qn.out;
  // grid(i, j): bottom j = 0 (b), right i = n (r), top j = m (t reversed), left i = 0 (l reversed).
  std::vector<int> grid(checked_size({n + 1, m + 1}, sizeof(int) + 2 * sizeof(Vec2), "a 2D block's nodes", kSmallHexSize),
                        -1);
  auto at = [&](int i, int j) -> int & { return grid[size_t(j * (n + 1) + i)]; };
  for (int i = 0; i <= n; ++i) {
    at(i, 0) = b[size_t(i)];
    at(i, m) = t[size_t(n - i)];
  }
  for (int j = 0; j <= m; ++j) {
    at(n, j) = r[size_t(j)];
    at(0, j) = l[size_t(m - j)];
  }
  auto P = [&](int i, int j) { return out.nodes[size_t(at(i, j))]; };
  for (int j = 1; j < m; ++j)
    for (int i = 1; i < n; ++i) {
      const double u = double(i) / n, v = double(j) / m;
      const Vec2 p = coons_patch(u, v, P(i, 0), P(i, m), P(0, j), P(n, j), P(0, 0), P(n, 0), P(n, m), P(0, m));
      at(i, j) = qn.add_node(p, false, false, false);
    }
  Grid2 block;
  block.n = n;
  block.m = m;
  block.x.resize(size_t((n + 1) * (m + 1)));
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) block.at(i, j) = P(i, j);
  if (winslow_where_folded(block))
    for (int j = 1; j < m; ++j)
      for (int i = 1; i < n; ++i) out.nodes[size_t(at(i, j))] = block.at(i, j);
  out.face_corners.push_back({{at(0, 0), at(n, 0), at(n, m), at(0, m)}});
  out.face_counts.push_back({{n, m}});
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      out.quads.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
      out.quad_face.push_back(int(f));
    }
}

// Laplacian smoothing of the nodes inside the cap that are not graph vertices (block
// interiors and the inner block sides: the traced separatrices are approximate, and the
// shared nodes keep the mesh conforming wherever they move); the outline and the corners
// stay. A move is kept only if the worst quad around the node does not get worse, so the
// minimum quality never drops.
void smooth_cap_quads(size_t num_vertices, CapQuadMesh &out) {
  std::vector<std::vector<int>> node_quads(out.nodes.size()), nbrs(out.nodes.size());
  for (size_t q = 0; q < out.quads.size(); ++q)
    for (int c = 0; c < 4; ++c) {
      const int v = out.quads[q][size_t(c)];
      node_quads[size_t(v)].push_back(int(q));
      nbrs[size_t(v)].push_back(out.quads[q][size_t((c + 1) % 4)]);
    }
  auto quality = [&](size_t q) {
    std::array<Vec2, 4> x;
    for (int c = 0; c < 4; ++c) x[size_t(c)] = out.nodes[size_t(out.quads[q][size_t(c)])];
    return quad_quality(x);
  };
  auto worst_around = [&](size_t v) {
    double w = 1.0;
    for (int q : node_quads[v]) w = std::min(w, quality(size_t(q)));
    return w;
  };
  auto global_min = [&]() {
    double w = 1.0;
    for (size_t q = 0; q < out.quads.size(); ++q) w = std::min(w, quality(q));
    return w;
  };
  out.min_quality_unsmoothed = global_min();
  for (int it = 0; it < 20; ++it)
    for (size_t v = 0; v < out.nodes.size(); ++v) {
      if (v < num_vertices || out.on_outline[v] || nbrs[v].empty()) continue;
      Vec2 c = Vec2::Zero();
      for (int w : nbrs[v]) c += out.nodes[size_t(w)];
      c /= double(nbrs[v].size());
      const Vec2 old = out.nodes[v];
      const double before = worst_around(v);
      out.nodes[v] = c;
      if (worst_around(v) < before) out.nodes[v] = old;
    }
  out.min_quality = global_min();
}

// Outline vertices that are no block corner (a turn of the outline below the corner angle)
// are skipped by the arc-length points of their side: drop such unused nodes.
void drop_unused_nodes(CapQuadMesh &out) {
  std::vector<int> renum(out.nodes.size(), -1);
  for (const auto &q : out.quads)
    for (int v : q) renum[size_t(v)] = 0;
  int used = 0;
  for (size_t v = 0; v < renum.size(); ++v)
    if (renum[v] == 0) {
      renum[v] = used;
      out.nodes[size_t(used)] = out.nodes[v];
      out.on_outline[size_t(used)] = out.on_outline[v];
      out.sharp[size_t(used)] = out.sharp[v];
      out.on_side[size_t(used)] = out.on_side[v];
      ++used;
    }
  out.nodes.resize(size_t(used));
  out.on_outline.resize(size_t(used));
  out.sharp.resize(size_t(used));
  out.on_side.resize(size_t(used));
  for (auto &q : out.quads)
    for (int &v : q) v = renum[size_t(v)];
  for (auto &q : out.face_corners)
    for (int &v : q) v = renum[size_t(v)];
}

}  // namespace

std::string build_cap_quads(const CapGraph &g, double hex_size, double max_turn, CapQuadMesh &out) {
  out = CapQuadMesh();
  CapSides cs(g.edges.size());
  const std::string why = collect_sides(g, cs);
  if (!why.empty()) return why;
  class_lengths(g, hex_size, max_turn, cs);
  auto count_of = [&](const Side &s) {
    const auto &c = cs.class_len[cs.root(s)];
    return std::max(c.second, clamped_count(std::round(c.first / hex_size), 0));
  };
  QuadNodes qn{g, out, {}, {}};
  qn.add_vertices();
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const auto &fs = cs.sides[f];
    const int n = count_of(fs[0]), m = count_of(fs[1]);
    if (count_of(fs[2]) != n || count_of(fs[3]) != m) return "interval counts of 2D block " + std::to_string(f) + " do not match";
    const std::vector<int> b = qn.side_nodes(fs[0], n), r = qn.side_nodes(fs[1], m), t = qn.side_nodes(fs[2], n),
                           l = qn.side_nodes(fs[3], m);
    if (b.empty() || r.empty() || t.empty() || l.empty()) return "a shared side of 2D block " + std::to_string(f) + " has two counts";
    grid_face(qn, f, n, m, b, r, t, l);
  }
  smooth_cap_quads(g.vertices.size(), out);
  drop_unused_nodes(out);
  return "";
}

}  // namespace hb
