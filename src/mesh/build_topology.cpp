// First half of build_tet_mesh(): validated geometry, topology, boundary, and the global
// measures (components, mean edge length, bounding-box diagonal).
#include <numeric>

#include "core/parallel.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {
Index find_root(std::vector<Index> &parent, Index x) {
  while (parent[size_t(x)] != x) {
    parent[size_t(x)] = parent[size_t(parent[size_t(x)])];  // path halving
    x = parent[size_t(x)];
  }
  return x;
}
}  // namespace

int count_components(const TetMesh &m) {
  std::vector<Index> parent(m.tets.size());
  std::iota(parent.begin(), parent.end(), Index(0));
  for (const auto &ft : m.face_tets)
    if (ft[1] >= 0) {
      const Index a = find_root(parent, ft[0]), b = find_root(parent, ft[1]);
      if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
    }
  int n = 0;
  for (size_t t = 0; t < parent.size(); ++t) n += parent[t] == Index(t) ? 1 : 0;
  return n;
}

TetMesh build_topology_impl(const MeshInput &input, const ProgressSpan &span, int threads) {
  TetMesh m;
  span.report(0.0, "validating the mesh");
  validate_and_copy(input, m, threads);
  span.report(0.2, "building edges");
  build_edges(m, threads);
  span.report(0.45, "building faces");
  build_faces(m, threads);
  span.report(0.8, "building the boundary");
  build_boundary(m);
  check_folds(m);
  m.num_components = count_components(m);

  // Serial sums: the same value for every thread count.
  double sum = 0.0;
  for (const auto &e : m.edges) sum += (m.points[size_t(e[1])] - m.points[size_t(e[0])]).norm();
  m.mean_edge_length = m.edges.empty() ? 0.0 : sum / double(m.edges.size());
  Vec3 lo = m.points[0], hi = m.points[0];
  for (const auto &p : m.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  m.bbox_diagonal = (hi - lo).norm();
  span.report(1.0, "topology built");
  return m;
}

}  // namespace detail

TetMesh build_topology(const MeshInput &input, const Progress &progress, int num_threads) {
  return detail::build_topology_impl(input, {progress, 0.0, 1.0}, resolve_threads(num_threads));
}

TetMesh build_topology(const MeshInput &input, const Progress &progress) {
  return build_topology(input, progress, 0);
}

}  // namespace hb
