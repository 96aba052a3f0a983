// The smooth curve through the feature edges of a tet mesh: on each feature edge a-b of length L
// the cubic Hermite segment with the unit tangents t_a, t_b the curve has at its ends (oriented
// from a to b),
//   p(s) = h00(s) a + h10(s) L t_a + h01(s) b + h11(s) L t_b,  0 <= s <= 1,
// whose midpoint a/2 + b/2 + L (t_a - t_b)/8 is where the tet split puts a curve edge's
// midpoint: a node that slides on this curve stays on the curve the split's nodes lie on.
#pragma once
#include "mesh/tet_mesh.h"

namespace hb {

// Unit tangent of the curve at its node v, oriented along d; d itself where the node has none
// (a corner).
Vec3 curve_tangent_at(const TetMesh &mesh, Index v, const Vec3 &d);

// The point at parameter s in [0, 1] of feature edge e's Hermite segment, from edges[e][0]. An
// end on a corner (no tangent of its own) mirrors the other end's tangent about the chord.
Vec3 hermite_curve_point(const TetMesh &mesh, Index e, double s);

}  // namespace hb
