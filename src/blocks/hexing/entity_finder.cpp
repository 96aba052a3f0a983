#include "blocks/hexing/entity_finder.h"

#include <numeric>

#include "blocks/structure/hex_topology.h"
#include "mesh/closest_point.h"

namespace hb {

namespace {

std::vector<Index> all_tris(const TetMesh &mesh) {
  std::vector<Index> t(mesh.boundary_tris.size());
  std::iota(t.begin(), t.end(), 0);
  return t;
}

}  // namespace

EntityFinder::EntityFinder(const TetMesh &mesh) : mesh_(mesh), facets_(mesh, all_tris(mesh)) {
  for (Index e = 0; e < mesh.num_edges(); ++e)
    if (mesh.edge_curve[size_t(e)] >= 0) curve_edges_.push_back(e);
  for (Index v = 0; v < mesh.num_nodes(); ++v)
    if (mesh.node_kind[size_t(v)] == NodeKind::Corner) corner_nodes_.push_back(v);
}

EntityRef EntityFinder::surface_at(const Vec3 &p) const {
  Index tri;
  Vec3 bary;
  if (!facets_.nearest_facet(p, tri, bary)) return {};
  return {NodeKind::Surface, Index(mesh_.boundary_tri_surface[size_t(tri)])};
}

EntityRef EntityFinder::curve_at(const Vec3 &p) const {
  double best = 1e300;
  Index curve = -1;
  for (Index e : curve_edges_) {
    const Vec3 &a = mesh_.points[size_t(mesh_.edges[size_t(e)][0])], &b = mesh_.points[size_t(mesh_.edges[size_t(e)][1])];
    const double d = (closest_point_on_segment(p, a, b) - p).squaredNorm();
    if (d < best) best = d, curve = Index(mesh_.edge_curve[size_t(e)]);
  }
  return curve >= 0 ? EntityRef{NodeKind::Curve, curve} : surface_at(p);
}

EntityRef EntityFinder::corner_at(const Vec3 &p, double within) const {
  double best = within * within;
  Index node = -1;
  for (Index v : corner_nodes_)
    if ((mesh_.points[size_t(v)] - p).squaredNorm() < best) best = (mesh_.points[size_t(v)] - p).squaredNorm(), node = v;
  return node >= 0 ? EntityRef{NodeKind::Corner, node} : curve_at(p);
}

std::array<Index, 8> right_handed_block(const std::vector<Vec3> &corners, std::array<Index, 8> b) {
  double sum = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 &o = corners[size_t(b[size_t(k)])];
    sum += (corners[size_t(b[size_t(kHexNeighbour[k][0])])] - o)
               .cross(corners[size_t(b[size_t(kHexNeighbour[k][1])])] - o)
               .dot(corners[size_t(b[size_t(kHexNeighbour[k][2])])] - o);
  }
  if (sum < 0) std::swap(b[1], b[3]), std::swap(b[5], b[7]);
  return b;
}

}  // namespace hb
