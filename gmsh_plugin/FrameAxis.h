// The frame axes shown in the views and the VTK file: the columns of a frame's rotation matrix.
#pragma once

#include <array>

namespace hbgmsh {

// Column c of the rotation matrix of the unit quaternion q = (w, x, y, z).
inline std::array<double, 3> frameAxis(const double *q, int c)
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  switch(c) {
  case 0: return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
  case 1: return {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
  default: return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  }
}

}  // namespace hbgmsh
