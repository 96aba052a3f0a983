#include "blocks/methods/stepped/stepped_extrusion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <utility>

namespace hb {

namespace {

constexpr double kAngleTol = 1e-3;  // as sweep_extrusion.cpp: "orthogonal to d" as a cosine deficit

Vec3 unit_normal(const TetMesh &mesh, size_t t) {
  const auto &f = mesh.boundary_tris[t];
  const Vec3 &a = mesh.points[size_t(f[0])], &b = mesh.points[size_t(f[1])], &c = mesh.points[size_t(f[2])];
  return (b - a).cross(c - a).normalized();
}

// The section of one slab: the lateral triangles cut by the plane at level w (strictly inside
// the slab, so no level triangle is cut). A node at exactly w counts as above it, so every cut
// triangle gives one segment between two cut edges; the segments chain into loops by their
// edges.
std::string slice_section(const TetMesh &mesh, const SteppedExtrusion &ex, double w,
                          std::vector<std::vector<Vec2>> &loops, std::vector<std::vector<char>> &feature,
                          double &max_seg) {
  using Key = std::pair<Index, Index>;
  std::map<Key, Key> next;
  std::map<Key, Vec2> point;
  auto key = [](Index a, Index b) { return a < b ? Key(a, b) : Key(b, a); };
  auto level = [&](Index v) { return ex.frame.level(mesh.points[size_t(v)]); };
  for (Index t : ex.lateral_tris) {
    const auto &f = mesh.boundary_tris[size_t(t)];
    // Seen from outside with d up, a triangle's counter-clockwise edges rise on its right:
    // the segment runs from the falling edge to the rising one, the section on its left.
    // (Decided from the order, not the cut points: a node at level w makes both cuts one point.)
    Key from, to;
    int cuts = 0;
    for (int k = 0; k < 3; ++k) {
      const Index a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
      const bool a_up = level(a) >= w, b_up = level(b) >= w;
      if (a_up == b_up) continue;
      const Key e = key(a, b);
      const double s = (w - level(a)) / (level(b) - level(a));
      point[e] = ex.frame.to2d((1 - s) * mesh.points[size_t(a)] + s * mesh.points[size_t(b)]);
      (b_up ? to : from) = e;
      ++cuts;
    }
    if (cuts == 0) continue;
    if (cuts != 2) return "a side triangle is cut three times";
    if (!next.emplace(from, to).second) return "a section outline is not a simple curve";
  }
  std::map<Key, char> used;
  max_seg = 0;
  for (const auto &kv : next) {
    if (used[kv.first]) continue;
    std::vector<Vec2> loop;
    std::vector<char> feat;
    Key e = kv.first;
    while (!used[e]) {
      used[e] = 1;
      const Vec2 p = point[e];
      // Cut points closer than round-off (a cut next to a node) are one point.
      const bool f = mesh.node_kind[size_t(e.first)] >= NodeKind::Curve && mesh.node_kind[size_t(e.second)] >= NodeKind::Curve;
      if (loop.empty() || (p - loop.back()).norm() > 1e-9 * mesh.bbox_diagonal) {
        loop.push_back(p);
        feat.push_back(f);
      } else if (f) {
        feat.back() = 1;
      }
      const auto it = next.find(e);
      if (it == next.end()) return "a section outline is open";
      e = it->second;
    }
    if (e != kv.first) return "a section outline is not a simple curve";
    if (loop.size() > 1 && (loop.front() - loop.back()).norm() <= 1e-9 * mesh.bbox_diagonal) {
      feat.front() = feat.front() || feat.back();
      loop.pop_back();
      feat.pop_back();
    }
    if (loop.size() < 3) return "a section outline loop has fewer than 3 points";
    for (size_t i = 0; i < loop.size(); ++i) max_seg = std::max(max_seg, (loop[i] - loop[(i + 1) % loop.size()]).norm());
    loops.push_back(std::move(loop));
    feature.push_back(std::move(feat));
  }
  return loops.empty() ? "a slab has no section" : "";
}

std::string try_axis(const TetMesh &mesh, const Vec3 &d, const std::vector<Vec3> &unit_n, SteppedExtrusion &ex) {
  ex = SteppedExtrusion();
  ex.frame.d = d;
  ex.frame.e1 = (std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(d).normalized();
  ex.frame.e2 = d.cross(ex.frame.e1);
  const double tol = 1e-3 * mesh.bbox_diagonal;
  // Level triangles (normal +-d), each on one plane; their planes sorted and merged within tol.
  std::vector<double> planes;
  double lo = 1e300;
  for (size_t t = 0; t < mesh.boundary_tris.size(); ++t) {
    for (Index v : mesh.boundary_tris[t]) lo = std::min(lo, mesh.points[size_t(v)].dot(d));
    if (std::abs(unit_n[t].dot(d)) < std::cos(kAngleTol)) {
      ex.lateral_tris.push_back(Index(t));
      continue;
    }
    double a = 1e300, b = -1e300;
    for (Index v : mesh.boundary_tris[t]) {
      a = std::min(a, mesh.points[size_t(v)].dot(d));
      b = std::max(b, mesh.points[size_t(v)].dot(d));
    }
    if (b - a > tol) return "a triangle with normal along d is not on a level plane";
    planes.push_back(0.5 * (a + b));
  }
  std::sort(planes.begin(), planes.end());
  for (double p : planes)
    if (ex.levels.empty() || p - ex.levels.back() > tol) ex.levels.push_back(p);
  if (ex.levels.size() < 3) return std::to_string(ex.levels.size()) + " level planes (a stepped extrusion has at least 3)";
  if (ex.levels.front() - lo > tol) return "the lowest point is below the lowest level plane";
  ex.frame.origin = ex.levels.front() * d;
  const double bottom = ex.levels.front();
  for (double &l : ex.levels) l -= bottom;
  ex.frame.height = ex.levels.back();
  // Side surfaces parallel to d. A side triangle may cross a step level: a side surface that
  // both slabs share is not cut there.
  const std::string parallel = sides_parallel(mesh, d, unit_n, ex.lateral_tris);
  if (!parallel.empty()) return parallel;
  // Sections, and every side node on the section of its slab (the section does not change
  // within a slab): within the sagitta of the outline's segments, as for one slab.
  const size_t slabs = ex.levels.size() - 1;
  ex.sections.resize(slabs);
  ex.max_segment.resize(slabs);
  ex.on_feature.resize(slabs);
  for (size_t s = 0; s < slabs; ++s) {
    const std::string r = slice_section(mesh, ex, 0.5 * (ex.levels[s] + ex.levels[s + 1]), ex.sections[s],
                                        ex.on_feature[s], ex.max_segment[s]);
    if (!r.empty()) return "slab " + std::to_string(s) + ": " + r;
  }
  // A side node at a step level is on the section of one of the two slabs there.
  for (Index t : ex.lateral_tris)
    for (Index v : mesh.boundary_tris[size_t(t)]) {
      const Vec3 &p = mesh.points[size_t(v)];
      const double l = ex.frame.level(p);
      double dist = 1e300, excess = 1e300;  // distance to the best section, beyond its tolerance
      for (size_t s = 0; s < slabs; ++s) {
        if (l < ex.levels[s] - tol || l > ex.levels[s + 1] + tol) continue;
        const double ds = distance_to_loops(ex.sections[s], ex.frame.to2d(p));
        if (ds - (tol + 0.1 * ex.max_segment[s]) < excess) {
          dist = ds;
          excess = ds - (tol + 0.1 * ex.max_segment[s]);
        }
      }
      if (excess > 0)
        return "a section changes along the axis within a slab (node " + std::to_string(v) + " at level " + std::to_string(l) + " is " +
               std::to_string(dist) + " off it)";
    }
  return "";
}

}  // namespace

std::string detect_stepped_extrusion(const TetMesh &mesh, SteppedExtrusion &ex) {
  const size_t nt = mesh.boundary_tris.size();
  std::vector<Vec3> unit_n(nt);
  for (size_t t = 0; t < nt; ++t) unit_n[t] = unit_normal(mesh, t);
  // Candidate axes: the normals of planar surfaces, either sign (the levels are sorted along
  // the axis): the one nearer (1, 1, 1).
  std::vector<Vec3> axes = planar_surface_axes(mesh);
  for (Vec3 &a : axes)
    if (a.dot(Vec3(1, 1, 1)) < 0) a = -a;
  if (axes.empty()) return "not a stepped extrusion: no planar surface";
  const std::string why = first_axis(axes, [&](const Vec3 &a) { return try_axis(mesh, a, unit_n, ex); });
  if (why.empty()) return why;
  return "not a stepped extrusion: " + why;
}

}  // namespace hb
