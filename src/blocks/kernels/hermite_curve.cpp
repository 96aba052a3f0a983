#include "blocks/kernels/hermite_curve.h"

namespace hb {

Vec3 curve_tangent_at(const TetMesh &mesh, Index v, const Vec3 &d) {
  const Vec3 &t = mesh.node_tangent[size_t(v)];
  if (mesh.node_kind[size_t(v)] != NodeKind::Curve || !(t.norm() > 0)) return d;
  return t.dot(d) >= 0 ? t : Vec3(-t);
}

// At a corner several curves meet and the node has no tangent: the end there takes the mirror
// image of the other end's tangent about the chord, which is exact on a circular arc (the
// tangents at its ends make equal angles with the chord); a segment between two corners stays
// the chord.
Vec3 hermite_curve_point(const TetMesh &mesh, Index e, double s) {
  const Index a = mesh.edges[size_t(e)][0], b = mesh.edges[size_t(e)][1];
  const Vec3 &pa = mesh.points[size_t(a)], &pb = mesh.points[size_t(b)];
  const Vec3 ab = pb - pa;
  const double len = ab.norm();
  if (!(len > 0)) return pa;
  const Vec3 d = ab / len;
  const bool own_a = mesh.node_kind[size_t(a)] == NodeKind::Curve && mesh.node_tangent[size_t(a)].norm() > 0;
  const bool own_b = mesh.node_kind[size_t(b)] == NodeKind::Curve && mesh.node_tangent[size_t(b)].norm() > 0;
  Vec3 ta = curve_tangent_at(mesh, a, d), tb = curve_tangent_at(mesh, b, d);
  if (!own_a && own_b) ta = 2 * tb.dot(d) * d - tb;
  if (own_a && !own_b) tb = 2 * ta.dot(d) * d - ta;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * pa + (s3 - 2 * s2 + s) * len * ta + (3 * s2 - 2 * s3) * pb + (s3 - s2) * len * tb;
}

}  // namespace hb
