// Sweep slice, step 1b (before the hole cuts): links between several holes that no separatrix
// reaches. The four cuts of sweep_cap_cuts.h make one such hole the O-grid of a ring, but with
// two or more of them (a disc with three holes and a field with no line to follow) the cuts
// along a round hole's normals start wherever its polygon happens to turn most, and between
// holes they cross one another or graze the outline, so the layout changes with the mesh.
// Instead each such hole is linked to the loops it faces across the cap: along the shortest
// segment between the two loops (the thinnest wall, where a block side is shortest), for every
// other loop that segment reaches without crossing the outline, a separatrix or a shorter
// link. A hole's side between two links that turns by more than a quarter of the hole is then
// cut along its normal into quarters at most (the midpoint split's spoke would meet a longer
// arc far off its normal: SJ 0.04). The faces left have as many corners as links and cuts end
// on their sides (two per end); the midpoint split makes them quads (a hexagon around a
// valence-6 centre).
#pragma once
#include <vector>

#include "blocks/planar/sweep_cap_cuts.h"

namespace hb {

// loops, linked, obstacles as for cut_isolated_holes. Nothing is done unless two or more
// holes are unlinked. Appends the links and the quarter cuts to `cuts` and marks every loop
// the links join to the outer loop's component as linked, so that cut_isolated_holes only
// cuts the holes left over.
void link_isolated_holes(const std::vector<std::vector<Vec2>> &loops, std::vector<char> &linked,
                         const std::vector<std::vector<Vec2>> &obstacles, std::vector<CapCut> &cuts);

}  // namespace hb
