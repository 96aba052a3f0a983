#include "blocks/hexing/structure_intervals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "blocks/hexing/curvature_intervals.h"
#include "blocks/kernels/coons_patch.h"
#include "blocks/planar/arc_length.h"
#include "core/clamped_count.h"
#include "core/disjoint_sets.h"
#include "core/error.h"

namespace hb {

namespace {

// Samples along each edge of a face for its middle lines.
constexpr int kMiddleSamples = 16;

// The 4 edges of a block along axis a, each as (corner at local coordinate 0, corner at 1).
std::array<std::array<int, 2>, 4> axis_edges(int a) {
  std::array<std::array<int, 2>, 4> e{};
  int n = 0;
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < 2; ++q) {
      int lo[3], hi[3];
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      lo[a] = 0, hi[a] = 1, lo[b] = hi[b] = p, lo[c] = hi[c] = q;
      e[size_t(n++)] = {block_corner_at(lo[0], lo[1], lo[2]), block_corner_at(hi[0], hi[1], hi[2])};
    }
  return e;
}

std::array<Index, 2> edge_key(Index a, Index b) { return a < b ? std::array<Index, 2>{a, b} : std::array<Index, 2>{b, a}; }

double path_length(const std::vector<Vec3> &p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// The edge from corner a to corner b, sampled by arc length.
std::vector<Vec3> sampled_path(const BlockStructure &s, Index a, Index b) {
  std::vector<Vec3> p = s.edge_path(edge_key(a, b));
  if (a > b) std::reverse(p.begin(), p.end());
  return by_arc_length(p, kMiddleSamples);
}

// The middle lines of the face with corners c at (u, v) = (0,0), (1,0), (1,1), (0,1): [0] along
// u at v = 1/2, [1] along v at u = 1/2, on the Coons patch of its edges.
std::array<std::vector<Vec3>, 2> middle_lines(const BlockStructure &s, const std::array<Index, 4> &c) {
  const std::vector<Vec3> bottom = sampled_path(s, c[0], c[1]), top = sampled_path(s, c[3], c[2]),
                          left = sampled_path(s, c[0], c[3]), right = sampled_path(s, c[1], c[2]);
  const int n = kMiddleSamples;
  const auto x = [&](int i, int j) {
    return coons_patch(double(i) / n, double(j) / n, bottom[size_t(i)], top[size_t(i)], left[size_t(j)], right[size_t(j)],
                       bottom[0], bottom[size_t(n)], top[size_t(n)], top[0]);
  };
  std::array<std::vector<Vec3>, 2> lines;
  for (int t = 0; t <= n; ++t) {
    lines[0].push_back(x(t, n / 2));
    lines[1].push_back(x(n / 2, t));
  }
  return lines;
}

// Raises the longest line and the turning count of the classes across each block face that has
// a curved edge (a face of straight edges is bilinear: its middle line, the mean of two
// opposite edges, is no longer than the longer of them).
void count_middle_lines(const BlockStructure &s, const std::vector<std::array<std::array<Index, 4>, 3>> &block_edges,
                        DisjointSets<Index> &classes, double hex_size, double max_turn, const EntityPlacer &onto,
                        std::vector<double> &longest, std::vector<int> &turning) {
  if (s.edge_paths.empty()) return;
  std::set<std::array<Index, 4>> seen;
  for (size_t b = 0; b < s.blocks.size(); ++b)
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        const int a1 = d == 0 ? 1 : 0, a2 = d == 2 ? 1 : 2;
        const std::array<Index, 4> c = block_face_corners(s.blocks[b], d, side);
        std::array<Index, 4> key = c;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) continue;
        bool curved = false;
        for (size_t k = 0; k < 4; ++k) curved = curved || s.edge_paths.count(edge_key(c[k], c[(k + 1) % 4]));
        if (!curved) continue;
        const auto on = s.boundary_faces.find(key);
        std::array<std::vector<Vec3>, 2> lines = middle_lines(s, c);
        for (int m = 0; m < 2; ++m) {
          if (on != s.boundary_faces.end() && onto)
            for (Vec3 &p : lines[size_t(m)]) onto(on->second, p);
          const Index cls = classes.find(block_edges[b][size_t(m == 0 ? a1 : a2)][0]);
          longest[size_t(cls)] = std::max(longest[size_t(cls)], path_length(lines[size_t(m)]));
          if (on != s.boundary_faces.end() && max_turn > 0)
            turning[size_t(cls)] = std::max(turning[size_t(cls)], curvature_intervals(lines[size_t(m)], hex_size, max_turn));
        }
      }
}

// Throws OutOfMemory when the grid of these counts has more than max_nodes nodes; counted in
// doubles so that no product wraps, before anything is allocated for it.
void check_grid_size(const BlockStructure &s, const StructureEdges &out, double hex_size, double max_nodes) {
  double nodes = double(s.corners.size());
  for (size_t b = 0; b < s.blocks.size(); ++b) {
    double cells = 1;
    for (size_t a = 0; a < 3; ++a) cells *= double(out.block_counts[b][a]);
    nodes += cells;
  }
  if (!(nodes <= max_nodes)) {
    // Worded as every counted refusal (core/checked_size.h): "... would need N ...".
    char text[200];
    std::snprintf(text, sizeof text, "mesh_blocks: the hex size %.6g would need about %.3g hex nodes, more than the limit of %.3g; choose a larger hex size",
                  hex_size, nodes, max_nodes);
    fail(Status::OutOfMemory, text);
  }
}

}  // namespace

StructureEdges assign_intervals(const BlockStructure &s, double hex_size, double max_nodes, double max_turn,
                                const EntityPlacer &onto) {
  if (!(hex_size > 0) || !std::isfinite(hex_size))
    fail(Status::InvalidArgument, "mesh_blocks: the hex size must be positive and finite");
  StructureEdges out;
  auto &id = out.id;
  std::vector<std::array<std::array<Index, 4>, 3>> block_edges(s.blocks.size());
  for (size_t b = 0; b < s.blocks.size(); ++b)
    for (int a = 0; a < 3; ++a) {
      const auto edges = axis_edges(a);
      for (size_t k = 0; k < 4; ++k) {
        const std::array<Index, 2> key = edge_key(s.blocks[b][size_t(edges[k][0])], s.blocks[b][size_t(edges[k][1])]);
        const auto [it, added] = id.emplace(key, Index(out.corners.size()));
        if (added) out.corners.push_back(key);
        block_edges[b][size_t(a)][k] = it->second;
      }
    }
  // Parallel edges of a block share a class; the longest line of a class sets its count.
  DisjointSets<Index> classes(out.corners.size());
  for (const auto &be : block_edges)
    for (const auto &axis : be)
      for (size_t k = 1; k < 4; ++k) classes.unite(axis[k], axis[0]);
  std::vector<double> longest(out.corners.size(), 0.0);
  std::vector<int> turning(out.corners.size(), 1);
  for (size_t e = 0; e < out.corners.size(); ++e) {
    const size_t cls = size_t(classes.find(Index(e)));
    const auto path = s.edge_paths.find(out.corners[e]);
    const double len = path != s.edge_paths.end()
                           ? path_length(path->second)
                           : (s.corners[size_t(out.corners[e][1])] - s.corners[size_t(out.corners[e][0])]).norm();
    longest[cls] = std::max(longest[cls], len);
    if (max_turn > 0 && path != s.edge_paths.end() && s.boundary_edges.count(out.corners[e]))
      turning[cls] = std::max(turning[cls], curvature_intervals(path->second, hex_size, max_turn));
  }
  count_middle_lines(s, block_edges, classes, hex_size, max_turn, onto, longest, turning);
  out.count.resize(out.corners.size());
  for (size_t e = 0; e < out.corners.size(); ++e) {
    const size_t cls = size_t(classes.find(Index(e)));
    out.count[e] = std::max(turning[cls], clamped_count(std::round(longest[cls] / hex_size), 1));
  }
  // The structure's own counts hold for the whole class: as lower bounds, or with a placement
  // map, which is made for them, as the counts.
  std::vector<int> given(out.corners.size(), 0);
  for (const auto &kv : s.edge_intervals) {
    const auto it = id.find(kv.first);
    if (it == id.end()) continue;
    int &g = given[size_t(classes.find(it->second))];
    g = std::max(g, kv.second);
  }
  for (size_t e = 0; e < out.corners.size(); ++e) {
    const int g = given[size_t(classes.find(Index(e)))];
    if (g > 0) out.count[e] = s.placement ? g : std::max(out.count[e], g);
  }
  out.block_axis_edge.resize(s.blocks.size());
  out.block_counts.resize(s.blocks.size());
  for (size_t b = 0; b < s.blocks.size(); ++b)
    for (size_t a = 0; a < 3; ++a) {
      out.block_axis_edge[b][a] = block_edges[b][a][0];
      out.block_counts[b][a] = out.count[size_t(block_edges[b][a][0])];
    }
  check_grid_size(s, out, hex_size, max_nodes);
  return out;
}

}  // namespace hb
