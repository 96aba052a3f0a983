#include "graph/surface_cross_field.h"

#include <algorithm>
#include <cmath>

namespace hb {

namespace {

Index edge_id(const TetMesh &mesh, Index a, Index b) {
  if (a > b) std::swap(a, b);
  for (Index k = mesh.node_edge_offsets[a]; k < mesh.node_edge_offsets[a + 1]; ++k) {
    const Index e = mesh.node_edges[k];
    if (mesh.edges[e][0] == a && mesh.edges[e][1] == b) return e;
  }
  return -1;
}

}  // namespace

SurfaceCrossField::SurfaceCrossField(const TetMesh &mesh, const FrameField &field) : mesh_(mesh) {
  const Index nt = Index(mesh.boundary_tris.size());
  z_.resize(nt);
  normal_.resize(nt);
  u_.resize(nt);
  adjacent_.assign(nt, {-1, -1, -1});
  feature_.assign(nt, {0, 0, 0});
  for (Index t = 0; t < nt; ++t) {
    const auto &tri = mesh.boundary_tris[t];
    const Vec3 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    normal_[t] = (b - a).cross(c - a).normalized();
    u_[t] = (b - a).normalized();
    for (int k = 0; k < 3; ++k) {
      const Mat3 m = to_matrix(field[tri[k]]);
      // The axis nearest to the normal is dropped; either other axis stands for the cross.
      int normal_axis = 0;
      for (int c2 = 1; c2 < 3; ++c2)
        if (std::abs(m.col(c2).dot(normal_[t])) > std::abs(m.col(normal_axis).dot(normal_[t]))) normal_axis = c2;
      const Vec3 tangent = m.col((normal_axis + 1) % 3);
      z_[t][k] = std::polar(1.0, 4.0 * angle_of(t, tangent));
    }
  }
  // Triangle adjacency through sorted edge keys.
  struct Half {
    Index lo, hi, tri;
    int k;
  };
  std::vector<Half> halves;
  halves.reserve(3 * size_t(nt));
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = mesh.boundary_tris[t][k], b = mesh.boundary_tris[t][(k + 1) % 3];
      halves.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  std::sort(halves.begin(), halves.end(), [](const Half &x, const Half &y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri;
  });
  for (size_t i = 0; i + 1 < halves.size(); ++i) {
    const Half &x = halves[i], &y = halves[i + 1];
    if (x.lo != y.lo || x.hi != y.hi) continue;
    adjacent_[x.tri][x.k] = y.tri;
    adjacent_[y.tri][y.k] = x.tri;
    const Index e = edge_id(mesh, x.lo, x.hi);
    const char feat = e >= 0 && mesh.edge_curve[e] >= 0;
    feature_[x.tri][x.k] = feature_[y.tri][y.k] = feat;
  }
}

Eigen::Vector3d SurfaceCrossField::barycentric(Index t, const Vec3 &x) const {
  const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
  const Vec3 n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  const double lb = (x - a).cross(c - a).dot(n) / area2;
  const double lc = (b - a).cross(x - a).dot(n) / area2;
  return {1.0 - lb - lc, lb, lc};
}

std::complex<double> SurfaceCrossField::cross_value(Index t, const Eigen::Vector3d &l) const {
  return l[0] * z_[t][0] + l[1] * z_[t][1] + l[2] * z_[t][2];
}

double SurfaceCrossField::angle_of(Index t, const Vec3 &d) const {
  return std::atan2(d.dot(axis_v(t)), d.dot(u_[t]));
}

Vec3 SurfaceCrossField::vector_at(Index t, double angle) const {
  return std::cos(angle) * u_[t] + std::sin(angle) * axis_v(t);
}

Vec3 SurfaceCrossField::direction_near(Index t, const Eigen::Vector3d &lambda, const Vec3 &dir) const {
  const double theta = std::arg(cross_value(t, lambda)) / 4.0;
  const double want = angle_of(t, dir);
  // The cross's four directions theta + k pi/2: the one closest to `want`.
  double best = theta, best_gap = 10.0;
  for (int k = 0; k < 4; ++k) {
    const double a = theta + k * M_PI / 2;
    const double gap = std::abs(std::remainder(a - want, 2 * M_PI));
    if (gap < best_gap) {
      best_gap = gap;
      best = a;
    }
  }
  return vector_at(t, best);
}

}  // namespace hb
