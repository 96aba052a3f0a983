#include "blocks/hexing/boundary_slides.h"

#include <algorithm>

#include "blocks/kernels/hermite_curve.h"
#include "blocks/kernels/pn_surface.h"
#include "mesh/closest_point.h"

namespace hb {

namespace {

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

BoundarySlides::BoundarySlides(const TetMesh &mesh, const BlockStructure &s, const std::vector<EntityRef> &node_entity,
                               bool smooth)
    : mesh_(mesh), node_entity_(node_entity), smooth_(smooth), surfaces_(size_t(mesh.num_surfaces)),
      curve_edges_(size_t(mesh.num_curves)) {
  const std::vector<char> used_surfaces = used_entities(s, NodeKind::Surface, mesh.num_surfaces);
  std::vector<std::vector<Index>> tris(size_t(mesh.num_surfaces));
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t)
    if (used_surfaces[size_t(mesh.boundary_tri_surface[t])]) tris[size_t(mesh.boundary_tri_surface[t])].push_back(Index(t));
  for (size_t k = 0; k < tris.size(); ++k)
    if (!tris[k].empty()) surfaces_[k] = std::make_unique<SideProjector>(mesh, tris[k]);
  const std::vector<char> used_curves = used_entities(s, NodeKind::Curve, mesh.num_curves);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const int32_t c = mesh.edge_curve[size_t(e)];
    if (c >= 0 && c < mesh.num_curves && used_curves[size_t(c)]) curve_edges_[size_t(c)].push_back(e);
  }
}

bool BoundarySlides::onto_surface(const EntityRef &e, Vec3 &x) const {
  if (e.kind != NodeKind::Surface || e.id < 0 || size_t(e.id) >= surfaces_.size() || !surfaces_[size_t(e.id)])
    return false;
  Index tri;
  Vec3 bary;
  if (!surfaces_[size_t(e.id)]->nearest_facet(x, tri, bary)) return false;
  if (smooth_) {
    x = pn_surface_point(mesh_, tri, bary);
  } else {
    const auto &t = mesh_.boundary_tris[size_t(tri)];
    x = bary[0] * mesh_.points[size_t(t[0])] + bary[1] * mesh_.points[size_t(t[1])] + bary[2] * mesh_.points[size_t(t[2])];
  }
  return true;
}

bool BoundarySlides::onto_curve(const EntityRef &e, Vec3 &x) const {
  if (e.kind != NodeKind::Curve || e.id < 0 || size_t(e.id) >= curve_edges_.size() || curve_edges_[size_t(e.id)].empty())
    return false;
  double best = 1e300, best_s = 0;
  Index best_edge = -1;
  Vec3 best_q = x;
  for (Index edge : curve_edges_[size_t(e.id)]) {
    const Vec3 &a = mesh_.points[size_t(mesh_.edges[size_t(edge)][0])], &b = mesh_.points[size_t(mesh_.edges[size_t(edge)][1])];
    const Vec3 q = closest_point_on_segment(x, a, b);
    const double d = (q - x).squaredNorm(), l2 = (b - a).squaredNorm();
    if (d < best) best = d, best_edge = edge, best_s = l2 > 0 ? (q - a).dot(b - a) / l2 : 0.0, best_q = q;
  }
  x = smooth_ ? hermite_curve_point(mesh_, best_edge, best_s) : best_q;
  return true;
}

}  // namespace hb
