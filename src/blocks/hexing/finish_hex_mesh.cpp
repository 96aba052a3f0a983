#include "blocks/hexing/finish_hex_mesh.h"

#include "blocks/hexing/optimize_hex_shapes.h"
#include "blocks/hexing/raise_worst_hexes.h"

#include <vector>

namespace hb {

namespace {

// Hexes below this scaled Jacobian get their nodes moved to raise them: published all-hex
// meshes report minima about 0.2-0.3, and each hex raised this way can lower its neighbours'
// mean, so the pass is kept to the hexes that set the minimum (on the tet split of a torus,
// 0.5 instead gives the same minimum, 0.348 against 0.334, a lower mean and 4 times the time).
constexpr double kRaiseBelow = 0.35;
// At most this many passes of it; each stops being worth its time once the worst hex and the
// count below the threshold stay (raise_worst_hexes stops there). On the tet splits of the
// slanted hole, HexMe s05, s06 the minimum goes 0.31-0.34 after 4 passes to 0.350 after 12.
constexpr int kRaisePasses = 12;
// L-BFGS iterations of the shape optimisation: on the tet split of a torus (15k hexes) the mean
// scaled Jacobian is 0.540 before, 0.558 after 20 iterations, 0.564 after 50, 0.566 after 200.
constexpr int kShapeIterations = 30;

void run_passes(BlockMeshResult &out, const Progress &progress, const BoundaryPull &pull, bool shapes) {
  if (shapes) {
    progress.report(0.6, "hex shape optimisation");
    optimize_hex_shapes(out, kShapeIterations);
  }
  progress.report(0.8, "raising the worst hexes");
  raise_worst_hexes(out, kRaiseBelow, kRaisePasses, pull);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
}

}  // namespace

void finish_hex_mesh(BlockMeshResult &out, const Progress &progress, const BoundaryPull &pull) {
  const std::vector<Vec3> start = out.nodes;
  const double start_min = out.min_scaled_jacobian;
  run_passes(out, progress, pull, true);
  if (out.min_scaled_jacobian >= start_min) return;
  out.nodes = start;
  run_passes(out, progress, pull, false);
}

}  // namespace hb
