// The volume between a hex mesh's boundary quads and the surface they are chords of: what the
// hexes lose (or, on concave parts, add) by faceting a curved boundary. A volume check that
// looks for a missing or doubled block adds it back, so that coarse quads on a curved boundary
// (few intervals per turn, HB_PARAM_INTERVALS_PER_TURN) do not look like a missing block.
#pragma once
#include <array>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/sweep_projector.h"

namespace hb {

// Over the boundary quads (hex faces no other hex shares, whose 4 corners are classed on the
// boundary), the outward area times 2/3 of the offset from the quad's centre to the surface: a
// paraboloid through a square's four corners stands off it on average by 2/3 of its offset at
// the centre. Positive where the surface lies outside the quads. The faces around a missing
// block have inner corners: they are left out, and do not hide the block's volume.
double faceting_gap_volume(const std::vector<Vec3> &x, const std::vector<HexNodeClass> &node_class,
                           const std::vector<std::array<Index, 8>> &hexes, const SideProjector &surface);

}  // namespace hb
