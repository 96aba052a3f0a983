#include "grid_tet_mesh.h"

#include <algorithm>
#include <vector>

namespace hbtest {
using namespace hb;
namespace {

// CSR node -> incident edges (ascending edge ids), from mesh.edges.
void build_adjacency(TetMesh &m, Index n) {
  m.node_edge_offsets.assign(n + 1, 0);
  for (const auto &e : m.edges) {
    ++m.node_edge_offsets[e[0] + 1];
    ++m.node_edge_offsets[e[1] + 1];
  }
  for (Index v = 0; v < n; ++v) m.node_edge_offsets[v + 1] += m.node_edge_offsets[v];
  m.node_edges.assign(m.node_edge_offsets[n], 0);
  std::vector<Index> fill(m.node_edge_offsets.begin(), m.node_edge_offsets.end() - 1);
  for (Index e = 0; e < Index(m.edges.size()); ++e) {
    m.node_edges[fill[m.edges[e][0]]++] = e;
    m.node_edges[fill[m.edges[e][1]]++] = e;
  }
}

}  // namespace

TetMesh grid_tet_mesh(int n) {
  TetMesh m;
  const Index nn = Index(n) * n * n;
  auto id = [n](int i, int j, int k) { return Index((k * n + j) * n + i); };
  m.points.resize(nn);
  m.node_kind.resize(nn);
  m.node_sharp_corner.assign(nn, 0);
  m.node_normal.assign(nn, Vec3::Zero());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Index v = id(i, j, k);
        m.points[v] = Vec3(i, j, k);
        const int c[3] = {i, j, k};
        int on = 0;
        Vec3 normal = Vec3::Zero();
        for (int a = 0; a < 3; ++a) {
          if (c[a] == 0) normal[a] = -1, ++on;
          if (c[a] == n - 1) normal[a] = 1, ++on;
        }
        m.node_kind[v] = on == 0 ? NodeKind::Inner : on == 1 ? NodeKind::Surface : on == 2 ? NodeKind::Curve : NodeKind::Corner;
        if (on == 1) m.node_normal[v] = normal;
        m.node_sharp_corner[v] = on == 3;
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int d = 1; d < 8; ++d) {
          const int di = d & 1, dj = (d >> 1) & 1, dk = (d >> 2) & 1;
          if (i + di < n && j + dj < n && k + dk < n) m.edges.push_back({id(i, j, k), id(i + di, j + dj, k + dk)});
        }
  std::sort(m.edges.begin(), m.edges.end());
  build_adjacency(m, nn);
  return m;
}

}  // namespace hbtest
