#include "blocks/structure/feature_fidelity.h"

#include <algorithm>
#include <map>

#include "blocks/structure/hex_topology.h"
#include "mesh/closest_point.h"
#include "mesh/spatial_grid.h"

namespace hb {

namespace {

// The edges of the quads that lie in one hex only (the hex mesh's boundary), as node pairs.
std::vector<std::array<Index, 2>> boundary_edges(const BlockMeshResult &r) {
  std::map<std::array<Index, 4>, std::array<Index, 4>> once;  // sorted quad -> quad in order
  for (const auto &h : r.hexes)
    for (const auto &f : kHexFaces) {
      const std::array<Index, 4> quad{h[size_t(f[0])], h[size_t(f[1])], h[size_t(f[2])], h[size_t(f[3])]};
      std::array<Index, 4> key = quad;
      std::sort(key.begin(), key.end());
      const auto [it, added] = once.emplace(key, quad);
      if (!added) once.erase(it);
    }
  std::vector<std::array<Index, 2>> edges;
  for (const auto &kv : once)
    for (size_t k = 0; k < 4; ++k) {
      const Index a = kv.second[k], b = kv.second[(k + 1) % 4];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

FeatureFidelity feature_fidelity(const TetMesh &mesh, const BlockMeshResult &hexes) {
  FeatureFidelity f;
  if (hexes.nodes.empty()) return f;
  const SpatialGrid nodes(hexes.nodes);
  const double corner_tol = 1e-6 * mesh.bbox_diagonal;
  for (Index v : mesh.corner_nodes) {
    if (!mesh.node_sharp_corner[size_t(v)]) continue;
    ++f.corners;
    const Index near = nodes.nearest(mesh.points[size_t(v)]);
    f.corners_kept += near >= 0 && (hexes.nodes[size_t(near)] - mesh.points[size_t(v)]).norm() <= corner_tol;
  }
  // Boundary hex edges by their midpoints; a feature edge's midpoint is near one of them when
  // it is within half the longest such edge of that edge's midpoint.
  const std::vector<std::array<Index, 2>> edges = boundary_edges(hexes);
  std::vector<Vec3> mids;
  double longest = 0;
  for (const auto &e : edges) {
    const Vec3 &a = hexes.nodes[size_t(e[0])], &b = hexes.nodes[size_t(e[1])];
    mids.push_back(0.5 * (a + b));
    longest = std::max(longest, (b - a).norm());
  }
  const SpatialGrid edge_mids(mids, longest);
  const double tol = 0.15 * hexes.hex_size;
  const auto near_boundary_edge = [&](const Vec3 &p) {
    bool near = false;
    edge_mids.for_each_in_ball(p, 0.5 * longest + tol, [&](Index i, double) {
      const Vec3 &a = hexes.nodes[size_t(edges[size_t(i)][0])], &b = hexes.nodes[size_t(edges[size_t(i)][1])];
      near = near || (closest_point_on_segment(p, a, b) - p).norm() <= tol;
    });
    return near;
  };
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    if (mesh.edge_curve[size_t(e)] < 0) continue;
    ++f.feature_edges;
    const Vec3 &a = mesh.points[size_t(mesh.edges[size_t(e)][0])], &b = mesh.points[size_t(mesh.edges[size_t(e)][1])];
    f.feature_edges_kept += near_boundary_edge(0.75 * a + 0.25 * b) && near_boundary_edge(0.5 * (a + b)) &&
                            near_boundary_edge(0.25 * a + 0.75 * b);
  }
  return f;
}

}  // namespace hb
