// Unknowns <-> rotations for the smoother (see the header for the parametrisations).
#include "smooth/frame_parametrization.h"

#include <cmath>

#include "core/error.h"

namespace hb {

Mat3 surface_basis(const Quat &q, const Vec3 &n) {
  const Mat3 r = to_matrix(q);
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(r.col(c).dot(n)) > std::abs(r.col(k).dot(n))) k = c;
  // (c1, c2, a) is a right-handed cyclic shift of the axes with a = axis k; when a points
  // against n, (c2, c1, -a) is the right-handed representative with +n as third axis.
  const Vec3 c1 = r.col((k + 1) % 3), c2 = r.col((k + 2) % 3);
  Vec3 t1 = r.col(k).dot(n) >= 0.0 ? c1 : c2;
  t1 -= t1.dot(n) * n;
  t1.normalize();
  Mat3 b;
  b.col(0) = t1;
  b.col(1) = n.cross(t1);
  b.col(2) = n;  // exactly the normal: R = B Rz(theta) keeps it as third axis bit for bit
  return b;
}

NodeVariables node_variables(const TetMesh &mesh, Index v, bool smooth_surface_nodes) {
  const NodeKind kind = mesh.node_kind[v];
  if (kind == NodeKind::Inner) return NodeVariables::InnerEuler;
  if (kind == NodeKind::Surface && smooth_surface_nodes && v < Index(mesh.node_normal.size()) &&
      std::abs(mesh.node_normal[v].norm() - 1.0) < 1e-6)
    return NodeVariables::SurfaceAngle;
  return NodeVariables::Fixed;
}

FrameParametrization make_parametrization(const TetMesh &mesh, const FrameField &initial,
                                          SmoothVariables mode, bool smooth_surface_nodes,
                                          Eigen::VectorXd *x0) {
  const Index n = Index(mesh.node_kind.size());
  if (Index(initial.size()) != n)
    fail(Status::InvalidArgument, "smooth: the frame field does not have one frame per node");
  FrameParametrization par;
  par.mode = mode;
  par.kind.assign(n, NodeVariables::Fixed);
  par.first.assign(n, -1);
  par.base.assign(n, Mat3::Identity());
  par.theta0.assign(n, 0.0);
  Index count = 0;
  for (Index v = 0; v < n; ++v) {
    const NodeVariables kind = node_variables(mesh, v, smooth_surface_nodes);
    if (kind == NodeVariables::InnerEuler) {
      par.kind[v] = NodeVariables::InnerEuler;
      par.first[v] = count;
      count += 3;
      if (mode == SmoothVariables::RelativeEuler) par.base[v] = to_matrix(initial[v]);
    } else if (kind == NodeVariables::SurfaceAngle) {
      par.kind[v] = NodeVariables::SurfaceAngle;
      par.first[v] = count;
      count += 1;
      par.base[v] = surface_basis(initial[v], mesh.node_normal[v]);
    } else {
      par.base[v] = to_matrix(initial[v]);
    }
  }
  par.num_unknowns = count;
  if (x0) {
    x0->setZero(count);
    if (mode == SmoothVariables::AbsoluteEuler) {
      for (Index v = 0; v < n; ++v)
        if (par.kind[v] == NodeVariables::InnerEuler)
          x0->segment<3>(par.first[v]) = to_euler_xyz(to_matrix(away_from_gimbal_lock(initial[v])));
    }
  }
  return par;
}

int node_rotation_and_axes(const FrameParametrization &par, Index v, const double *x, Mat3 *r,
                           Vec3 axes[3]) {
  switch (par.kind[v]) {
    case NodeVariables::Fixed:
      *r = par.base[v];
      return 0;
    case NodeVariables::SurfaceAngle:
      *r = par.base[v] * rot_z(par.theta0[v] + x[par.first[v]]);
      if (axes) axes[0] = Vec3::UnitZ();
      return 1;
    case NodeVariables::InnerEuler: {
      // Rx(a) Ry(b) Rz(c) in closed form (the same matrix as from_euler_xyz, without the three
      // 3x3 products: this runs for every inner node at every evaluation).
      const double *abc = x + par.first[v];
      const double ca = std::cos(abc[0]), sa = std::sin(abc[0]);
      const double cb = std::cos(abc[1]), sb = std::sin(abc[1]);
      const double cc = std::cos(abc[2]), sc = std::sin(abc[2]);
      Mat3 rxyz;
      rxyz << cb * cc, -cb * sc, sb,                              //
          sa * sb * cc + ca * sc, ca * cc - sa * sb * sc, -sa * cb,  //
          sa * sc - ca * sb * cc, ca * sb * sc + sa * cc, ca * cb;
      if (par.mode == SmoothVariables::RelativeEuler)
        *r = par.base[v].lazyProduct(rxyz);
      else
        *r = rxyz;
      if (axes) {
        // R^T dR/da = [(Ry Rz)^T e1]x, R^T dR/db = [Rz^T e2]x, R^T dR/dc = [e3]x (R0 cancels):
        // the first row of Ry Rz, the second row of Rz.
        axes[0] = Vec3(cb * cc, -cb * sc, sb);
        axes[1] = Vec3(sc, cc, 0.0);
        axes[2] = Vec3::UnitZ();
      }
      return 3;
    }
  }
  return 0;
}

Mat3 node_rotation(const FrameParametrization &par, Index v, const double *x) {
  Mat3 r;
  node_rotation_and_axes(par, v, x, &r, nullptr);
  return r;
}

int node_rotation_derivatives(const FrameParametrization &par, Index v, const double *x,
                              Mat3 dr[3]) {
  Mat3 r;
  Vec3 axes[3];
  const int k = node_rotation_and_axes(par, v, x, &r, axes);
  for (int p = 0; p < k; ++p) {
    Mat3 skew;
    skew << 0, -axes[p].z(), axes[p].y(), axes[p].z(), 0, -axes[p].x(), -axes[p].y(), axes[p].x(), 0;
    dr[p] = r * skew;
  }
  return k;
}

void recentre(FrameParametrization &par, Eigen::VectorXd &x) {
  if (par.mode != SmoothVariables::RelativeEuler) return;
  for (Index v = 0; v < par.num_nodes(); ++v) {
    if (par.kind[v] == NodeVariables::InnerEuler) {
      // Through the quaternion, so that R0 stays orthonormal to round-off over many folds.
      par.base[v] = to_matrix(from_matrix(node_rotation(par, v, x.data())));
    } else if (par.kind[v] == NodeVariables::SurfaceAngle) {
      // B stays as it is (its third column is the normal); only the angle origin moves.
      par.theta0[v] += x[par.first[v]];
    }
  }
  x.setZero();
}

FrameField frames_at(const FrameParametrization &par, const double *x, const FrameField &initial) {
  FrameField out(initial);
  for (Index v = 0; v < par.num_nodes(); ++v)
    if (par.kind[v] != NodeVariables::Fixed) out[v] = from_matrix(node_rotation(par, v, x));
  return out;
}

}  // namespace hb
