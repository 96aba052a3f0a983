#include "blocks/hexing/refit_inner_nodes.h"

#include <utility>

#include "blocks/hexing/finish_hex_mesh.h"
#include "blocks/hexing/hex_untangle.h"

namespace hb {

bool refit_inner_nodes(BlockMeshResult &out, const std::vector<Vec3> &x, const Progress &progress) {
  std::vector<Vec3> before = x;
  std::swap(before, out.nodes);
  const double min_before = out.min_scaled_jacobian, mean_before = out.mean_scaled_jacobian;
  const auto restore = [&] {
    out.nodes = std::move(before);
    out.min_scaled_jacobian = min_before, out.mean_scaled_jacobian = mean_before;
  };
  try {
    progress.report(0.0, "hexes refitted to the boundary");
    measure_and_untangle(out);
    if (out.min_scaled_jacobian > 0) finish_hex_mesh(out, progress);
  } catch (...) {  // cancelled, or out of memory: the mesh stays as it was
    restore();
    throw;
  }
  if (out.min_scaled_jacobian > 0) return true;
  restore();
  return false;
}

}  // namespace hb
