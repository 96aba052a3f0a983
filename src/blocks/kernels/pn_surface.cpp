#include "blocks/kernels/pn_surface.h"

namespace hb {

Vec3 boundary_normal_at(const TetMesh &mesh, Index v, Index t) {
  const auto &tri = mesh.boundary_tris[size_t(t)];
  Vec3 n_tri = (mesh.points[size_t(tri[1])] - mesh.points[size_t(tri[0])])
                   .cross(mesh.points[size_t(tri[2])] - mesh.points[size_t(tri[0])]);
  if (n_tri.norm() > 0) n_tri.normalize();
  if (mesh.node_kind[size_t(v)] == NodeKind::Surface && mesh.node_normal[size_t(v)].norm() > 0)
    return mesh.node_normal[size_t(v)];
  if (mesh.node_kind[size_t(v)] == NodeKind::Curve) {
    const auto &sides = mesh.node_side_normals[size_t(v)];
    const Vec3 &best = sides[0].dot(n_tri) >= sides[1].dot(n_tri) ? sides[0] : sides[1];
    if (best.norm() > 0) return best;
  }
  return n_tri;
}

// The cubic patch in Bernstein form: corners b300, b030, b003; edge points b_ij next to
// corner i toward j, (2 p_i + p_j - ((p_j - p_i).n_i) n_i)/3; centre E + (E - V)/2 with E the
// mean of the six edge points and V the mean of the corners.
Vec3 pn_surface_point(const TetMesh &mesh, Index t, const Vec3 &bary) {
  const auto &tri = mesh.boundary_tris[size_t(t)];
  Vec3 p[3], n[3];
  for (size_t k = 0; k < 3; ++k) {
    p[k] = mesh.points[size_t(tri[k])];
    n[k] = boundary_normal_at(mesh, tri[k], t);
  }
  auto edge_point = [&](size_t i, size_t j) {
    return Vec3((2.0 * p[i] + p[j] - (p[j] - p[i]).dot(n[i]) * n[i]) / 3.0);
  };
  Vec3 b[3][3];  // b[i][j]: the edge point next to corner i toward corner j (i != j)
  Vec3 e_mean = Vec3::Zero();
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j)
      if (i != j) e_mean += (b[i][j] = edge_point(i, j)) / 6.0;
  const Vec3 v_mean = (p[0] + p[1] + p[2]) / 3.0;
  const Vec3 centre = e_mean + 0.5 * (e_mean - v_mean);
  const double u[3] = {bary[0], bary[1], bary[2]};
  Vec3 x = Vec3::Zero();
  for (size_t i = 0; i < 3; ++i) {
    x += u[i] * u[i] * u[i] * p[i];
    for (size_t j = 0; j < 3; ++j)
      if (i != j) x += 3.0 * u[i] * u[i] * u[j] * b[i][j];
  }
  return x + 6.0 * u[0] * u[1] * u[2] * centre;
}

}  // namespace hb
