// The smooth surface through the boundary triangles of a tet mesh: on each triangle the cubic
// Bezier patch of Vlachos et al. (Curved PN triangles, I3D 2001) built from its corners and
// their unit normals. Its edge midpoints are the cubic Hermite midpoints the tet split puts
// on a curved surface, m = (a + b)/2 - ((b - a).n_a n_a + (a - b).n_b n_b)/8, and its value
// at the centroid is the centroid plus 4/3 of the mean lift of those midpoints: a node that
// slides on this surface stays on the surface the split's nodes were placed on.
#pragma once
#include "mesh/tet_mesh.h"

namespace hb {

// The unit normal at node v of the surface that boundary triangle t lies on: the node's own
// normal on a surface node, else (curve and corner nodes, on several surfaces) the side normal
// nearest the triangle's, else the triangle's.
Vec3 boundary_normal_at(const TetMesh &mesh, Index v, Index t);

// The point of boundary triangle t's PN patch at barycentric coordinates bary (sum 1, in the
// order of the triangle's corners).
Vec3 pn_surface_point(const TetMesh &mesh, Index t, const Vec3 &bary);

}  // namespace hb
