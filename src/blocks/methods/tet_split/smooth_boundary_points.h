// Where the tet split puts its new corners on the boundary: not on the chords and facets of
// the tet mesh, which cut through a curved surface by their sagitta, but on the cubic Hermite
// curve through the ends of each edge, with the tangents the surface (or the curve) has there:
// for an edge a-b of length L with unit normals n_a, n_b (the tangents being b - a projected
// on each tangent plane),
//   m = (a + b)/2 + ( -((b - a).n_a) n_a + ((b - a).n_b) n_b ) / 8,
// which on a sphere of radius R lifts the midpoint by the sagitta L^2/(8R); for a curve edge
// with unit tangents t_a, t_b oriented from a to b, m = (a + b)/2 + L (t_a - t_b)/8. A boundary
// triangle's centre moves by 4/3 of the mean lift of its edges' midpoints (exact to leading
// order on a sphere: an equilateral triangle's centre lies ρ²/(2R) = L²/(6R) below it). Flat
// surfaces and straight curves keep the plain midpoints and centroids.
#pragma once
#include "mesh/tet_mesh.h"

namespace hb {

// Midpoint of the boundary edge e on its feature curve (edge_curve >= 0) or on its surface.
Vec3 boundary_edge_midpoint(const TetMesh &mesh, Index e);

// Centre of boundary triangle t, given the lifted midpoints of its three edges (in the order
// of the triangle's edges (0,1), (1,2), (2,0)).
Vec3 boundary_triangle_centre(const TetMesh &mesh, Index t, const std::array<Vec3, 3> &edge_midpoints);

}  // namespace hb
