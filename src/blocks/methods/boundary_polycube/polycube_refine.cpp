#include "blocks/methods/boundary_polycube/polycube_refine.h"

#include <algorithm>
#include <array>

#include "blocks/methods/boundary_polycube/chart_axes.h"
#include "core/error.h"
#include "mesh/mesh_input.h"

namespace hb {

namespace {

using Triple = std::array<Index, 3>;

Triple sorted(Triple t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Inner edges whose ends lie, for some axis k, on axis-k charts joined through the boundary.
std::vector<std::array<Index, 2>> find_chords(const TetMesh &mesh, ChartAxes &a) {
  std::vector<std::array<Index, 2>> chords;
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    if (mesh.edge_boundary_tris[e][0] >= 0) continue;  // a boundary edge
    const Index u = mesh.edges[e][0], v = mesh.edges[e][1];
    for (size_t k = 0; k < 3; ++k)
      if (a.joined(int(k), u, v)) {
        chords.push_back(mesh.edges[e]);
        break;
      }
  }
  return chords;
}

// Boundary triangles whose three corners each lie on charts of two axes or more.
std::vector<Index> find_corner_triangles(const TetMesh &mesh, const ChartAxes &a) {
  std::vector<Index> tris;
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
    bool pinned = true;
    for (Index v : mesh.boundary_tris[b]) {
      const auto &ax = a.on_axis[size_t(v)];
      pinned = pinned && ax[0] + ax[1] + ax[2] >= 2;
    }
    if (pinned) tris.push_back(Index(b));
  }
  return tris;
}

// The tets under construction, with the tets that hold each node (appended as tets are made).
struct Splitter {
  std::vector<std::array<Index, 4>> tets;
  std::vector<std::vector<Index>> node_tets;
  std::vector<double> xyz;

  Index add_node(const Vec3 &p) {
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    node_tets.emplace_back();
    return Index(node_tets.size() - 1);
  }
  void replace(Index t, Index from, Index to) {
    auto &tet = tets[size_t(t)];
    *std::find(tet.begin(), tet.end(), from) = to;
    auto &at = node_tets[size_t(from)];
    at.erase(std::find(at.begin(), at.end(), t));
    node_tets[size_t(to)].push_back(t);
  }
  Index copy(Index t) {
    const Index c = Index(tets.size());
    tets.push_back(tets[size_t(t)]);
    for (Index v : tets.back()) node_tets[size_t(v)].push_back(c);
    return c;
  }
  // The tets holding every node of `nodes`.
  template <size_t N>
  std::vector<Index> holding(const std::array<Index, N> &nodes) const {
    std::vector<Index> out;
    for (Index t : node_tets[size_t(nodes[0])]) {
      const auto &tet = tets[size_t(t)];
      bool all = true;
      for (Index v : nodes) all = all && std::find(tet.begin(), tet.end(), v) != tet.end();
      if (all) out.push_back(t);
    }
    return out;
  }
};

}  // namespace

PolycubeRefinement refine_for_polycube(const TetMesh &mesh, const std::vector<Index> &tri_chart,
                                       const std::vector<int> &chart_axis,
                                       const std::vector<std::array<Index, 2>> &also_split) {
  std::vector<int> tri_axis(mesh.boundary_tris.size());
  for (size_t b = 0; b < tri_axis.size(); ++b) tri_axis[b] = chart_axis[size_t(tri_chart[b])];
  ChartAxes axes = chart_axes(mesh, tri_axis);
  std::vector<std::array<Index, 2>> chords = find_chords(mesh, axes);
  chords.insert(chords.end(), also_split.begin(), also_split.end());
  std::sort(chords.begin(), chords.end());
  chords.erase(std::unique(chords.begin(), chords.end()), chords.end());
  const std::vector<Index> corner_tris = find_corner_triangles(mesh, axes);

  Splitter s;
  s.tets = mesh.tets;
  s.node_tets.resize(mesh.points.size());
  for (const Vec3 &p : mesh.points) s.xyz.insert(s.xyz.end(), {p.x(), p.y(), p.z()});
  for (size_t t = 0; t < s.tets.size(); ++t)
    for (Index v : s.tets[t]) s.node_tets[size_t(v)].push_back(Index(t));

  // A chord's tets each become two, one on either side of the midpoint (the same orientation:
  // the midpoint lies on the edge). A chord is no boundary edge, so no boundary triangle
  // changes.
  for (const auto &c : chords) {
    const Index m = s.add_node(0.5 * (mesh.points[size_t(c[0])] + mesh.points[size_t(c[1])]));
    for (Index t : s.holding(c)) {
      const Index other = s.copy(t);
      s.replace(t, c[1], m);      // t keeps the half at c[0]
      s.replace(other, c[0], m);  // the copy, the half at c[1]
    }
  }
  // A corner triangle's tet (after the chord splits, still exactly one holds it) becomes three,
  // each with one corner of the triangle moved to its centroid; the three parts of the
  // triangle keep its chart.
  std::vector<std::pair<Triple, Index>> chart_of;
  chart_of.reserve(mesh.boundary_tris.size() + 2 * corner_tris.size());
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) chart_of.emplace_back(sorted(mesh.boundary_tris[b]), tri_chart[b]);
  for (Index b : corner_tris) {
    const Triple &tri = mesh.boundary_tris[size_t(b)];
    const std::vector<Index> held = s.holding(tri);
    if (held.size() != 1) fail(Status::Internal, "mesh_blocks: a boundary triangle is held by no single tet");
    const Index m = s.add_node((mesh.points[size_t(tri[0])] + mesh.points[size_t(tri[1])] + mesh.points[size_t(tri[2])]) / 3.0);
    const Index t = held[0], t1 = s.copy(t), t2 = s.copy(t);
    s.replace(t, tri[0], m);
    s.replace(t1, tri[1], m);
    s.replace(t2, tri[2], m);
    for (int i = 0; i < 3; ++i) {
      Triple part = tri;
      part[size_t(i)] = m;
      chart_of.emplace_back(sorted(part), tri_chart[size_t(b)]);
    }
  }

  MeshInput input;
  input.xyz = std::move(s.xyz);
  input.tets.reserve(4 * s.tets.size());
  for (const auto &t : s.tets) input.tets.insert(input.tets.end(), t.begin(), t.end());
  PolycubeRefinement out;
  out.num_chords = Index(chords.size());
  out.num_corner_triangles = Index(corner_tris.size());
  out.mesh = build_topology(input, Progress());

  // The boundary triangles by their nodes (a split triangle's own entry is left unused).
  std::sort(chart_of.begin(), chart_of.end());
  out.tri_chart.resize(out.mesh.boundary_tris.size());
  for (size_t b = 0; b < out.mesh.boundary_tris.size(); ++b) {
    const Triple key = sorted(out.mesh.boundary_tris[b]);
    const auto it = std::lower_bound(chart_of.begin(), chart_of.end(), std::make_pair(key, Index(-1)));
    if (it == chart_of.end() || it->first != key)
      fail(Status::Internal, "mesh_blocks: the polycube refinement changed the boundary");
    out.tri_chart[b] = it->second;
  }
  return out;
}

}  // namespace hb
