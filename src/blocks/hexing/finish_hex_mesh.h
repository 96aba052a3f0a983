// The last passes of the hex mesher, once the boundary nodes are where they belong: the shape
// optimisation of the nodes inside the volume (optimize_hex_shapes.h) and the worst-hex pass
// (raise_worst_hexes.h), then the quality measured into out. Neither pass lets a hex invert,
// and the worst-hex pass never lowers the minimum.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/hexing/hex_quality.h"

namespace hb {

// pull: how a boundary node may move in the worst-hex pass (raise_worst_hexes.h); without it
// the boundary stays. shapes = false leaves the shape optimisation out: the worst-hex pass alone
// never lowers the minimum, the shape optimisation may lower it a little while it raises the mean.
void finish_hex_mesh(BlockMeshResult &out, const Progress &progress, const BoundaryPull &pull = nullptr,
                     bool shapes = true);

}  // namespace hb
