// What a polycube map makes of its charts node by node: per node, the axes of the charts
// around it; per axis k, the classes of nodes joined through the axis-k charts (the map gives
// each class one u_k). The labelling's cleaning and the refinement both ask it.
#pragma once
#include <array>
#include <vector>

#include "core/disjoint_sets.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct ChartAxes {
  std::vector<std::array<char, 3>> on_axis;  // per node
  std::vector<DisjointSets<Index>> groups;   // per axis

  // Whether nodes u and v lie on axis-k charts joined through the boundary.
  bool joined(int k, Index u, Index v) {
    return on_axis[size_t(u)][size_t(k)] && on_axis[size_t(v)][size_t(k)] &&
           groups[size_t(k)].find(u) == groups[size_t(k)].find(v);
  }
};

// tri_axis: per boundary triangle of mesh, the axis its chart is flattened along (-1: none).
ChartAxes chart_axes(const TetMesh &mesh, const std::vector<int> &tri_axis);

}  // namespace hb
