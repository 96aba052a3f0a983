#include "blocks/hexing/structure_intervals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/clamped_count.h"
#include "core/disjoint_sets.h"
#include "core/error.h"

namespace hb {

namespace {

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

}  // namespace

StructureEdges assign_intervals(const BlockStructure &s, double hex_size, double max_nodes) {
  if (!(hex_size > 0) || !std::isfinite(hex_size))
    fail(Status::InvalidArgument, "mesh_blocks: the hex size must be positive and finite");
  StructureEdges out;
  auto &id = out.id;
  std::vector<std::array<std::array<Index, 4>, 3>> block_edges(s.blocks.size());
  for (size_t b = 0; b < s.blocks.size(); ++b)
    for (int a = 0; a < 3; ++a) {
      const auto edges = axis_edges(a);
      for (size_t k = 0; k < 4; ++k) {
        std::array<Index, 2> key{s.blocks[b][size_t(edges[k][0])], s.blocks[b][size_t(edges[k][1])]};
        if (key[0] > key[1]) std::swap(key[0], key[1]);
        const auto [it, added] = id.emplace(key, Index(out.corners.size()));
        if (added) out.corners.push_back(key);
        block_edges[b][size_t(a)][k] = it->second;
      }
    }
  // Parallel edges of a block share a class; the longest edge of a class sets its count.
  DisjointSets<Index> classes(out.corners.size());
  for (const auto &be : block_edges)
    for (const auto &axis : be)
      for (size_t k = 1; k < 4; ++k) classes.unite(axis[k], axis[0]);
  std::vector<double> longest(out.corners.size(), 0.0);
  for (size_t e = 0; e < out.corners.size(); ++e) {
    const double len = (s.corners[size_t(out.corners[e][1])] - s.corners[size_t(out.corners[e][0])]).norm();
    double &l = longest[size_t(classes.find(Index(e)))];
    l = std::max(l, len);
  }
  out.count.resize(out.corners.size());
  for (size_t e = 0; e < out.corners.size(); ++e)
    out.count[e] = clamped_count(std::round(longest[size_t(classes.find(Index(e)))] / hex_size), 1);
  // The grid's size, in doubles so that no product wraps, before anything is allocated for it.
  double nodes = double(s.corners.size());
  out.block_axis_edge.resize(s.blocks.size());
  out.block_counts.resize(s.blocks.size());
  for (size_t b = 0; b < s.blocks.size(); ++b) {
    double cells = 1;
    for (size_t a = 0; a < 3; ++a) {
      out.block_axis_edge[b][a] = block_edges[b][a][0];
      out.block_counts[b][a] = out.count[size_t(block_edges[b][a][0])];
      cells *= double(out.block_counts[b][a]);
    }
    nodes += cells;
  }
  if (!(nodes <= max_nodes)) {
    // Worded as every counted refusal (core/checked_size.h): "... would need N ...".
    char text[200];
    std::snprintf(text, sizeof text, "mesh_blocks: the hex size %.6g would need about %.3g hex nodes, more than the limit of %.3g; choose a larger hex size",
                  hex_size, nodes, max_nodes);
    fail(Status::OutOfMemory, text);
  }
  return out;
}

}  // namespace hb
