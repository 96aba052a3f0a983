// The last pass of the hex mesher: the nodes of the hexes whose scaled Jacobian is below a
// threshold move to raise the worst hex around them. Laplacian smoothing, guarded so that
// neither the minimum nor the mean falls, stops where a move that helps the worst hex lowers
// the mean; this pass takes those moves. Each node by a compass search on the minimum scaled
// Jacobian of its hexes (the 6 axis directions and the direction to its neighbours' mean, and
// the 8 cube diagonals where none of those helps; steps from a quarter of its shortest edge down
// to 1/32 of it); a move is kept only when the
// minimum rises, so the mesh's minimum never falls. Nodes inside the volume move freely,
// nodes on a surface or a curve move on it (`pull` puts a candidate back on its surface or
// curve and says whether the node may move at all); corner nodes stay. Deterministic: nodes in
// index order.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/hexing/hex_quality.h"

namespace hb {

// Returns the number of nodes moved.
int raise_worst_hexes(BlockMeshResult &out, double threshold, int passes, const BoundaryPull &pull);

}  // namespace hb
