#include "blocks/hexing/boundary_slides.h"

#include <cmath>

#include "blocks/kernels/hermite_curve.h"
#include "blocks/kernels/pn_surface.h"
#include "mesh/closest_point.h"

namespace hb {

namespace {

// Whether the triangles lie in one plane: every node within 1e-9 of the mesh's size from the
// plane of the largest triangle.
bool is_plane(const TetMesh &mesh, const std::vector<Index> &tris) {
  Vec3 normal = Vec3::Zero(), origin = Vec3::Zero();
  for (Index t : tris) {
    const auto &v = mesh.boundary_tris[size_t(t)];
    const Vec3 n = (mesh.points[size_t(v[1])] - mesh.points[size_t(v[0])]).cross(mesh.points[size_t(v[2])] - mesh.points[size_t(v[0])]);
    if (n.squaredNorm() > normal.squaredNorm()) normal = n, origin = mesh.points[size_t(v[0])];
  }
  if (!(normal.norm() > 0)) return false;
  normal.normalize();
  for (Index t : tris)
    for (Index v : mesh.boundary_tris[size_t(t)])
      if (std::abs((mesh.points[size_t(v)] - origin).dot(normal)) > 1e-9 * mesh.bbox_diagonal) return false;
  return true;
}

// The entities of kind k the structure has something on.
std::vector<char> used_entities(const BlockStructure &s, NodeKind k, int count) {
  std::vector<char> used(size_t(std::max(count, 0)), 0);
  const auto mark = [&](const EntityRef &e) {
    if (e.kind == k && e.id >= 0 && e.id < count) used[size_t(e.id)] = 1;
  };
  for (const EntityRef &e : s.corner_on) mark(e);
  for (const auto &kv : s.boundary_edges) mark(kv.second);
  for (const auto &kv : s.boundary_faces) mark(kv.second);
  return used;
}

}  // namespace

BoundarySlides::BoundarySlides(const TetMesh &mesh, const BlockStructure &s, const std::vector<EntityRef> &node_entity)
    : mesh_(mesh), node_entity_(node_entity), surfaces_(size_t(mesh.num_surfaces)), plane_(size_t(mesh.num_surfaces), 0),
      curve_edges_(size_t(mesh.num_curves)) {
  const std::vector<char> used_surfaces = used_entities(s, NodeKind::Surface, mesh.num_surfaces);
  std::vector<std::vector<Index>> tris(size_t(mesh.num_surfaces));
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
    if (used_surfaces[size_t(mesh.boundary_tri_surface[t])]) tris[size_t(mesh.boundary_tri_surface[t])].push_back(Index(t));
  for (size_t k = 0; k < tris.size(); ++k)
    if (!tris[k].empty()) {
      surfaces_[k] = std::make_unique<SideProjector>(mesh, tris[k]);
      plane_[k] = is_plane(mesh, tris[k]);
    }
  const std::vector<char> used_curves = used_entities(s, NodeKind::Curve, mesh.num_curves);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const int32_t c = mesh.edge_curve[size_t(e)];
    if (c >= 0 && c < mesh.num_curves && used_curves[size_t(c)]) curve_edges_[size_t(c)].push_back(e);
  }
}

bool BoundarySlides::onto_surface(size_t v, Vec3 &x) const {
  const EntityRef &e = node_entity_[v];
  if (e.kind != NodeKind::Surface || e.id < 0 || size_t(e.id) >= surfaces_.size() || !surfaces_[size_t(e.id)])
    return false;
  const SideProjector &side = *surfaces_[size_t(e.id)];
  if (plane_[size_t(e.id)]) {
    x = side.onto_surface(x);
    return true;
  }
  Index tri;
  Vec3 bary;
  if (!side.nearest_facet(x, tri, bary)) return false;
  x = pn_surface_point(mesh_, tri, bary);
  return true;
}

bool BoundarySlides::onto_curve(size_t v, Vec3 &x) const {
  const EntityRef &e = node_entity_[v];
  if (e.kind != NodeKind::Curve || e.id < 0 || size_t(e.id) >= curve_edges_.size() || curve_edges_[size_t(e.id)].empty())
    return false;
  double best = 1e300, best_s = 0;
  Index best_edge = -1;
  for (Index edge : curve_edges_[size_t(e.id)]) {
    const Vec3 &a = mesh_.points[size_t(mesh_.edges[size_t(edge)][0])], &b = mesh_.points[size_t(mesh_.edges[size_t(edge)][1])];
    const Vec3 q = closest_point_on_segment(x, a, b);
    const double d = (q - x).squaredNorm(), l2 = (b - a).squaredNorm();
    if (d < best) best = d, best_edge = edge, best_s = l2 > 0 ? (q - a).dot(b - a) / l2 : 0.0;
  }
  x = hermite_curve_point(mesh_, best_edge, best_s);
  return true;
}

}  // namespace hb
