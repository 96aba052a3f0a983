// Coarsening by a maximal independent set, and the restriction and prolongation of frames
// (see the header).
#include "smooth/coarse_level.h"

#include <algorithm>

#include "core/error.h"
#include "smooth/frame_parametrization.h"

namespace hb {

namespace {

// The other end of edge e at node v.
Index other_end(const TetMesh &m, Index e, Index v) { return m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]; }

// Greedy independent set, corners first: the fixed frames are the boundary condition of every
// coarse problem, so as many of them as independence allows are kept.
std::vector<char> independent_set(const TetMesh &fine) {
  const Index n = fine.num_nodes();
  std::vector<char> kept(n, 0), blocked(n, 0);
  for (NodeKind kind : {NodeKind::Corner, NodeKind::Curve, NodeKind::Surface, NodeKind::Inner})
    for (Index v = 0; v < n; ++v) {
      if (fine.node_kind[v] != kind || blocked[v]) continue;
      kept[v] = 1;
      for (Index k = fine.node_edge_offsets[v]; k < fine.node_edge_offsets[v + 1]; ++k)
        blocked[other_end(fine, fine.node_edges[k], v)] = 1;
    }
  return kept;
}

// Edges sorted and unique, then the node -> edge adjacency in ascending edge ids (as TetMesh
// requires).
void finish_graph(TetMesh &g, std::vector<std::array<Index, 2>> edges) {
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const Index n = Index(g.node_kind.size());
  g.node_edge_offsets.assign(n + 1, 0);
  for (const auto &e : edges) {
    ++g.node_edge_offsets[e[0] + 1];
    ++g.node_edge_offsets[e[1] + 1];
  }
  for (Index v = 0; v < n; ++v) g.node_edge_offsets[v + 1] += g.node_edge_offsets[v];
  g.node_edges.resize(g.node_edge_offsets[n]);
  std::vector<Index> fill(g.node_edge_offsets.begin(), g.node_edge_offsets.end() - 1);
  for (Index e = 0; e < Index(edges.size()); ++e)
    for (Index v : edges[e]) g.node_edges[fill[v]++] = e;
  g.edges = std::move(edges);
}

// Weighted mean of the given neighbours of v (weights 1 / length), matched through G.
Quat neighbour_mean(const TetMesh &fine, Index v, const FrameField &frames, const std::vector<char> *only,
                    std::vector<Quat> &q, std::vector<double> &w) {
  q.clear();
  w.clear();
  for (Index k = fine.node_edge_offsets[v]; k < fine.node_edge_offsets[v + 1]; ++k) {
    const Index u = other_end(fine, fine.node_edges[k], v);
    if (only && !(*only)[u]) continue;
    q.push_back(frames[u]);
    w.push_back(1.0 / std::max(1e-300, (fine.points[u] - fine.points[v]).norm()));
  }
  return interpolate_frames(q.data(), w.data(), int(q.size()));
}

}  // namespace

CoarseLevel coarsen(const TetMesh &fine) {
  const Index n = fine.num_nodes();
  if (Index(fine.node_edge_offsets.size()) != n + 1 || Index(fine.node_kind.size()) != n)
    fail(Status::InvalidArgument, "smooth: the node graph to coarsen is inconsistent");
  const std::vector<char> kept = independent_set(fine);
  CoarseLevel level;
  level.coarse_node.assign(n, -1);
  for (Index v = 0; v < n; ++v)
    if (kept[v]) {
      level.coarse_node[v] = Index(level.fine_node.size());
      level.fine_node.push_back(v);
    }
  // Aggregate of every node: itself when kept, else its nearest kept neighbour.
  std::vector<Index> aggregate(n, -1);
  for (Index v = 0; v < n; ++v) {
    if (kept[v]) {
      aggregate[v] = level.coarse_node[v];
      continue;
    }
    double best = 1e300;
    for (Index k = fine.node_edge_offsets[v]; k < fine.node_edge_offsets[v + 1]; ++k) {
      const Index u = other_end(fine, fine.node_edges[k], v);
      const double d = (fine.points[u] - fine.points[v]).squaredNorm();
      if (kept[u] && (d < best || (d == best && level.coarse_node[u] < aggregate[v]))) {
        best = d;
        aggregate[v] = level.coarse_node[u];
      }
    }
  }
  TetMesh &g = level.graph;
  const Index nc = Index(level.fine_node.size());
  g.points.resize(nc);
  g.node_kind.resize(nc);
  g.node_normal.assign(nc, Vec3::Zero());
  for (Index c = 0; c < nc; ++c) {
    const Index v = level.fine_node[c];
    g.points[c] = fine.points[v];
    g.node_kind[c] = fine.node_kind[v];
    if (v < Index(fine.node_normal.size())) g.node_normal[c] = fine.node_normal[v];
  }
  std::vector<std::array<Index, 2>> edges;
  edges.reserve(fine.edges.size() / 2);
  for (const auto &e : fine.edges) {
    const Index a = aggregate[e[0]], b = aggregate[e[1]];
    // An isolated node (no edge, hence no kept neighbour) is kept itself: a and b are >= 0.
    if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
  }
  finish_graph(g, std::move(edges));
  return level;
}

FrameField restrict_field(const CoarseLevel &level, const FrameField &fine) {
  FrameField out(level.fine_node.size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = fine[level.fine_node[c]];
  return out;
}

FrameField prolong_field(const TetMesh &fine, const CoarseLevel &level, const FrameField &coarse,
                         const FrameField &fine_initial, bool smooth_surface_nodes, int sweeps) {
  const Index n = fine.num_nodes();
  std::vector<char> known(n, 0), is_free(n, 0);
  const auto constrained = [&](Index v, const Quat &q) {
    return fine.node_kind[v] == NodeKind::Surface ? from_matrix(surface_basis(q, fine.node_normal[v])) : q;
  };
  FrameField out(fine_initial);
  for (Index v = 0; v < n; ++v) {
    is_free[v] = node_variables(fine, v, smooth_surface_nodes) != NodeVariables::Fixed;
    known[v] = !is_free[v] || level.coarse_node[v] >= 0;
    // Kept surface frames are snapped too: the coarse solve keeps their normal axis, but only to
    // round-off, and a caller may hand in any coarse field.
    if (is_free[v] && level.coarse_node[v] >= 0) out[v] = constrained(v, coarse[level.coarse_node[v]]);
  }
  std::vector<Quat> q;
  std::vector<double> w;
  // First the mean of the known neighbours (a dropped node has a kept one), then Jacobi sweeps
  // over all neighbours; each pass reads the previous one only, so the order does not matter.
  for (int pass = 0; pass <= std::max(0, sweeps); ++pass) {
    FrameField next(out);
    for (Index v = 0; v < n; ++v) {
      if (!is_free[v] || level.coarse_node[v] >= 0) continue;
      if (fine.node_edge_offsets[v] == fine.node_edge_offsets[v + 1]) continue;
      next[v] = constrained(v, neighbour_mean(fine, v, out, pass == 0 ? &known : nullptr, q, w));
    }
    out.swap(next);
  }
  return out;
}

}  // namespace hb
