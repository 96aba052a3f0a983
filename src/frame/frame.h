// Frames: rotations modulo the 24-element cube group G, stored as unit quaternions.
// A frame's three axes are the columns of its rotation matrix. Frames q and q*g (g in G) are
// the same frame: right multiplication by g permutes and flips the axes.
// The paper's Section 2.1: distance (Eq. 1), matching, interpolation, Euler angles.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/small_types.h"

namespace hb {

using Quat = Eigen::Quaterniond;

// The 24 rotations of G, element 0 is the identity. Each is one of the two opposite
// quaternions of its rotation (w > 0, or the first non-zero component positive).
const std::array<Quat, 24> &cube_group();

// Group tables of G by index: cube_group()[cube_product(a, b)] = +-G[a] * G[b], and
// cube_inverse(a) likewise. Used to compose matchings around a face without round-off.
int cube_product(int a, int b);
int cube_inverse(int a);
// Rotation angle of G[a] in degrees: 0, 90, 120 or 180.
int cube_rotation_angle(int a);

// Index of the element of G closest to rotation r (quaternion, either sign), i.e. maximising
// |<r, g>|; sets |<r, g>| in *abs_dot when given.
int nearest_cube_rotation(const Quat &r, double *abs_dot = nullptr);

// Paper's Eq. 1: d = min_g 1 - |<qi, qj g>|, with the minimising g: qj * G[g] is the
// representative of frame j closest to qi. d = 0 iff the frames are equivalent.
struct FrameMatch {
  double distance;
  int g;
};
FrameMatch match_frames(const Quat &qi, const Quat &qj);
// The same distance without the minimiser, in closed form (no loop over G): for the sorted
// absolute components a >= b >= c >= d of r = qj^-1 qi, max_g |<r, g>| is
// max(a, (a + b) / sqrt 2, (a + b + c + d) / 2). Hot path of the advancing front.
double frame_distance(const Quat &qi, const Quat &qj);

// The representative of frame q closest to ref, with the sign making <ref, result> >= 0.
Quat align_to(const Quat &ref, const Quat &q);

// Weighted mean of n frames (weights > 0): every frame is matched to the running mean
// through G before averaging (Section 2.1, Fig. 2), a few passes, then normalised. Equivalent
// frames average to an equivalent frame.
Quat interpolate_frames(const Quat *frames, const double *weights, int n);

// Rotation matrix and back (the quaternion is normalised, w >= 0).
Mat3 to_matrix(const Quat &q);
Quat from_matrix(const Mat3 &m);  // m must be a rotation (orthonormalised if nearly one)

// XYZ Euler angles: M = Rx(a) Ry(b) Rz(c), returned as (a, b, c), b in [-pi/2, pi/2].
Vec3 to_euler_xyz(const Mat3 &m);
Mat3 from_euler_xyz(const Vec3 &abc);
Mat3 rot_x(double a);
Mat3 rot_y(double a);
Mat3 rot_z(double a);

// Among the 24 representatives of frame q, the one farthest from the Euler lock (|b| = pi/2):
// minimises |M(0,2)|. Used before converting to absolute Euler angles.
Quat away_from_gimbal_lock(const Quat &q);

// The frame closest to q that has one axis exactly along unit vector n (minimal rotation of
// q's axis nearest to n onto n).
Quat snap_axis_to(const Quat &q, const Vec3 &n);

// Some frame with its third axis along unit vector n (tangent axes arbitrary but deterministic).
Quat frame_from_normal(const Vec3 &n);

// A frame for a node on a feature curve: one axis on the unit tangent t; the other two chosen
// from the normals n1, n2 of the two surfaces meeting there, in the 4-fold (cross)
// representation about t, so that a 90 or 270 degree dihedral angle aligns the frame exactly
// with both surfaces, and other angles give the best compromise (mean of the two crosses).
Quat curve_frame(const Vec3 &t, const Vec3 &n1, const Vec3 &n2);

// Eq. 4's H(v) = vx^2 vy^2 + vy^2 vz^2 + vz^2 vx^2.
inline double cubic_h(const Vec3 &v) {
  const double x2 = v.x() * v.x(), y2 = v.y() * v.y(), z2 = v.z() * v.z();
  return x2 * y2 + y2 * z2 + z2 * x2;
}

// Eq. 4: with M = Ri^T Rj (frame i to frame j), the sum over k of H(M[., k]) + H(M[k, .]).
// Invariant under G on either side, 0 exactly when the frames are equivalent.
double edge_energy(const Mat3 &ri, const Mat3 &rj);

}  // namespace hb
