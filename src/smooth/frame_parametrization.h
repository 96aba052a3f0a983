// The unknowns of the smoother (Section 3.2) and the rotations they stand for.
//   inner node, absolute Euler (the paper):  R = Rx(a) Ry(b) Rz(c)
//   inner node, relative Euler:              R = R0 Rx(a) Ry(b) Rz(c), angles near 0, R0 re-centred
//   surface node (both modes):               R = B Rz(theta0 + t), B = [T1 T2 N], N = node normal
//   curve, corner (and surface nodes when not smoothed): fixed, no unknown.
// Relative angles stay near 0, far from the Euler lock at b = +-pi/2 where the absolute
// parametrisation loses a degree of freedom; folding (recentre) moves the accumulated rotation
// into R0 so that they can restart at 0.
//
// Every unknown p moves R along the rotation group: R^T dR/dp = [w_p]x, a body-frame axis.
// body_axes() returns those axes; with the torques of edge_energy_gradient.h they give the
// gradient (dE/dp = torque . w_p) without forming dR/dp.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/params.h"
#include "field/frame_field.h"
#include "frame/frame.h"
#include "mesh/tet_mesh.h"

namespace hb {

enum class NodeVariables : int8_t { Fixed = 0, SurfaceAngle = 1, InnerEuler = 3 };

struct FrameParametrization {
  SmoothVariables mode = SmoothVariables::RelativeEuler;
  std::vector<NodeVariables> kind;  // per node; the value is its number of unknowns
  std::vector<Index> first;         // index of the node's first unknown, -1 when fixed
  // Fixed: the frame. Surface: B (third column exactly the node normal). Inner: R0 in relative
  // mode, the identity in absolute mode.
  std::vector<Mat3> base;
  std::vector<double> theta0;       // surface nodes: the angle folded into the origin so far
  Index num_unknowns = 0;

  Index num_nodes() const { return Index(kind.size()); }
};

// B = [T1 T2 N] for a surface node: the representative of frame q whose axis closest to n
// (either sign) becomes the third column, set exactly to n; T1 is the following axis made
// orthogonal to n, T2 = N x T1. B is the frame of q snapped onto n (equal to it when q already
// has an axis on n).
Mat3 surface_basis(const Quat &q, const Vec3 &n);

// The unknowns node v of `mesh` gets: InnerEuler on inner nodes, SurfaceAngle on surface nodes
// with a unit normal when smooth_surface_nodes, Fixed otherwise.
NodeVariables node_variables(const TetMesh &mesh, Index v, bool smooth_surface_nodes);

// Builds the parametrisation of `initial` on `mesh` and the starting unknowns x0: absolute
// angles from to_euler_xyz(to_matrix(away_from_gimbal_lock(q))), zero for relative angles and
// for surface angles. Surface nodes become fixed when !smooth_surface_nodes or when their
// normal is not a unit vector (no normal to turn about).
FrameParametrization make_parametrization(const TetMesh &mesh, const FrameField &initial,
                                          SmoothVariables mode, bool smooth_surface_nodes,
                                          Eigen::VectorXd *x0);

// The rotation of node v at unknowns x.
Mat3 node_rotation(const FrameParametrization &par, Index v, const double *x);

// The rotation of node v and the body axes w_p of its unknowns (R^T dR/dp = [w_p]x); returns the
// number of unknowns (0, 1 or 3) and writes that many axes.
int node_rotation_and_axes(const FrameParametrization &par, Index v, const double *x, Mat3 *r,
                           Vec3 axes[3]);

// dR/dp as matrices (R [w_p]x), for tests and for callers that want the explicit chain rule.
int node_rotation_derivatives(const FrameParametrization &par, Index v, const double *x,
                              Mat3 dr[3]);

// Relative mode: moves the rotation at x into the origin (R0 <- R(x), theta0 += t) and sets x
// to 0, so that the same frames are now described by zero angles. Absolute mode: no-op.
void recentre(FrameParametrization &par, Eigen::VectorXd &x);

// The frames at x; fixed nodes get their frame of `initial` bit for bit.
FrameField frames_at(const FrameParametrization &par, const double *x, const FrameField &initial);

}  // namespace hb
