// Distance from every node to the boundary surface, exact (point-triangle distance to the
// nearest boundary triangle).
//
// Why a bounding-volume tree of the triangles and not a uniform grid: the boundary triangles
// live on a surface while the queries fill the volume. A grid search from a node deep inside
// has to empty (distance / cell)^3 cells before it meets the first triangle, which is O(n) per
// query on a fine mesh. The tree prunes by box distance, so a query costs O(log n) box tests
// wherever the node is. Build O(n log n) (median splits), queries in parallel, each node
// writing its own entry: deterministic.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "mesh/closest_point.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {

struct TriangleTree {
  struct Node {
    Eigen::AlignedBox3d box;
    Index first, count;  // leaf: tris order[first .. first+count); inner: count = 0
    Index left, right;
  };
  static constexpr Index kLeafSize = 4;

  const std::vector<Vec3> &points;
  const std::vector<std::array<Index, 3>> &tris;
  std::vector<Index> order;
  std::vector<Vec3> centroid;
  std::vector<Node> nodes;

  TriangleTree(const std::vector<Vec3> &pts, const std::vector<std::array<Index, 3>> &t)
      : points(pts), tris(t), order(t.size()), centroid(t.size()) {
    std::iota(order.begin(), order.end(), Index(0));
    for (size_t i = 0; i < t.size(); ++i)
      centroid[i] = (pts[size_t(t[i][0])] + pts[size_t(t[i][1])] + pts[size_t(t[i][2])]) / 3.0;
    nodes.reserve(2 * t.size() / size_t(kLeafSize) + 2);
    if (!t.empty()) build(0, Index(t.size()));
  }

  Index build(Index first, Index count) {
    const Index id = Index(nodes.size());
    nodes.push_back({});
    Eigen::AlignedBox3d box, cbox;
    for (Index k = first; k < first + count; ++k) {
      const auto &t = tris[size_t(order[size_t(k)])];
      for (Index v : t) box.extend(points[size_t(v)]);
      cbox.extend(centroid[size_t(order[size_t(k)])]);
    }
    nodes[size_t(id)].box = box;
    if (count <= kLeafSize) {
      nodes[size_t(id)].first = first;
      nodes[size_t(id)].count = count;
      nodes[size_t(id)].left = nodes[size_t(id)].right = -1;
      return id;
    }
    Eigen::Index axis = 0;
    cbox.sizes().maxCoeff(&axis);
    const Index half = count / 2;
    auto b = order.begin() + first;
    // Ties broken by triangle number: the same tree on every run.
    std::nth_element(b, b + half, b + count, [&](Index x, Index y) {
      const double cx = centroid[size_t(x)][axis], cy = centroid[size_t(y)][axis];
      return cx < cy || (cx == cy && x < y);
    });
    const Index l = build(first, half);
    const Index r = build(first + half, count - half);
    nodes[size_t(id)].first = first;
    nodes[size_t(id)].count = 0;
    nodes[size_t(id)].left = l;
    nodes[size_t(id)].right = r;
    return id;
  }

  double nearest_distance2(const Vec3 &p) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes.empty()) return best;
    Index stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node &n = nodes[size_t(stack[--top])];
      if (n.box.squaredExteriorDistance(p) >= best) continue;
      if (n.count > 0) {
        for (Index k = n.first; k < n.first + n.count; ++k) {
          const auto &t = tris[size_t(order[size_t(k)])];
          best = std::min(best, point_triangle_distance2(p, points[size_t(t[0])], points[size_t(t[1])],
                                                         points[size_t(t[2])]));
        }
        continue;
      }
      // Nearer child last, so it is popped (and tightens `best`) first.
      const double dl = nodes[size_t(n.left)].box.squaredExteriorDistance(p);
      const double dr = nodes[size_t(n.right)].box.squaredExteriorDistance(p);
      if (dl < dr) {
        stack[top++] = n.right;
        stack[top++] = n.left;
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
    return best;
  }
};

}  // namespace

double point_triangle_distance2(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  return (closest_point_on_triangle(p, a, b, c) - p).squaredNorm();
}

void compute_boundary_distance(TetMesh &m, int threads) {
  const size_t nn = m.points.size();
  m.boundary_distance.assign(nn, 0.0);
  const TriangleTree tree(m.points, m.boundary_tris);
  const int64_t n64 = int64_t(nn);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
  for (int64_t v = 0; v < n64; ++v) {
    if (m.node_btri_offsets[size_t(v) + 1] > m.node_btri_offsets[size_t(v)]) continue;  // on it
    m.boundary_distance[size_t(v)] = std::sqrt(tree.nearest_distance2(m.points[size_t(v)]));
  }
}

}  // namespace detail
}  // namespace hb
