// The nodes inside the volume refitted to a boundary the caller moved. A caller that knows the
// exact CAD (the CLI, the Gmsh plugin) moves the hex mesh's boundary nodes off the tet facets
// onto it, which distorts the hexes along the boundary; the nodes inside then move as the hex
// mesher's last passes move them (finish_hex_mesh.h), the boundary nodes (surface, curve and
// corner classes) and the pinned ones held where the caller put them. The minimum scaled
// Jacobian never ends below its value at the caller's positions: where the shape optimisation
// would lower it (a mesh the method made without it, such as a sweep), the worst-hex pass runs
// alone.
#pragma once
#include <vector>

#include "blocks/block_mesh.h"

namespace hb {

// x: every node's position (out.nodes' layout). Where a hex is inverted at x the nodes inside
// are untangled first; false (out unchanged) when a hex stays inverted.
bool refit_inner_nodes(BlockMeshResult &out, const std::vector<Vec3> &x, const Progress &progress);

}  // namespace hb
