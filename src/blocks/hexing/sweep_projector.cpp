#include "blocks/hexing/sweep_projector.h"

#include <algorithm>

#include "mesh/closest_point.h"

namespace hb {

SideProjector::SideProjector(const TetMesh &mesh, const std::vector<Index> &side_tris)
    : mesh_(mesh), is_side_(mesh.boundary_tris.size(), 0) {
  for (Index t : side_tris) {
    is_side_[size_t(t)] = 1;
    for (Index v : mesh.boundary_tris[size_t(t)]) nodes_.push_back(v);
  }
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  std::vector<Vec3> pts;
  for (Index v : nodes_) pts.push_back(mesh.points[size_t(v)]);
  grid_.build(pts, mesh.mean_edge_length);
}

// The nearest side node, every side node at its very place, and their neighbours. A ring cut
// open along a section holds two copies of each node of the cut, one per side, each with the
// triangles of its own side only: a point just before the cut whose nearest node is the copy
// on the far side would see only the far side's triangles and be pulled onto the cut's rim (a
// swept outline node arriving layers early, its hexes inverted).
std::vector<Index> SideProjector::ring(const Vec3 &p) const {
  const Index k = grid_.nearest(p);
  if (k < 0) return {};
  std::vector<Index> out;
  const double same = 1e-9 * mesh_.bbox_diagonal;
  grid_.for_each_in_ball(mesh_.points[size_t(nodes_[size_t(k)])], same, [&](Index j, double) {
    const Index v = nodes_[size_t(j)];
    out.push_back(v);
    for (Index i = mesh_.node_btri_offsets[size_t(v)]; i < mesh_.node_btri_offsets[size_t(v) + 1]; ++i)
      for (Index w : mesh_.boundary_tris[size_t(mesh_.node_btris[size_t(i)])]) out.push_back(w);
  });
  return out;
}

Vec3 SideProjector::onto_surface(const Vec3 &p) const {
  double best = 1e300;
  Vec3 out = p;
  for_each_side_tri(p, [&](Index, const std::array<Index, 3> &f) {
    const Vec3 q = closest_point_on_triangle(p, mesh_.points[size_t(f[0])], mesh_.points[size_t(f[1])],
                                             mesh_.points[size_t(f[2])]);
    const double d = (q - p).norm();
    if (d < best) {
      best = d;
      out = q;
    }
  });
  return out;
}

Vec3 SideProjector::onto_curve(const Vec3 &p) const {
  double best = 1e300;
  Vec3 out = p;
  for_each_side_tri(p, [&](Index, const std::array<Index, 3> &f) {
    for (int k = 0; k < 3; ++k) {
      const Index a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
      const Index e = mesh_.find_edge(a, b);
      if (e < 0 || mesh_.edge_curve[size_t(e)] < 0) continue;
      // A curve between two side triangles: the one a swept corner follows, not a cap outline.
      const auto &bt = mesh_.edge_boundary_tris[size_t(e)];
      if (bt[0] < 0 || bt[1] < 0 || !is_side_[size_t(bt[0])] || !is_side_[size_t(bt[1])]) continue;
      const Vec3 q = closest_point_on_segment(p, mesh_.points[size_t(a)], mesh_.points[size_t(b)]);
      const double d = (p - q).norm();
      if (d < best) {
        best = d;
        out = q;
      }
    }
  });
  return best < 1e299 ? out : onto_surface(p);
}

namespace {

// Barycentric coordinates of q, a point of triangle a-b-c (Ericson 3.4); the corner a on a
// degenerate triangle.
Vec3 barycentric(const Vec3 &q, const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0)) return Vec3(1, 0, 0);
  const double v = std::clamp((d11 * d20 - d01 * d21) / den, 0.0, 1.0);
  const double w = std::clamp((d00 * d21 - d01 * d20) / den, 0.0, 1.0 - v);
  return Vec3(1 - v - w, v, w);
}

}  // namespace

bool SideProjector::nearest_facet(const Vec3 &p, Index &tri, Vec3 &bary) const {
  double best = 1e300;
  tri = -1;
  for_each_side_tri(p, [&](Index t, const std::array<Index, 3> &f) {
    const Vec3 &a = mesh_.points[size_t(f[0])], &b = mesh_.points[size_t(f[1])], &c = mesh_.points[size_t(f[2])];
    const Vec3 q = closest_point_on_triangle(p, a, b, c);
    const double d = (q - p).norm();
    if (d < best) {
      best = d;
      tri = t;
      bary = barycentric(q, a, b, c);
    }
  });
  return tri >= 0;
}

}  // namespace hb
