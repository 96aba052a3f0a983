// The last passes of the hex mesher, once the boundary nodes are where they belong: the shape
// optimisation of the nodes inside the volume (optimize_hex_shapes.h) and the worst-hex pass
// (raise_worst_hexes.h), then the quality measured into out. Neither pass lets a hex invert,
// and the worst-hex pass never lowers the minimum.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/hexing/hex_quality.h"

namespace hb {

// out.min_scaled_jacobian: the minimum at the nodes given. The shape optimisation raises the
// mean and may lower the minimum, which the worst-hex pass raises back only up to its threshold:
// where the given mesh's worst hex is better than what they end at (an extrusion of a smoothed
// quad mesh, 0.82 against 0.35 on the notch; a sweep refitted to the CAD), the given mesh goes
// to the worst-hex pass alone, so the minimum never ends below its value at the start.
// pull: how a boundary node may move in the worst-hex pass (raise_worst_hexes.h); without it
// the boundary stays.
void finish_hex_mesh(BlockMeshResult &out, const Progress &progress, const BoundaryPull &pull = nullptr);

}  // namespace hb
