// Tet centroids located in the hex mesh through a bucket grid of hex centroids: a point in a
// hex lies within that hex's circumradius (about its centroid) of the centroid, so only the
// hexes whose reach covers the point are tried (found within the largest reach).
#include "blocks/structure/tet_blocks.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/structure/hex_topology.h"
#include "mesh/spatial_grid.h"

namespace hb {

namespace {

// How far inside hex h point p lies: the largest, over the hex's tets, of the smallest
// barycentric coordinate of p (>= 0 inside).
double inside(const std::vector<Vec3> &x, const std::array<Index, 8> &h, const Vec3 &p) {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto &t : kHexTets) {
    const Vec3 &a = x[size_t(h[size_t(t[0])])];
    Eigen::Matrix3d m;
    for (int c = 0; c < 3; ++c) m.col(c) = x[size_t(h[size_t(t[c + 1])])] - a;
    const double det = m.determinant();
    if (!(std::abs(det) > 0)) continue;
    const Vec3 l = m.inverse() * (p - a);
    best = std::max(best, std::min({1.0 - l.sum(), l.x(), l.y(), l.z()}));
  }
  return best;
}

}  // namespace

std::vector<int32_t> tet_blocks(const TetMesh &mesh, const BlockMeshResult &r) {
  if (r.hexes.empty()) return {};
  std::vector<Vec3> centre(r.hexes.size(), Vec3::Zero());
  std::vector<double> reach2(r.hexes.size(), 0.0);  // squared circumradius about the centroid
  double radius = 0;
  for (size_t h = 0; h < r.hexes.size(); ++h) {
    for (Index v : r.hexes[h]) centre[h] += r.nodes[size_t(v)] / 8.0;
    for (Index v : r.hexes[h]) reach2[h] = std::max(reach2[h], (r.nodes[size_t(v)] - centre[h]).squaredNorm());
    radius = std::max(radius, std::sqrt(reach2[h]));
  }
  const SpatialGrid grid(centre);
  std::vector<int32_t> out(mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    Vec3 p = Vec3::Zero();
    for (Index v : mesh.tets[t]) p += mesh.points[size_t(v)] / 4.0;
    Index best = -1;
    double best_in = -std::numeric_limits<double>::infinity();
    grid.for_each_in_ball(p, radius, [&](Index h, double d2) {
      if (d2 > reach2[size_t(h)]) return;  // beyond this hex's own reach: it cannot hold p
      const double in = inside(r.nodes, r.hexes[size_t(h)], p);
      if (in > best_in || (in == best_in && h < best)) {
        best_in = in;
        best = h;
      }
    });
    if (best < 0) best = grid.nearest(p);  // beyond every hex's reach: the nearest centroid
    out[t] = r.hex_block[size_t(best)];
  }
  return out;
}

}  // namespace hb
