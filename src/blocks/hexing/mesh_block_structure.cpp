#include "blocks/hexing/mesh_block_structure.h"

#include <cmath>
#include <optional>
#include <vector>

#include "blocks/hexing/boundary_slides.h"
#include "blocks/hexing/curve_chords.h"
#include "blocks/hexing/finish_hex_mesh.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/structure_grid.h"
#include "blocks/hexing/structure_intervals.h"
#include "blocks/hexing/volume_interfaces.h"

namespace hb {

namespace {

// A curve node slides freely while the hex edges along its curve stay within this fraction of
// their length off it (a curve bending less than about 9 degrees over a chord), elsewhere only
// as far as they come no further off it than before: a curve is the chain of hex edges that
// follows it, and on the tight arcs of fillet and hole borders a slide that lengthens one chord
// takes that chain off the curve.
constexpr double kCurveGap = 0.02;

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
  const CurveChords chords(out, node_entity, [&](size_t v, Vec3 &x) { slides && slides->onto_curve(v, x); },
                           kCurveGap);
  const BoundaryPull on_boundary = [&](size_t v, Vec3 &target) {
    if (!slides) return false;
    if (slides_on_surface(v, target)) return true;
    return slides->onto_curve(v, target) && chords.keeps_close(v, out.nodes[v], target);
  };
  finish_hex_mesh(out, progress, on_boundary);
  progress.report(1.0, "hex mesh");
}

}  // namespace hb
