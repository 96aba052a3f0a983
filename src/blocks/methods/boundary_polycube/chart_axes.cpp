#include "blocks/methods/boundary_polycube/chart_axes.h"

namespace hb {

ChartAxes chart_axes(const TetMesh &mesh, const std::vector<int> &tri_axis) {
  const size_t n = size_t(mesh.num_nodes());
  ChartAxes a{std::vector<std::array<char, 3>>(n, std::array<char, 3>{{0, 0, 0}}),
              std::vector<DisjointSets<Index>>(3, DisjointSets<Index>(n))};
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b) {
    const int k = tri_axis[b];
    if (k < 0) continue;
    const auto &t = mesh.boundary_tris[b];
    for (Index v : t) a.on_axis[size_t(v)][size_t(k)] = 1;
    a.groups[size_t(k)].unite(t[0], t[1]);
    a.groups[size_t(k)].unite(t[0], t[2]);
  }
  return a;
}

}  // namespace hb
