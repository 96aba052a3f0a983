#include "blocks/hexing/param_locator.h"

#include <algorithm>
#include <cmath>

#include "core/checked_size.h"
#include "core/clamped_count.h"

namespace hb {

ParamLocator::ParamLocator(const TetMesh &mesh, const std::vector<Vec3> &uvw) : mesh_(mesh) {
  const Index nt = mesh.num_tets();
  inverse_.resize(nt);
  origin_.resize(nt);
  std::vector<Vec3> tlo(nt), thi(nt);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (Index t = 0; t < nt; ++t) {
    const auto &tet = mesh.tets[t];
    origin_[t] = uvw[tet[0]];
    Mat3 j;
    for (int c = 0; c < 3; ++c) j.col(c) = uvw[tet[c + 1]] - uvw[tet[0]];
    inverse_[t] = j.inverse();
    tlo[t] = thi[t] = uvw[tet[0]];
    for (int c = 1; c < 4; ++c) {
      tlo[t] = tlo[t].cwiseMin(uvw[tet[c]]);
      thi[t] = thi[t].cwiseMax(uvw[tet[c]]);
    }
    lo = lo.cwiseMin(tlo[t]);
    hi = hi.cwiseMax(thi[t]);
  }
  // About one tet per cell; boxes grown by a tolerance so that points on a tet's boundary
  // (grid points on block planes) find every tet that touches them.
  const Vec3 ext = (hi - lo).cwiseMax(1e-12);
  double cell = std::cbrt(ext.prod() / std::max<Index>(nt, 1));
  const double eps = 1e-9 * ext.maxCoeff();
  lo_ = lo - Vec3::Constant(eps);
  // Cells along axis k at inverse cell size inv, as a double (no int conversion yet).
  auto cells_along = [&](int k, double inv) { return std::max(1.0, std::ceil((ext[k] + 2 * eps) * inv)); };
  // While no side of the box is thinner than a cell, each axis rounds up by at most one cell:
  // at most 8 cells per tet. A side thinner than a cell still takes a whole one, and the two
  // others then split the box into ever more cells per tet (a slab 1e9 x 1e9 x 1e-9 of one
  // tet: 1e12 cells; a needle 1e15 long: 1e14 along one axis, beyond an int). There the cells
  // grow until the grid holds at most 8 per tet (plus a few for tiny meshes) and no axis more
  // than kMaxCount; a real tet mesh, whose tets are about as thick as the cells, never gets
  // there, and keeps its grid.
  const double max_cells = 8.0 * double(std::max<Index>(nt, 1)) + 64.0;
  auto too_many = [&](double inv) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) {
      const double n = cells_along(k, inv);
      if (n > double(kMaxCount)) return true;
      total *= n;
    }
    return total > max_cells;
  };
  while (too_many(1.0 / cell)) cell *= 2;
  inv_cell_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k) dims_[k] = clamped_count(cells_along(k, inv_cell_), 1);
  const int64_t ncells = int64_t(dims_[0]) * dims_[1] * dims_[2];
  auto range = [&](Index t, int k, int &a, int &b) {
    a = clamped_count(std::floor((tlo[t][k] - eps - lo_[k]) * inv_cell_), 0, dims_[k] - 1);
    b = clamped_count(std::floor((thi[t][k] + eps - lo_[k]) * inv_cell_), 0, dims_[k] - 1);
  };
  cell_start_.assign(size_t(ncells + 1), 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Index> fill;
    if (pass == 1) {
      // A tet spans several cells: the entries sum over tets of their cells, checked before
      // the prefix sum runs in Index.
      int64_t entries = 0;
      for (int64_t c = 0; c < ncells; ++c) entries += cell_start_[size_t(c + 1)];
      checked_size({entries}, sizeof(Index), "the parameter locator's (cell, tet) entries",
                   "the parametrization is too distorted to locate points in");
      for (int64_t c = 0; c < ncells; ++c) cell_start_[size_t(c + 1)] += cell_start_[size_t(c)];
      cell_tets_.resize(size_t(cell_start_.back()));
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (Index t = 0; t < nt; ++t) {
      int a[3], b[3];
      for (int k = 0; k < 3; ++k) range(t, k, a[k], b[k]);
      for (int z = a[2]; z <= b[2]; ++z)
        for (int y = a[1]; y <= b[1]; ++y)
          for (int x = a[0]; x <= b[0]; ++x) {
            const int64_t c = (int64_t(z) * dims_[1] + y) * dims_[0] + x;
            if (pass == 0) ++cell_start_[size_t(c + 1)];
            else cell_tets_[size_t(fill[size_t(c)]++)] = t;
          }
    }
  }
}

int64_t ParamLocator::cell_index(const Vec3 &p) const {
  int c[3];
  for (int k = 0; k < 3; ++k) {
    const double x = (p[k] - lo_[k]) * inv_cell_;
    if (!(x >= 0) || x >= dims_[k]) return -1;
    c[k] = std::min(int(x), dims_[k] - 1);
  }
  return (int64_t(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
}

ParamLocation ParamLocator::locate(const Vec3 &p) const {
  ParamLocation best;
  const int64_t c = cell_index(p);
  if (c < 0) return best;
  for (Index k = cell_start_[size_t(c)]; k < cell_start_[size_t(c + 1)]; ++k) {
    const Index t = cell_tets_[size_t(k)];
    const Vec3 b = inverse_[t] * (p - origin_[t]);
    const std::array<double, 4> bary{{1.0 - b.sum(), b[0], b[1], b[2]}};
    const double m = *std::min_element(bary.begin(), bary.end());
    if (m > best.min_bary) {
      best.tet = t;
      best.min_bary = m;
      best.bary = bary;
    }
  }
  if (best.tet >= 0) {
    // Clamp round-off so that points on the domain boundary land exactly on a boundary face.
    double sum = 0;
    for (double &x : best.bary) sum += (x = std::max(x, 0.0));
    for (double &x : best.bary) x /= sum;
  }
  return best;
}

Vec3 ParamLocator::to_physical(const ParamLocation &loc) const {
  const auto &tet = mesh_.tets[loc.tet];
  Vec3 x = Vec3::Zero();
  for (int i = 0; i < 4; ++i) x += loc.bary[i] * mesh_.points[tet[i]];
  return x;
}

}  // namespace hb
