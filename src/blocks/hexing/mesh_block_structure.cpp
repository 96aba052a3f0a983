#include "blocks/hexing/mesh_block_structure.h"

#include <cmath>
#include <optional>

#include "blocks/hexing/boundary_slides.h"
#include "blocks/hexing/curve_chords.h"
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
// A curve node slides freely while the hex edges along its curve stay within this fraction of
// their length off it (a curve bending less than about 9 degrees over a chord), elsewhere only
// as far as they come no further off it than before: a curve is the chain of hex edges that
// follows it, and on the tight arcs of fillet and hole borders a slide that lengthens one chord
// takes that chain off the curve.
constexpr double kCurveGap = 0.02;
// L-BFGS iterations of the shape optimisation: on the tet split of a torus (15k hexes) the mean
// scaled Jacobian is 0.540 before, 0.558 after 20 iterations, 0.564 after 50, 0.566 after 200.
constexpr int kShapeIterations = 30;

}  // namespace

void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size, bool slide_on_surfaces,
                          const Progress &progress, BlockMeshResult &out) {
  progress.report(0.0, "interval assignment");
  const StructureEdges edges = assign_intervals(s, hex_size, kMaxHexNodes);
  out.hex_size = hex_size;
  progress.report(0.2, "hex grid of the blocks");
  std::vector<EntityRef> node_entity;
  std::optional<BoundarySlides> slides;
  if (slide_on_surfaces) slides.emplace(mesh, s, node_entity);
  const BoundaryPlacer place = [&](size_t v, Vec3 &x) {
    if (!slides->onto_surface(v, x)) slides->onto_curve(v, x);
  };
  build_structure_grid(s, edges, out, node_entity, slides ? place : BoundaryPlacer());
  assign_hex_volumes(mesh, s, out);
  progress.report(0.5, "hex smoothing");
  const BoundaryPull on_surface = [&](size_t v, Vec3 &target) { return slides && slides->onto_surface(v, target); };
  smooth_and_measure(out, 10, "hex mesh of the block structure", on_surface);
  progress.report(0.6, "hex shape optimisation");
  optimize_hex_shapes(out, kShapeIterations);
  progress.report(0.8, "raising the worst hexes");
  const CurveChords chords(out, node_entity, [&](size_t v, Vec3 &x) { slides && slides->onto_curve(v, x); },
                           kCurveGap);
  const BoundaryPull on_boundary = [&](size_t v, Vec3 &target) {
    if (!slides) return false;
    if (slides->onto_surface(v, target)) return true;
    return slides->onto_curve(v, target) && chords.keeps_close(v, out.nodes[v], target);
  };
  raise_worst_hexes(out, kRaiseBelow, kRaisePasses, on_boundary);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  progress.report(1.0, "hex mesh");
}

}  // namespace hb
