#include "blocks/methods/tet_split/smooth_boundary_points.h"

#include "blocks/kernels/hermite_curve.h"
#include "blocks/kernels/pn_surface.h"

namespace hb {

Vec3 boundary_edge_midpoint(const TetMesh &mesh, Index e) {
  const Index a = mesh.edges[size_t(e)][0], b = mesh.edges[size_t(e)][1];
  const Vec3 &pa = mesh.points[size_t(a)], &pb = mesh.points[size_t(b)];
  const Vec3 mid = 0.5 * (pa + pb), ab = pb - pa;
  const double len = ab.norm();
  if (!(len > 0)) return mid;
  if (mesh.edge_curve[size_t(e)] >= 0) return hermite_curve_point(mesh, e, 0.5);
  const Index t = mesh.edge_boundary_tris[size_t(e)][0];
  if (t < 0) return mid;
  const Vec3 na = boundary_normal_at(mesh, a, t), nb = boundary_normal_at(mesh, b, t);
  return mid + (-ab.dot(na) * na + ab.dot(nb) * nb) / 8.0;
}

Vec3 boundary_triangle_centre(const TetMesh &mesh, Index t, const std::array<Vec3, 3> &edge_midpoints) {
  const auto &tri = mesh.boundary_tris[size_t(t)];
  Vec3 centroid = Vec3::Zero(), lift = Vec3::Zero();
  for (size_t k = 0; k < 3; ++k) {
    const Vec3 &p = mesh.points[size_t(tri[k])], &q = mesh.points[size_t(tri[(k + 1) % 3])];
    centroid += p / 3.0;
    lift += (edge_midpoints[k] - 0.5 * (p + q)) / 3.0;
  }
  return centroid + (4.0 / 3.0) * lift;
}

}  // namespace hb
