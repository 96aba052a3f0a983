#include "mesh/spatial_grid.h"

#include <limits>

namespace hb {

namespace {
constexpr int kMaxDim = 1 << 20;  // per axis; keeps cell indices far from int64 overflow
}

void SpatialGrid::build(const std::vector<Vec3> &points, double cell_size) {
  const size_t n = points.size();
  ids_.clear();
  pts_.clear();
  cell_start_.assign(2, 0);
  dims_[0] = dims_[1] = dims_[2] = 1;
  if (n == 0) return;
  Vec3 lo = points[0], hi = points[0];
  for (const auto &p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 ext = hi - lo;
  const double max_ext = ext.maxCoeff();
  // At most ~4 cells per point (plus a few): a tiny requested cell or a flat point set must not
  // allocate a huge empty grid.
  const double max_cells = 4.0 * double(n) + 64.0;
  double cell = cell_size;
  if (!(cell > 0)) {
    if (max_ext > 0) {
      // ~2 points per cell over the box; flat directions count as a thin slab.
      const double floor_ext = max_ext * 1e-3;
      const double vol = std::max(ext[0], floor_ext) * std::max(ext[1], floor_ext) *
                         std::max(ext[2], floor_ext);
      cell = std::cbrt(2.0 * vol / double(n));
    } else {
      cell = 1.0;  // all points coincide: one cell
    }
  }
  auto cells_for = [&](double h) {
    double c = 1.0;
    for (int k = 0; k < 3; ++k) c *= std::min(std::floor(ext[k] / h) + 1.0, double(kMaxDim));
    return c;
  };
  while (cells_for(cell) > max_cells) cell *= 1.25;
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  origin_ = lo;
  for (int k = 0; k < 3; ++k)
    dims_[k] = int(std::min(std::floor(ext[k] * inv_cell_) + 1.0, double(kMaxDim)));
  const size_t ncells = size_t(dims_[0]) * size_t(dims_[1]) * size_t(dims_[2]);

  // Counting sort; points enter their cell in ascending index (stable).
  std::vector<int64_t> cell_of_point(n);
  cell_start_.assign(ncells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    cell_of_point[i] = cell_of(points[i]);
    ++cell_start_[size_t(cell_of_point[i]) + 1];
  }
  for (size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  ids_.resize(n);
  pts_.resize(n);
  std::vector<Index> cursor(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < n; ++i) {
    const Index k = cursor[size_t(cell_of_point[i])]++;
    ids_[size_t(k)] = Index(i);
    pts_[size_t(k)] = points[i];
  }
}

std::vector<Index> SpatialGrid::in_ball(const Vec3 &c, double r) const {
  std::vector<Index> out;
  for_each_in_ball(c, r, [&](Index i, double) { out.push_back(i); });
  std::sort(out.begin(), out.end());
  return out;
}

Index SpatialGrid::nearest(const Vec3 &q, double *dist2) const {
  if (ids_.empty()) {
    if (dist2) *dist2 = std::numeric_limits<double>::infinity();
    return -1;
  }
  // q projected onto the grid box: for any stored p, |p-q|^2 >= |p-qc|^2 + |qc-q|^2, and qc lies
  // in the centre cell, so cells k rings away are at least (k-1)*cell from qc.
  Vec3 box_hi;
  for (int k = 0; k < 3; ++k) box_hi[k] = origin_[k] + double(dims_[k]) * cell_;
  const Vec3 qc = q.cwiseMax(origin_).cwiseMin(box_hi);
  const double off2 = (q - qc).squaredNorm();
  int centre[3];
  for (int k = 0; k < 3; ++k) centre[k] = clamp_cell((q[k] - origin_[k]) * inv_cell_, k);
  const int max_ring = std::max({dims_[0], dims_[1], dims_[2]});

  double best = std::numeric_limits<double>::infinity();
  Index best_id = -1;
  auto visit_run = [&](int z, int y, int x0, int x1) {  // cells x0..x1 of row (z, y)
    x0 = std::max(x0, 0);
    x1 = std::min(x1, dims_[0] - 1);
    if (x0 > x1) return;
    const int64_t row = (int64_t(z) * dims_[1] + y) * dims_[0];
    for (Index k = cell_start_[size_t(row + x0)]; k < cell_start_[size_t(row + x1 + 1)]; ++k) {
      const double d2 = (pts_[size_t(k)] - q).squaredNorm();
      if (d2 < best || (d2 == best && ids_[size_t(k)] < best_id)) {
        best = d2;
        best_id = ids_[size_t(k)];
      }
    }
  };
  for (int ring = 0; ring <= max_ring; ++ring) {
    if (ring > 0) {
      const double gap = double(ring - 1) * cell_;
      if (gap * gap + off2 > best) break;
    }
    for (int dz = -ring; dz <= ring; ++dz) {
      const int z = centre[2] + dz;
      if (z < 0 || z >= dims_[2]) continue;
      for (int dy = -ring; dy <= ring; ++dy) {
        const int y = centre[1] + dy;
        if (y < 0 || y >= dims_[1]) continue;
        if (std::abs(dz) == ring || std::abs(dy) == ring) {
          visit_run(z, y, centre[0] - ring, centre[0] + ring);
        } else {  // only the two ends of the row are on the shell
          visit_run(z, y, centre[0] - ring, centre[0] - ring);
          if (ring > 0) visit_run(z, y, centre[0] + ring, centre[0] + ring);
        }
      }
    }
  }
  if (dist2) *dist2 = best;
  return best_id;
}

}  // namespace hb
