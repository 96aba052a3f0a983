#include "blocks/methods/stepped/stepped_blocks.h"

#include <cstdio>
#include <string>

#include "blocks/hexing/curvature_intervals.h"
#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/methods/stepped/stepped_extrusion.h"
#include "blocks/methods/stepped/stepped_overlay.h"
#include "blocks/methods/stepped/stepped_structure.h"
#include "blocks/planar/sweep_quads.h"
#include "core/error.h"

namespace hb {

namespace {

[[noreturn]] void refuse(const std::string &why) { fail(Status::NotImplemented, "stepped extrusion: " + why); }

}  // namespace

BlockMeshResult mesh_stepped_blocks(const TetMesh &mesh, const Params &params, double hex_size,
                                    const Progress &progress) {
  if (mesh.num_components != 1) refuse("the mesh has " + std::to_string(mesh.num_components) + " connected components");
  BlockMeshResult out;
  const double tol = 1e-3 * mesh.bbox_diagonal;
  progress.report(0.0, "stepped extrusion");
  SteppedExtrusion ex;
  std::string why = detect_stepped_extrusion(mesh, ex);
  if (!why.empty()) fail(Status::NotImplemented, why);
  const size_t slabs = ex.sections.size();
  char axis[128];
  std::snprintf(axis, sizeof axis, "along (%.3f, %.3f, %.3f) with %zu slabs: ", ex.frame.d.x(), ex.frame.d.y(),
                ex.frame.d.z(), slabs);

  progress.report(0.1, "overlay block structure and quad mesh");
  SteppedLayout lay;
  why = build_stepped_layout(ex, tol, lay);
  if (!why.empty()) refuse(axis + why);
  CapQuadMesh quads;
  why = build_cap_quads(lay.graph, hex_size, max_turn_per_interval(params), quads);
  if (!why.empty()) refuse(axis + why);
  if (!(quads.min_quality > 0)) refuse(axis + std::string("the quad mesh of the overlay folds"));

  progress.report(0.6, "block structure of the slabs");
  const BlockStructure structure = stepped_structure(mesh, ex, lay, quads, hex_size, tol);
  // On the facets: the level planes stay planar, the side nodes on the tets' side.
  mesh_block_structure(mesh, structure, hex_size, StructureMeshing{BoundaryOnto::Facets, max_turn_per_interval(params)},
                       progress, out);
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace hb
