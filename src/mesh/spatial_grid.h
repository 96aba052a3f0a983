// A uniform bucket grid over a fixed set of points, for ball queries and nearest-point queries
// (the advancing front's "nodes within r of x", Eq. 3 of the paper).
//
// Build: O(n) counting sort of the points into cells; the points are stored again in cell
// order so that a query reads contiguous memory. Cells are cubes; by default their side is
// chosen for ~2 points per cell over the bounding box (good for points that fill a volume, as
// mesh nodes do). Pass the query radius you use most as cell_size when the points are very
// unevenly spread (e.g. only on a surface).
//
// Queries are read-only and thread-safe; results are deterministic: for_each_in_ball visits
// cells in z, y, x order and, inside a cell, points in ascending index; nearest() breaks ties by
// the smaller index.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/small_types.h"

namespace hb {

class SpatialGrid {
 public:
  SpatialGrid() = default;
  explicit SpatialGrid(const std::vector<Vec3> &points, double cell_size = 0.0) {
    build(points, cell_size);
  }
  // (Re)builds over `points` (copied; the grid does not keep a reference). cell_size <= 0:
  // automatic (see above). Index i of a result is the position in `points`.
  void build(const std::vector<Vec3> &points, double cell_size = 0.0);

  // Calls f(Index i, double dist2) for every point with |p_i - c|^2 <= r^2.
  template <class F>
  void for_each_in_ball(const Vec3 &c, double r, F f) const {
    if (ids_.empty() || !(r >= 0)) return;
    const double r2 = r * r;
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = clamp_cell((c[k] - r - origin_[k]) * inv_cell_, k);
      hi[k] = clamp_cell((c[k] + r - origin_[k]) * inv_cell_, k);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y) {
        const int64_t row = (int64_t(z) * dims_[1] + y) * dims_[0];
        // one contiguous run of points for the cells lo[0]..hi[0] of this row
        const Index b = cell_start_[size_t(row + lo[0])], e = cell_start_[size_t(row + hi[0] + 1)];
        for (Index k = b; k < e; ++k) {
          const double d2 = (pts_[size_t(k)] - c).squaredNorm();
          if (d2 <= r2) f(ids_[size_t(k)], d2);
        }
      }
  }

  // The indices within r of c, ascending.
  std::vector<Index> in_ball(const Vec3 &c, double r) const;

  // The point nearest to q (smallest index among equals), -1 when the grid is empty. If dist2
  // is given, receives the squared distance. Expanding-shell search: cost grows with
  // (distance to the nearest point / cell size)^3, so it is fast for q among the points.
  Index nearest(const Vec3 &q, double *dist2 = nullptr) const;

  Index size() const { return Index(ids_.size()); }
  double cell_size() const { return cell_; }
  const int *dims() const { return dims_; }

 private:
  int clamp_cell(double x, int axis) const {
    if (!(x > 0)) return 0;  // also NaN
    if (x >= double(dims_[axis] - 1)) return dims_[axis] - 1;
    return int(x);
  }
  int64_t cell_of(const Vec3 &p) const {
    return (int64_t(clamp_cell((p[2] - origin_[2]) * inv_cell_, 2)) * dims_[1] +
            clamp_cell((p[1] - origin_[1]) * inv_cell_, 1)) *
               dims_[0] +
           clamp_cell((p[0] - origin_[0]) * inv_cell_, 0);
  }

  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1.0, inv_cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<Index> cell_start_;  // size cells+1; points of cell c: [cell_start_[c], [c+1])
  std::vector<Index> ids_;         // original index of each stored point, in cell order
  std::vector<Vec3> pts_;          // the points in cell order
};

}  // namespace hb
