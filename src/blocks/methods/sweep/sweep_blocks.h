// Sweep slice of hb_mesh_blocks: fields with singular lines on extruded domains (right prisms
// of any, possibly curved or multiply connected, cross-section) whose inner singular lines all
// run cap to cap along the axis. The bottom cap's block structure (separatrices + outline) is
// quad-meshed and swept along the axis: one 3D block per 2D block. Anything else throws
// Status::NotImplemented saying why; never a wrong mesh.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// Which structures are tried: the one following the field's inner lines, the section's own
// layout that follows none of them (its corners, hole cuts, an O-grid for a disc), or the
// first and, when it is refused, the second. A closed ring chooses them apart (sweep_ring.cpp):
// the lines at every section first.
enum class SweepLines { FollowThenNone, Follow, None };

// base_cap: -1 sweeps from the cap whose quad mesh is better, 0 or 1 from that cap (refused
// when it has no valid structure).
// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_swept_blocks(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                  double hex_size, const Progress &progress, SweepLines lines = SweepLines::FollowThenNone,
                                  int base_cap = -1);

}  // namespace hb
