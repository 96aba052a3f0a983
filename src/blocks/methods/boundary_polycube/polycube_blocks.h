// The polycube routes' common end, and the fallback that uses it when no method follows the
// field's singular lines.
//
// mesh_polycube_map: a polycube map (polycube_map.h) -> its block grid (block_grid.h) -> the
// structured hexes, mapped back through the piecewise linear inverse -> smoothing.
//
// mesh_polycube_fallback: the boundary labelled with one global frame (polycube_charts.h),
// flattened by the same least squares with that frame as the target gradient everywhere, on
// the tet mesh refined where no such map stays positive (polycube_refine.h), untangled, and
// solved again as rigid as possible where it still folds (polycube_map.h). Its
// block layout follows the boundary, not the field's inner singular lines (a polycube has its
// singularities on the boundary only), so it is tried after every method that does; it is
// what makes a valid block structure possible on a domain whose singularity graph those methods
// cannot turn into blocks (turning or broken singular lines).
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/hexing/hex_quality.h"  // BoundaryPull
#include "blocks/methods/polycube/polycube_map.h"

namespace hb {

// Fills out (hex_size must be set) from map; padding > 0: a padding layer that thick before the
// smoothing; pull: how Surface nodes slide in it (smooth_hex_mesh), null: they stay. Throws Error(Internal) when a hex node falls outside the parameter domain, Blocks
// when hexes stay inverted.
void mesh_polycube_map(const TetMesh &mesh, const PolycubeMap &map, double padding, const BoundaryPull &pull,
                       const Progress &progress, BlockMeshResult &out);

// Throws Error(NotImplemented) when the labelling does not settle or the map folds.
// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_polycube_fallback(const TetMesh &mesh, const FrameField &field, const Params &params, double hex_size,
                                       const Progress &progress);

}  // namespace hb
