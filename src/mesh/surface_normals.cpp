// Normals and tangents at boundary nodes, the directions the frame field is aligned with.
// Area weighting (sum of the unnormalised triangle normals) keeps sliver triangles from
// tilting the result. A node only averages the triangles of its own surface (a Surface node),
// or of each side separately (a Curve node): averaging across a sharp edge would give a
// direction that belongs to neither surface.
#include <cmath>

#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {
Vec3 unit_or_zero(const Vec3 &v) {
  const double n = v.norm();
  return n > 0 ? Vec3(v / n) : Vec3::Zero();
}
}  // namespace

void compute_normals_and_tangents(TetMesh &m, const std::vector<int8_t> &dir) {
  const size_t nn = m.points.size(), nb = m.boundary_tris.size();
  std::vector<Vec3> an(nb);
  for (size_t i = 0; i < nb; ++i) an[i] = area_normal(m, m.boundary_tris[i]);

  // Area-weighted normal of node v's triangles on surface s.
  auto surface_normal = [&](size_t v, Index s) {
    Vec3 sum = Vec3::Zero();
    for (Index k = m.node_btri_offsets[v]; k < m.node_btri_offsets[v + 1]; ++k) {
      const Index t = m.node_btris[size_t(k)];
      if (m.boundary_tri_surface[size_t(t)] == s) sum += an[size_t(t)];
    }
    return unit_or_zero(sum);
  };

  m.node_normal.assign(nn, Vec3::Zero());
  m.node_tangent.assign(nn, Vec3::Zero());
  m.node_side_normals.assign(nn, {Vec3::Zero(), Vec3::Zero()});
  for (size_t v = 0; v < nn; ++v) {
    if (m.node_kind[v] == NodeKind::Surface) {
      m.node_normal[v] = surface_normal(v, m.node_surface[v]);
      continue;
    }
    if (m.node_kind[v] != NodeKind::Curve) continue;
    const Index c = m.node_curve[v];
    Vec3 sum = Vec3::Zero(), first_dir = Vec3::Zero();
    Index first_edge = -1;
    for (Index k = m.node_edge_offsets[v]; k < m.node_edge_offsets[v + 1]; ++k) {
      const Index e = m.node_edges[size_t(k)];
      if (m.edge_curve[size_t(e)] != c) continue;
      const auto &q = m.edges[size_t(e)];
      const Vec3 d = unit_or_zero((m.points[size_t(q[1])] - m.points[size_t(q[0])]) * double(dir[size_t(e)]));
      sum += d;  // unit directions: the tangent bisects the two edges whatever their lengths
      if (first_edge < 0) {
        first_edge = e;
        first_dir = d;
      }
    }
    // A cusp (edges folding back) has no average direction; fall back to one edge.
    m.node_tangent[v] = sum.norm() > 1e-8 ? Vec3(sum.normalized()) : first_dir;

    // Sides of the curve: along the oriented edge tail -> head, the left triangle is the one
    // whose outward (counter-clockwise) order contains tail -> head.
    const auto &q = m.edges[size_t(first_edge)];
    const Index tail = dir[size_t(first_edge)] > 0 ? q[0] : q[1];
    const Index head = dir[size_t(first_edge)] > 0 ? q[1] : q[0];
    const auto &two = m.edge_boundary_tris[size_t(first_edge)];
    const auto &t0 = m.boundary_tris[size_t(two[0])];
    bool t0_left = false;
    for (int i = 0; i < 3; ++i)
      if (t0[size_t(i)] == tail && t0[size_t((i + 1) % 3)] == head) t0_left = true;
    const Index left = t0_left ? two[0] : two[1], right = t0_left ? two[1] : two[0];
    // On a seam both sides are the same surface: both normals are its normal at v.
    m.node_side_normals[v] = {surface_normal(v, m.boundary_tri_surface[size_t(left)]),
                              surface_normal(v, m.boundary_tri_surface[size_t(right)])};
  }

  // Corner sharpness. A CAD vertex is often no geometric corner: where a fillet arc meets a
  // straight edge tangentially, or where only smooth seams meet. Such a vertex constrains no
  // frame and must not catch separatrices passing by. Sharp: at least one incident curve edge
  // whose two surfaces meet at more than 30 degrees, unless there are exactly two such edges and
  // they continue each other within 30 degrees.
  const double cos_sharp = std::cos(30.0 * 3.14159265358979323846 / 180.0);
  m.node_sharp_corner.assign(nn, 0);
  for (Index v : m.corner_nodes) {
    std::vector<Vec3> sharp_dirs;
    for (Index k = m.node_edge_offsets[size_t(v)]; k < m.node_edge_offsets[size_t(v) + 1]; ++k) {
      const Index e = m.node_edges[size_t(k)];
      if (m.edge_curve[size_t(e)] < 0) continue;
      const auto &two = m.edge_boundary_tris[size_t(e)];
      if (two[0] < 0 || two[1] < 0) continue;
      const Index s0 = m.boundary_tri_surface[size_t(two[0])], s1 = m.boundary_tri_surface[size_t(two[1])];
      if (s0 != s1 && surface_normal(size_t(v), s0).dot(surface_normal(size_t(v), s1)) < cos_sharp) {
        const auto &q = m.edges[size_t(e)];
        sharp_dirs.push_back(unit_or_zero(m.points[size_t(q[0] == v ? q[1] : q[0])] - m.points[size_t(v)]));
      }
    }
    const bool straight_through = sharp_dirs.size() == 2 && sharp_dirs[0].dot(sharp_dirs[1]) < -cos_sharp;
    m.node_sharp_corner[size_t(v)] = !sharp_dirs.empty() && !straight_through;
  }
}

}  // namespace detail
}  // namespace hb
