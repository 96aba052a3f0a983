// The boundary cross field: on each boundary triangle, the frames of its corners reduced to
// the two axes tangent to the surface, interpolated linearly in the 4-fold representation
// z = exp(4 i theta) (the paper's Section 4.2 integrates it with RK4 triangle by triangle).
#pragma once
#include <array>
#include <complex>
#include <vector>

#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

class SurfaceCrossField {
 public:
  SurfaceCrossField(const TetMesh &mesh, const FrameField &field);

  Index num_triangles() const { return Index(mesh_.boundary_tris.size()); }
  // Neighbour of boundary triangle t across its edge k (corners k, k+1), -1 if none.
  Index neighbour(Index t, int k) const { return adjacent_[t][k]; }
  // Whether that edge is a feature edge (on a CAD curve).
  bool is_feature_edge(Index t, int k) const { return feature_[t][k] != 0; }
  Vec3 corner(Index t, int k) const { return mesh_.points[mesh_.boundary_tris[t][k]]; }
  const Vec3 &normal(Index t) const { return normal_[t]; }
  const Vec3 &axis_u(Index t) const { return u_[t]; }  // in-plane basis of the triangle
  Vec3 axis_v(Index t) const { return normal_[t].cross(u_[t]); }

  // Barycentric coordinates of x (projected on the triangle's plane).
  Eigen::Vector3d barycentric(Index t, const Vec3 &x) const;
  // z(x) = sum_k lambda_k z_k (no normalisation; |z| -> 0 at a singularity).
  std::complex<double> cross_value(Index t, const Eigen::Vector3d &lambda) const;
  // The cross direction (unit, in the triangle's plane) closest to `dir`, at barycentric lambda.
  Vec3 direction_near(Index t, const Eigen::Vector3d &lambda, const Vec3 &dir) const;
  // Angle (in the triangle's basis) of a 3D vector projected onto the plane.
  double angle_of(Index t, const Vec3 &d) const;
  Vec3 vector_at(Index t, double angle) const;

 private:
  const TetMesh &mesh_;
  std::vector<std::array<std::complex<double>, 3>> z_;
  std::vector<std::array<Index, 3>> adjacent_;
  std::vector<std::array<char, 3>> feature_;
  std::vector<Vec3> normal_, u_;
};

}  // namespace hb
