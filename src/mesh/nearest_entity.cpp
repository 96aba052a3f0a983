// Nearest boundary entity of a point (see nearest_entity.h).
//
// Search: a SpatialGrid over the centres of the elements (boundary triangles, feature edges,
// corner nodes). The element whose centre is nearest gives an upper bound d on the distance;
// any element closer than d has its centre within d + R of the point, R the largest distance
// from an element's centre to its vertices, so one ball query of that radius finds the exact
// nearest element. The queries come from the boundary (hex nodes on surfaces and curves), where
// d is about zero and the ball holds a few elements.
#include "mesh/nearest_entity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_internal.h"
#include "mesh/spatial_grid.h"

namespace hb {

namespace {

// Elements given by their centre and reach; distance2(i, q) is the exact squared distance.
class NearestElement {
 public:
  NearestElement(const std::vector<Vec3> &centres, const std::vector<double> &reach) {
    double sum = 0.0;
    for (double r : reach) {
      max_reach_ = std::max(max_reach_, r);
      sum += r;
    }
    // Cells about two elements wide: the centres lie on a surface (or a curve), not in a
    // volume, so the grid's default sizing (points filling the box) would make cells too big.
    const double mean = reach.empty() ? 0.0 : sum / double(reach.size());
    grid_.build(centres, mean > 0 ? 4.0 * mean : 0.0);
  }

  template <class Distance2>
  Index nearest(const Vec3 &q, Distance2 distance2) const {
    const Index first = grid_.nearest(q);
    if (first < 0) return -1;
    Index best = first;
    double best_d2 = distance2(first, q);
    grid_.for_each_in_ball(q, std::sqrt(best_d2) + max_reach_, [&](Index i, double) {
      const double d2 = distance2(i, q);
      if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
        best = i;
        best_d2 = d2;
      }
    });
    return best;
  }

 private:
  SpatialGrid grid_;
  double max_reach_ = 0.0;
};

// Surface tags from node tags alone (no tagged triangles) are CAD tags unless the engine fell
// back to the feature angle (node tags leaving a triangle undecided): then every dimension-2
// node's tag would no longer match the surface of its triangles.
bool node_tags_decided_surfaces(const TetMesh &m, const MeshInput &in) {
  for (size_t v = 0; v < m.points.size(); ++v) {
    if (in.node_dim[v] != 2) continue;
    for (Index k = m.node_btri_offsets[v]; k < m.node_btri_offsets[v + 1]; ++k) {
      const Index s = m.boundary_tri_surface[size_t(m.node_btris[size_t(k)])];
      if (m.surface_cad_tag[size_t(s)] != in.node_tag[v]) return false;
    }
  }
  return true;
}

}  // namespace

CadTagsKnown cad_tags_known(const TetMesh &m, const MeshInput &in) {
  CadTagsKnown k;
  const bool nodes = in.has_classification() && in.node_dim.size() == m.points.size() &&
                     in.node_tag.size() == m.points.size();
  k.surfaces = !in.tri.empty() || (nodes && node_tags_decided_surfaces(m, in));
  k.curves = nodes;
  k.corners = nodes;
  return k;
}

std::vector<int32_t> nearest_entity_tags(const TetMesh &m, const MeshInput &in,
                                         const std::vector<Vec3> &points,
                                         const std::vector<EntityDim> &dims, int num_threads) {
  if (points.size() != dims.size())
    fail(Status::InvalidArgument, "nearest_entity_tags: " + std::to_string(points.size()) + " points and " +
                                      std::to_string(dims.size()) + " entity dimensions");
  std::vector<int32_t> tags(points.size(), -1);
  const CadTagsKnown known = cad_tags_known(m, in);
  if (!known.surfaces && !known.curves && !known.corners) return tags;

  // Boundary triangles.
  const size_t nb = m.boundary_tris.size();
  std::vector<Vec3> centre(nb);
  std::vector<double> reach(nb, 0.0);
  for (size_t t = 0; t < nb; ++t) {
    const auto &tri = m.boundary_tris[t];
    centre[t] = (m.points[size_t(tri[0])] + m.points[size_t(tri[1])] + m.points[size_t(tri[2])]) / 3.0;
    for (Index v : tri) reach[t] = std::max(reach[t], (m.points[size_t(v)] - centre[t]).norm());
  }
  const NearestElement triangles(known.surfaces ? centre : std::vector<Vec3>(), reach);

  // Feature edges (seams are not among them: the engine drops those).
  std::vector<Index> feature;
  for (size_t e = 0; e < m.edges.size(); ++e)
    if (m.edge_curve[e] >= 0) feature.push_back(Index(e));
  centre.assign(feature.size(), Vec3::Zero());
  reach.assign(feature.size(), 0.0);
  for (size_t i = 0; i < feature.size(); ++i) {
    const auto &e = m.edges[size_t(feature[i])];
    centre[i] = 0.5 * (m.points[size_t(e[0])] + m.points[size_t(e[1])]);
    reach[i] = 0.5 * (m.points[size_t(e[1])] - m.points[size_t(e[0])]).norm();
  }
  const NearestElement segments(known.curves ? centre : std::vector<Vec3>(), reach);

  // Corner nodes.
  centre.assign(m.corner_nodes.size(), Vec3::Zero());
  for (size_t i = 0; i < m.corner_nodes.size(); ++i) centre[i] = m.points[size_t(m.corner_nodes[i])];
  reach.assign(m.corner_nodes.size(), 0.0);
  const NearestElement corners(known.corners ? centre : std::vector<Vec3>(), reach);

  auto tri_d2 = [&](Index t, const Vec3 &q) {
    const auto &tri = m.boundary_tris[size_t(t)];
    return detail::point_triangle_distance2(q, m.points[size_t(tri[0])], m.points[size_t(tri[1])],
                                            m.points[size_t(tri[2])]);
  };
  auto seg_d2 = [&](Index i, const Vec3 &q) {
    const auto &e = m.edges[size_t(feature[size_t(i)])];
    return (closest_point_on_segment(q, m.points[size_t(e[0])], m.points[size_t(e[1])]) - q).squaredNorm();
  };
  auto node_d2 = [&](Index i, const Vec3 &q) { return (m.points[size_t(m.corner_nodes[size_t(i)])] - q).squaredNorm(); };

  const int64_t n = int64_t(points.size());
  const int threads = resolve_threads(num_threads);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (int64_t i = 0; i < n; ++i) {
    const Vec3 &q = points[size_t(i)];
    switch (dims[size_t(i)]) {
      case EntityDim::Surface: {
        const Index t = triangles.nearest(q, tri_d2);
        if (t >= 0) tags[size_t(i)] = m.surface_cad_tag[size_t(m.boundary_tri_surface[size_t(t)])];
        break;
      }
      case EntityDim::Curve: {
        const Index s = segments.nearest(q, seg_d2);
        if (s >= 0) tags[size_t(i)] = m.curve_cad_tag[size_t(m.edge_curve[size_t(feature[size_t(s)])])];
        break;
      }
      case EntityDim::Corner: {
        const Index c = corners.nearest(q, node_d2);
        const size_t v = c >= 0 ? size_t(m.corner_nodes[size_t(c)]) : 0;
        if (c >= 0 && in.node_dim[v] == 0) tags[size_t(i)] = in.node_tag[v];
        break;
      }
      case EntityDim::None:
        break;
    }
  }
  return tags;
}

}  // namespace hb
