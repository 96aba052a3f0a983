// The unique edges of the tets, sorted, and the node -> edge incidence (CSR).
// A bucket sort by the smaller node (counting sort, O(n)) followed by tiny per-node sorts of
// the other node: cache-friendly, no per-element allocation, parallel over buckets and
// deterministic (the result does not depend on the thread count).
#include <algorithm>
#include <limits>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {
constexpr int kTetEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
}

void build_edges(TetMesh &m, int threads) {
  const size_t nn = m.points.size();

  // 1. Bucket every tet edge (6 per tet, with repetitions) by its smaller node.
  std::vector<size_t> start(nn + 1, 0);
  for (const auto &t : m.tets)
    for (const auto &e : kTetEdge) ++start[size_t(std::min(t[size_t(e[0])], t[size_t(e[1])])) + 1];
  for (size_t v = 0; v < nn; ++v) start[v + 1] += start[v];
  std::vector<Index> other(start[nn]);
  {
    std::vector<size_t> cursor(start.begin(), start.end() - 1);
    for (const auto &t : m.tets)
      for (const auto &e : kTetEdge) {
        const Index a = t[size_t(e[0])], b = t[size_t(e[1])];
        other[cursor[size_t(std::min(a, b))]++] = std::max(a, b);
      }
  }

  // 2. Sort and deduplicate each bucket in place; count the unique edges per node.
  std::vector<size_t> unique_count(nn + 1, 0);
  const int64_t nn64 = int64_t(nn);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4096)
  for (int64_t v = 0; v < nn64; ++v) {
    auto first = other.begin() + std::ptrdiff_t(start[size_t(v)]);
    auto last = other.begin() + std::ptrdiff_t(start[size_t(v) + 1]);
    std::sort(first, last);
    unique_count[size_t(v) + 1] = size_t(std::unique(first, last) - first);
  }
  for (size_t v = 0; v < nn; ++v) unique_count[v + 1] += unique_count[v];
  if (unique_count[nn] > size_t(std::numeric_limits<Index>::max()))
    fail(Status::InvalidArgument, "the mesh has more than 2^31-1 edges");

  // 3. Write the edges: bucket order = sorted by (smaller, larger) node.
  m.edges.resize(unique_count[nn]);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4096)
  for (int64_t v = 0; v < nn64; ++v) {
    const size_t n = unique_count[size_t(v) + 1] - unique_count[size_t(v)];
    for (size_t k = 0; k < n; ++k)
      m.edges[unique_count[size_t(v)] + k] = {Index(v), other[start[size_t(v)] + k]};
  }

  // 4. Node -> edges. Visiting edges in id order appends ascending ids to every node's list.
  const size_t ne = m.edges.size();
  m.node_edge_offsets.assign(nn + 1, 0);
  for (const auto &e : m.edges) {
    ++m.node_edge_offsets[size_t(e[0]) + 1];
    ++m.node_edge_offsets[size_t(e[1]) + 1];
  }
  for (size_t v = 0; v < nn; ++v) m.node_edge_offsets[v + 1] += m.node_edge_offsets[v];
  m.node_edges.resize(2 * ne);
  std::vector<Index> cursor(m.node_edge_offsets.begin(), m.node_edge_offsets.end() - 1);
  for (size_t e = 0; e < ne; ++e) {
    m.node_edges[size_t(cursor[size_t(m.edges[e][0])]++)] = Index(e);
    m.node_edges[size_t(cursor[size_t(m.edges[e][1])]++)] = Index(e);
  }
}

}  // namespace detail

Index TetMesh::find_edge(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  if (a < 0 || b >= num_nodes() || a == b) return -1;
  // node_edges of a is ascending in id, hence in (i, j) order since edges are sorted.
  const auto first = node_edges.begin() + node_edge_offsets[size_t(a)];
  const auto last = node_edges.begin() + node_edge_offsets[size_t(a) + 1];
  const std::array<Index, 2> key{a, b};
  auto it = std::lower_bound(first, last, key,
                             [this](Index e, const std::array<Index, 2> &k) { return edges[size_t(e)] < k; });
  return (it != last && edges[size_t(*it)] == key) ? *it : -1;
}

}  // namespace hb
