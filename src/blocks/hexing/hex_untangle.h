// Step 4b, before the smoothing: untangling. A mapping (Coons, a sweep's streamlines, a
// closed ring's drift spread over its layers) may leave a few hexes inverted where the rest of
// the mesh is fine; they are refused (HB_ERR_BLOCKS) only if moving the nodes inside the
// volume cannot turn them right side up.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

struct UntangleReport {
  int inverted_before = 0, inverted_after = 0;  // hexes with a scaled Jacobian <= 0
  int nodes_moved = 0;
};

// Moves only nodes inside the volume (BlockInterior, BlockFace: the boundary, feature curves
// and block corners on it stay where the method put them), those of hexes with a non-positive
// scaled Jacobian first, one ring of hexes more each round that leaves some inverted (a node
// may be boxed in by its neighbours). Each node by a compass search (the 6 axis directions and
// a descent direction; steps from a quarter of its shortest edge down to 1/64 of it) on
// Knupp's untangling function: how far its hexes' corner determinants fall short of a tenth
// of its shortest edge cubed. Once none is inverted, the same nodes raise their worst hex (a
// move kept only when it does). If some stay inverted and the worst hex is no better, every
// node goes back: the minimum scaled Jacobian never falls, and a mesh with no inverted hex is
// not touched. Deterministic: nodes in index order, no threads.
UntangleReport untangle_hex_mesh(BlockMeshResult &out, int max_rounds = 8);

// hex_quality into out.min_scaled_jacobian / mean_scaled_jacobian and, where a hex is
// inverted, untangle_hex_mesh and hex_quality again. Returns the minimum before untangling.
double measure_and_untangle(BlockMeshResult &out);

}  // namespace hb
