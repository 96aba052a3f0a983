#include "blocks/kernels/hermite_curve.h"

namespace hb {

Vec3 curve_tangent_at(const TetMesh &mesh, Index v, const Vec3 &d) {
  const Vec3 &t = mesh.node_tangent[size_t(v)];
  if (mesh.node_kind[size_t(v)] != NodeKind::Curve || !(t.norm() > 0)) return d;
  return t.dot(d) >= 0 ? t : Vec3(-t);
}

Vec3 hermite_curve_point(const TetMesh &mesh, Index e, double s) {
  const Index a = mesh.edges[size_t(e)][0], b = mesh.edges[size_t(e)][1];
  const Vec3 &pa = mesh.points[size_t(a)], &pb = mesh.points[size_t(b)];
  const Vec3 ab = pb - pa;
  const double len = ab.norm();
  if (!(len > 0)) return pa;
  const Vec3 d = ab / len;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * pa + (s3 - 2 * s2 + s) * len * curve_tangent_at(mesh, a, d) +
         (3 * s2 - 2 * s3) * pb + (s3 - s2) * len * curve_tangent_at(mesh, b, d);
}

}  // namespace hb
