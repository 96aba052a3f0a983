#include "blocks/hexing/mesh_block_structure.h"

#include <cmath>
#include <optional>
#include <vector>

#include "blocks/hexing/boundary_slides.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/optimize_hex_shapes.h"
#include "blocks/hexing/raise_worst_hexes.h"
#include "blocks/hexing/structure_grid.h"
#include "blocks/hexing/structure_intervals.h"
#include "blocks/hexing/volume_interfaces.h"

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

}  // namespace

void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size, const StructureMeshing &how,
                          const Progress &progress, BlockMeshResult &out) {
  progress.report(0.0, "interval assignment");
  std::vector<EntityRef> node_entity;
  std::optional<BoundarySlides> slides;
  if (how.boundary != BoundaryOnto::Stay) slides.emplace(mesh, s, node_entity, how.boundary == BoundaryOnto::Smooth);
  const EntityPlacer onto_entity = [&](const EntityRef &on, Vec3 &x) {
    if (!slides->onto_surface(on, x)) slides->onto_curve(on, x);
  };
  const StructureEdges edges = assign_intervals(s, hex_size, kMaxHexNodes, how.max_turn, slides ? onto_entity : EntityPlacer());
  out.hex_size = hex_size;
  progress.report(0.2, "hex grid of the blocks");
  const BoundaryPlacer place = [&](size_t v, Vec3 &x) {
    if (!slides->onto_surface(v, x)) slides->onto_curve(v, x);
  };
  build_structure_grid(s, edges, out, node_entity, slides ? place : BoundaryPlacer());
  assign_hex_volumes(mesh, s, out);
  progress.report(0.5, "hex smoothing");
  // The grid numbers the corners, then the edge nodes, then the rest. The nodes inside a block
  // edge on a surface stay on it: the edge is a line of the structure (a traced separatrix of
  // the graph cells), and its nodes, slid off it, bunch up (two consecutive nodes of a sphere's
  // boundary line came within a tenth of a hex, too close for the CLI to put them on the CAD).
  // The corners and the face nodes slide.
  size_t first_face_node = s.corners.size();
  for (int n : edges.count) first_face_node += size_t(n - 1);
  const auto slides_on_surface = [&](size_t v, Vec3 &target) {
    const bool edge_node = v >= s.corners.size() && v < first_face_node;
    return slides && !edge_node && slides->onto_surface(v, target);
  };
  const BoundaryPull on_surface = slides_on_surface;
  smooth_and_measure(out, 10, "hex mesh of the block structure", on_surface);
  // The shape optimisation raises the mean and may lower the minimum, which the worst-hex pass
  // raises back only up to its threshold: where the smoothed mesh's worst hex is better than
  // what they end at (an extrusion of a smoothed quad mesh, 0.82 against 0.35 on the notch),
  // the smoothed mesh goes on to the worst-hex pass alone.
  const std::vector<Vec3> smoothed = out.nodes;
  const double smoothed_min = out.min_scaled_jacobian;
  progress.report(0.6, "hex shape optimisation");
  optimize_hex_shapes(out, kShapeIterations);
  progress.report(0.8, "raising the worst hexes");
  const BoundaryPull on_boundary = [&](size_t v, Vec3 &target) {
    return slides && (slides_on_surface(v, target) || slides->onto_curve(v, target));
  };
  raise_worst_hexes(out, kRaiseBelow, kRaisePasses, on_boundary);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  if (out.min_scaled_jacobian < smoothed_min) {
    out.nodes = smoothed;
    raise_worst_hexes(out, kRaiseBelow, kRaisePasses, on_boundary);
    hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  }
  progress.report(1.0, "hex mesh");
}

}  // namespace hb
