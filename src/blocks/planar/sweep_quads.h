// Sweep slice, steps 2-3: interval counts and the conforming quad mesh of the cap's 2D blocks.
// Opposite sides of every block get the same number of intervals (union-find over sides);
// each block is filled by transfinite (Coons) interpolation of its 4 sides, whose points are
// placed by arc length and shared by the two blocks along an inner side.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "blocks/planar/sweep_cap_graph.h"

namespace hb {

struct CapQuadMesh {
  std::vector<Vec2> nodes;
  std::vector<char> on_outline;  // on the cap outline (the domain's side surface)
  std::vector<char> sharp;       // at a geometric corner of the outline (a prism edge)
  std::vector<char> on_side;     // on a 2D block side (a block face once swept)
  std::vector<std::array<int, 4>> quads;  // counter-clockwise in (e1, e2)
  std::vector<int> quad_face;             // 2D block of each quad
  std::vector<std::array<int, 4>> face_corners;  // per 2D block, its corner nodes counter-clockwise
  std::vector<std::array<int, 2>> face_counts;   // per 2D block, its intervals along sides 0 and 1
  int num_inner_sides = 0, num_outline_sides = 0;
  double min_quality_unsmoothed = 0, min_quality = 0;  // 2D scaled Jacobian
};

// Empty string on success. max_turn: the curvature bound on outline sides
// (curvature_intervals.h), 0 for none.
std::string build_cap_quads(const CapGraph &g, double hex_size, double max_turn, CapQuadMesh &out);

// 2D scaled Jacobian of a counter-clockwise quad: min over corners of the sine of the angle.
double quad_quality(const std::array<Vec2, 4> &x);

}  // namespace hb
