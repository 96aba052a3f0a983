// Point location in parameter space: which tet's parametric image contains a (u, v, w) point,
// with its barycentric coordinates, so that the point maps back to physical space through the
// piecewise linear inverse. A uniform bucket grid over the parametric tets' bounding boxes.
#pragma once
#include <array>
#include <vector>

#include "frame/frame.h"  // Mat3
#include "mesh/tet_mesh.h"

namespace hb {

struct ParamLocation {
  Index tet = -1;
  std::array<double, 4> bary{{0, 0, 0, 0}};  // clamped to >= 0, sum 1
  double min_bary = -1e300;                  // before clamping: < 0 outside the image
};

class ParamLocator {
 public:
  // uvw: per node parameters; every tet must have positive parametric volume.
  ParamLocator(const TetMesh &mesh, const std::vector<Vec3> &uvw);

  // The tet whose image contains p best (largest smallest barycentric coordinate) among
  // those whose bounding box holds p; tet -1 when none does.
  ParamLocation locate(const Vec3 &p) const;
  // Physical position of a located point.
  Vec3 to_physical(const ParamLocation &loc) const;

 private:
  int64_t cell_index(const Vec3 &p) const;

  const TetMesh &mesh_;
  std::vector<Mat3> inverse_;   // per tet, inverse of [x1-x0, x2-x0, x3-x0] in parameter space
  std::vector<Vec3> origin_;    // per tet, parameter position of its vertex 0
  Vec3 lo_ = Vec3::Zero();
  double inv_cell_ = 1.0;
  std::array<int, 3> dims_{{1, 1, 1}};
  std::vector<Index> cell_start_, cell_tets_;  // CSR: tets overlapping each cell
};

}  // namespace hb
