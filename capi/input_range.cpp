#include "capi/input_range.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace hbc {
// The range accepted (input_range.h): where the whole pipeline meshes a part as it does at unit
// scale. Keeping lengths cubed from overflow or underflow is not enough for that: the 8-node unit
// cube scaled by 1e-80 to 1e77 still gives its one hex of scaled Jacobian 1, but scaled by 1e-81
// the polycube's untangling stalls and the tet split after it fails, and scaled by 1e78 the
// polycube refuses (absolute tolerances meet the scale) and the tet split gives 24 hexes of SJ
// 0.41. 1e+-30 keeps the volumes (1e+-90) some 150 orders of magnitude from where that starts.
void check_coordinate_range(const std::vector<double> &xyz) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (size_t i = 0; i < xyz.size(); ++i) {
    const double x = xyz[i];
    if (!std::isfinite(x)) return;  // the validation names it
    if (std::abs(x) > kMaxCoordinate) {
      std::ostringstream s;
      s << "node " << i / 3 << " has coordinate " << x << ", beyond the engine's range of +-" << kMaxCoordinate
        << " (beyond it the stages do not mesh a part as they do at unit scale): scale the mesh, the result "
           "does not depend on its unit";
      hb::fail(hb::Status::InvalidArgument, s.str());
    }
    lo[i % 3] = std::min(lo[i % 3], x);
    hi[i % 3] = std::max(hi[i % 3], x);
  }
  if (xyz.empty()) return;
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (extent < kMinExtent && extent > 0) {
    std::ostringstream s;
    s << "the mesh spans only " << extent << ", below the engine's range of " << kMinExtent
      << " (below it the stages do not mesh a part as they do at unit scale): scale the mesh, the result "
         "does not depend on its unit";
    hb::fail(hb::Status::InvalidArgument, s.str());
  }
}

void check_hex_size_fits(const hb::TetMesh &mesh, const hb::Params &params) {
  if (!(params.hex_size > 0) || mesh.points.empty()) return;
  hb::Vec3 lo = mesh.points[0], hi = mesh.points[0];
  for (const auto &p : mesh.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  if (params.hex_size > extent) {
    std::ostringstream s;
    s << "the hex size " << params.hex_size << " exceeds the part, whose largest extent is " << extent
      << ": choose a hex size of at most that (the part is then at least one hex thick along that axis)";
    hb::fail(hb::Status::InvalidArgument, s.str());
  }
}

}  // namespace hbc
