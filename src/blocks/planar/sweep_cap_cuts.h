// Sweep slice, step 1b: cuts that make every 2D block of a multiply connected cap a disc.
// A hole of the cap (an inner outline loop) that no separatrix links to the outer outline
// would leave a ring-shaped face, which no quad block covers: the pipe's annulus, or any
// section whose field has no singular point near the hole. From such a loop, segments along
// its inward normals (the direction of a frame axis there, since the boundary frames are
// aligned with the outline) run to the nearest outline loop; four of them, a quarter of the
// perimeter apart, split the ring into four quadrilateral blocks, the O-grid of a ring.
#pragma once
#include <string>
#include <vector>

#include "blocks/planar/sweep_extrusion.h"  // Vec2

namespace hb {

struct CapCut {
  std::vector<Vec2> poly;  // from the hole loop into the cap, to where it meets another loop
};

// loops: the cap's outline loops (cap on their left, so the outer loop is counter-clockwise
// and holes clockwise). linked[l]: loop l already belongs to the outer loop's component of the
// cap graph (through separatrices). obstacles: the separatrices, which a cut must not cross.
// Appends the cuts to `cuts`; empty string on success, else why the cap cannot be cut.
std::string cut_isolated_holes(const std::vector<std::vector<Vec2>> &loops, const std::vector<char> &linked,
                               const std::vector<std::vector<Vec2>> &obstacles, std::vector<CapCut> &cuts);

// Signed area of a closed loop (positive counter-clockwise).
double loop_signed_area(const std::vector<Vec2> &loop);

}  // namespace hb
