#include "blocks/planar/sweep_extrusion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace hb {

namespace {

// Angular tolerance of "parallel"/"orthogonal" (radians, as a sine or a cosine deficit).
constexpr double kAngleTol = 1e-3;

Vec3 tri_normal(const TetMesh &mesh, Index t) {
  const auto &f = mesh.boundary_tris[size_t(t)];
  const Vec3 &a = mesh.points[size_t(f[0])], &b = mesh.points[size_t(f[1])], &c = mesh.points[size_t(f[2])];
  return (b - a).cross(c - a);  // outward, length twice the area
}

// Closed loops of the cap outline: edges of cap triangles whose other boundary triangle is off
// the cap, directed so that the cap is on their left seen from +d.
std::string outline_loops(const TetMesh &mesh, const std::vector<char> &in_cap, bool bottom,
                          std::vector<std::vector<Index>> &loops) {
  std::map<Index, Index> next;  // one outgoing outline edge per node on a simple outline
  for (size_t t = 0; t < in_cap.size(); ++t) {
    if (!in_cap[t]) continue;
    const auto &f = mesh.boundary_tris[t];
    for (int k = 0; k < 3; ++k) {
      const Index a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
      const Index e = mesh.find_edge(a, b);
      const auto &bt = mesh.edge_boundary_tris[size_t(e)];
      const Index other = bt[0] == Index(t) ? bt[1] : bt[0];
      if (other >= 0 && in_cap[size_t(other)]) continue;
      // Seen from +d the bottom triangles (outward -d) turn clockwise: the cap is right of a->b.
      const Index from = bottom ? b : a, to = bottom ? a : b;
      if (!next.emplace(from, to).second) return "the cap outline is not a simple curve (node " + std::to_string(from) + ")";
    }
  }
  std::map<Index, char> used;
  for (const auto &kv : next) {
    if (used[kv.first]) continue;
    std::vector<Index> loop;
    Index v = kv.first;
    while (!used[v]) {
      used[v] = 1;
      loop.push_back(v);
      const auto it = next.find(v);
      if (it == next.end()) return "the cap outline is open at node " + std::to_string(v);
      v = it->second;
    }
    if (v != kv.first) return "the cap outline is not a simple curve (node " + std::to_string(v) + ")";
    loops.push_back(std::move(loop));
  }
  return loops.empty() ? "a cap has no outline" : "";
}

// Width of triangle t seen along d: twice its projected area over its longest projected edge.
double projected_width(const TetMesh &mesh, const Vec3 &d, Index t) {
  const auto &f = mesh.boundary_tris[size_t(t)];
  Vec3 q[3];
  for (int k = 0; k < 3; ++k) {
    q[k] = mesh.points[size_t(f[size_t(k)])];
    q[k] -= q[k].dot(d) * d;
  }
  const double longest = std::max({(q[1] - q[0]).norm(), (q[2] - q[1]).norm(), (q[0] - q[2]).norm()});
  return longest > 0 ? (q[1] - q[0]).cross(q[2] - q[0]).norm() / longest : 0.0;
}

}  // namespace

std::string sides_parallel(const TetMesh &mesh, const Vec3 &d, const std::vector<Vec3> &unit_n,
                           const std::vector<Index> &side_tris, double chord_width) {
  for (Index t : side_tris) {
    bool surface_node = false;
    for (Index v : mesh.boundary_tris[size_t(t)]) {
      if (mesh.node_kind[size_t(v)] != NodeKind::Surface) continue;
      surface_node = true;
      if (std::abs(mesh.node_normal[size_t(v)].dot(d)) <= 0.05) continue;
      // A node whose chord triangles are all thin along d (chords of a curved side, skewed
      // across it) is on a parallel side, however much they tilt.
      bool chords = chord_width > 0;
      for (Index k = mesh.node_btri_offsets[size_t(v)]; chords && k < mesh.node_btri_offsets[size_t(v) + 1]; ++k)
        chords = projected_width(mesh, d, mesh.node_btris[size_t(k)]) <= chord_width;
      if (!chords) return "a side surface is not parallel to the axis (node " + std::to_string(v) + ")";
    }
    if (!surface_node && std::abs(unit_n[size_t(t)].dot(d)) > 0.2 &&
        !(chord_width > 0 && projected_width(mesh, d, t) <= chord_width))
      return "a side triangle is not parallel to the axis";
  }
  return "";
}

namespace {

// Tries axis d (bottom cap: outward normal -d). Empty string on success.
std::string try_axis(const TetMesh &mesh, const Vec3 &d, const std::vector<Vec3> &unit_n, Extrusion &ex) {
  const size_t nt = mesh.boundary_tris.size();
  std::vector<char> cap[2] = {std::vector<char>(nt, 0), std::vector<char>(nt, 0)};
  ex.lateral_tris.clear();
  for (size_t t = 0; t < nt; ++t) {
    const double c = unit_n[t].dot(d);
    if (c < -std::cos(kAngleTol)) cap[0][t] = 1;
    else if (c > std::cos(kAngleTol)) cap[1][t] = 1;
    else ex.lateral_tris.push_back(Index(t));
  }
  ex.d = d;
  ex.e1 = (std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(d).normalized();
  ex.e2 = d.cross(ex.e1);
  const double tol = 1e-3 * mesh.bbox_diagonal;
  // Each cap: planar (all its nodes on one level); the bottom is the lower one.
  double lev[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    double lo = 1e300, hi = -1e300;
    for (size_t t = 0; t < nt; ++t)
      if (cap[s][t])
        for (Index v : mesh.boundary_tris[t]) {
          const double l = mesh.points[size_t(v)].dot(d);
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
    if (lo > hi) return "no cap with normal " + std::string(s ? "+d" : "-d");
    if (hi - lo > tol) return "the triangles with normal " + std::string(s ? "+d" : "-d") + " are not on one plane";
    lev[s] = 0.5 * (lo + hi);
  }
  if (!(lev[1] - lev[0] > tol)) return "the caps are not below/above each other along d";
  ex.height = lev[1] - lev[0];
  for (size_t t = 0; t < nt; ++t)
    if (cap[0][t]) {
      const Vec3 &p = mesh.points[size_t(mesh.boundary_tris[t][0])];
      ex.origin = p - (p.dot(d) - lev[0]) * d;
      break;
    }
  for (int s = 0; s < 2; ++s) {
    ex.outline[s].clear();
    const std::string r = outline_loops(mesh, cap[s], s == 0, ex.outline[s]);
    if (!r.empty()) return r;
  }
  // The cross-section does not change: every side node projects onto the bottom outline. The
  // outline is a polygon through points of a possibly curved section, so a node of the side
  // surface may stand off it by the sagitta of the nearest outline segment.
  std::vector<std::vector<Vec2>> loops2d;
  double max_seg = 0;
  for (const auto &loop : ex.outline[0]) {
    loops2d.emplace_back();
    for (size_t i = 0; i < loop.size(); ++i) {
      loops2d.back().push_back(ex.to2d(mesh.points[size_t(loop[i])]));
      max_seg = std::max(max_seg, (mesh.points[size_t(loop[i])] - mesh.points[size_t(loop[(i + 1) % loop.size()])]).norm());
    }
  }
  const double side_tol = tol + 0.1 * max_seg;
  // Lateral surfaces parallel to d: at every surface node of a lateral triangle, the node
  // normal is orthogonal to d. A triangle with no surface node (all on curves) has only its
  // own normal, a looser bound: the chords of a curved surface tilt (a skewed triangle on a
  // hole of radius 0.1 meshed at 0.08 tilts by 0.22, which its nodes' normals do not). Where
  // they tilt more (a hole of radius 0.1 meshed at 0.1: node normals 0.06 off, triangles
  // 0.21), a triangle is still a chord of the side when it is no wider along d than two side
  // tolerances: its three nodes within side_tol of the outline, on either side of it (and the
  // test below puts every node there).
  const std::string parallel = sides_parallel(mesh, d, unit_n, ex.lateral_tris, 2 * side_tol);
  if (!parallel.empty()) return parallel;
  for (Index t : ex.lateral_tris)
    for (Index v : mesh.boundary_tris[size_t(t)]) {
      const double dist = distance_to_loops(loops2d, ex.to2d(mesh.points[size_t(v)]));
      if (dist > side_tol)
        return "the cross-section changes along the axis (node " + std::to_string(v) + " is " + std::to_string(dist) +
               " off the bottom outline)";
    }
  return "";
}

}  // namespace

double distance_to_loops(const std::vector<std::vector<Vec2>> &loops, const Vec2 &q) {
  double best = 1e300;
  for (const auto &loop : loops)
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec2 &a = loop[i], &b = loop[(i + 1) % loop.size()];
      const Vec2 ab = b - a;
      const double s = ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (a + s * ab - q).norm());
    }
  return best;
}

std::string planar_cap(const TetMesh &mesh, const std::vector<char> &in_cap, Extrusion &ex) {
  ex = Extrusion();
  Vec3 mean = Vec3::Zero();
  for (size_t t = 0; t < in_cap.size(); ++t)
    if (in_cap[t]) mean += tri_normal(mesh, Index(t));
  if (!(mean.norm() > 0)) return "the cap has no area";
  mean.normalize();
  const double tol = 1e-3 * mesh.bbox_diagonal;
  double lo = 1e300, hi = -1e300;
  for (size_t t = 0; t < in_cap.size(); ++t) {
    if (!in_cap[t]) continue;
    if (tri_normal(mesh, Index(t)).normalized().dot(mean) < std::cos(kAngleTol)) return "the cap is not planar";
    for (Index v : mesh.boundary_tris[t]) {
      lo = std::min(lo, mesh.points[size_t(v)].dot(mean));
      hi = std::max(hi, mesh.points[size_t(v)].dot(mean));
    }
  }
  if (hi - lo > tol) return "the cap is not planar";
  ex.d = -mean;
  ex.e1 = (std::abs(ex.d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(ex.d).normalized();
  ex.e2 = ex.d.cross(ex.e1);
  const double level = 0.5 * (lo + hi);
  for (size_t t = 0; t < in_cap.size(); ++t)
    if (in_cap[t]) {
      const Vec3 &p = mesh.points[size_t(mesh.boundary_tris[t][0])];
      ex.origin = p - (p.dot(mean) - level) * mean;
      break;
    }
  return outline_loops(mesh, in_cap, true, ex.outline[0]);
}

std::string extrusion_along(const TetMesh &mesh, const Vec3 &d, Extrusion &ex) {
  std::vector<Vec3> unit_n(mesh.boundary_tris.size());
  for (size_t t = 0; t < unit_n.size(); ++t) unit_n[t] = tri_normal(mesh, Index(t)).normalized();
  return try_axis(mesh, d, unit_n, ex);
}

std::vector<Vec3> planar_surface_axes(const TetMesh &mesh) {
  const size_t nt = mesh.boundary_tris.size();
  std::vector<Vec3> unit_n(nt);
  for (size_t t = 0; t < nt; ++t) unit_n[t] = tri_normal(mesh, Index(t)).normalized();
  // Planar surfaces: all triangles within the angle tolerance of their mean; each axis once.
  std::vector<Vec3> mean(size_t(mesh.num_surfaces), Vec3::Zero());
  for (size_t t = 0; t < nt; ++t) mean[size_t(mesh.boundary_tri_surface[t])] += tri_normal(mesh, Index(t));
  std::vector<char> planar(size_t(mesh.num_surfaces), 1);
  for (auto &m : mean) m.normalize();
  for (size_t t = 0; t < nt; ++t) {
    const size_t s = size_t(mesh.boundary_tri_surface[t]);
    if (unit_n[t].dot(mean[s]) < std::cos(kAngleTol)) planar[s] = 0;
  }
  std::vector<Vec3> axes;
  for (size_t s = 0; s < mean.size(); ++s) {
    if (!planar[s]) continue;
    bool seen = false;
    for (const Vec3 &a : axes) seen = seen || std::abs(a.dot(mean[s])) > std::cos(kAngleTol);
    if (!seen) axes.push_back(mean[s]);
  }
  return axes;
}

std::string first_axis(const std::vector<Vec3> &axes, const std::function<std::string(const Vec3 &)> &try_one) {
  std::string why;
  for (const Vec3 &a : axes) {
    const std::string r = try_one(a);
    if (r.empty()) return r;
    char axis[96];
    std::snprintf(axis, sizeof axis, "along (%.3f, %.3f, %.3f): ", a.x(), a.y(), a.z());
    why += (why.empty() ? "" : "; ") + std::string(axis) + r;
  }
  return why;
}

std::string detect_extrusion(const TetMesh &mesh, Extrusion &ex) {
  const size_t nt = mesh.boundary_tris.size();
  std::vector<Vec3> unit_n(nt);
  for (size_t t = 0; t < nt; ++t) unit_n[t] = tri_normal(mesh, Index(t)).normalized();
  // Candidate axes: the normals of planar surfaces; d points into the domain from the cap it
  // was taken from.
  std::vector<Vec3> axes = planar_surface_axes(mesh);
  for (Vec3 &a : axes) a = -a;
  if (axes.empty()) return "not an extrusion: no planar surface";
  const std::string why = first_axis(axes, [&](const Vec3 &a) { return try_axis(mesh, a, unit_n, ex); });
  return why.empty() ? why : "not an extrusion: " + why;
}

}  // namespace hb
