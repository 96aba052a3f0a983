// Node -> hexes incidence of a hex mesh (compressed rows), for the passes that move one node
// at a time and judge the move by the hexes around it (smoothing, untangling).
#pragma once
#include <array>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

struct NodeHexes {
  std::vector<Index> start;  // node v's hexes are hexes[start[v] .. start[v + 1])
  std::vector<Index> hexes;

  NodeHexes(size_t num_nodes, const std::vector<std::array<Index, 8>> &hex_nodes) : start(num_nodes + 1, 0) {
    for (const auto &h : hex_nodes)
      for (Index v : h) ++start[size_t(v) + 1];
    for (size_t v = 0; v < num_nodes; ++v) start[v + 1] += start[v];
    hexes.resize(size_t(start.back()));
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (size_t h = 0; h < hex_nodes.size(); ++h)
      for (Index v : hex_nodes[h]) hexes[size_t(fill[size_t(v)]++)] = Index(h);
  }
};

}  // namespace hb
