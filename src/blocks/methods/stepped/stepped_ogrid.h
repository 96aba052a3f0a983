// Stepped extrusions, step 2 for round outlines: a section loop without corners (a circle, an
// ellipse, a rounded slot) gives no polygon for the overlay to split. Round loops that nest
// around one centre (the coaxial cylinders of a stepped shaft, a counterbore, a blind hole)
// get one O-grid for all of them: a square around the centre of the innermost one and four
// rays from its corners outwards, each through every round loop of the nest to the first
// other curve it meets (another nest's loop or ray, a cornered outline) or to where it leaves
// the domain. Between two round loops the rays cut rings of 4 blocks, inside the innermost a
// square and 4 blocks around it; as every slab takes the part of the overlay inside its
// section, the blocks conform across the steps. Loops around other centres (two holes in a
// plate) are other nests, each with its O-grid. A cornered outline inside the innermost round
// one (a square boss on a round flange) is the square: the rays leave its corners.
#pragma once
#include <string>
#include <vector>

#include "blocks/methods/stepped/stepped_extrusion.h"

namespace hb {

// loops: the round loops of all slabs (one kept where several slabs share it: within side_tol,
// the sagitta tolerance); sections: every slab's outline loops (to know where a ray leaves the
// domain); targets: the other outlines' corners, which the rays aim at when they can. A round
// loop must not touch or cross another outline. curves: the overlay's other
// curves (the cornered outlines cut at their corners); on success the O-grid's curves are
// appended (the square's sides, the ray pieces, the round loops cut into arcs at the rays) and
// a cornered curve that a ray ends on is cut there. tol: the distance under which two points
// are one. Empty string on success, else why the round loops get no O-grid.
std::string add_round_ogrid(const std::vector<std::vector<Vec2>> &loops,
                            const std::vector<std::vector<std::vector<Vec2>>> &sections,
                            const std::vector<Vec2> &targets, double tol, double side_tol,
                            std::vector<std::vector<Vec2>> &curves);

}  // namespace hb
