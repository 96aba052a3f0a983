// Stepped straight extrusions: domains whose boundary is planes orthogonal to an axis d (at a
// few levels: the two caps and the steps between them) and surfaces parallel to d. The levels
// cut the domain into slabs, each a right prism with its own cross-section (a stepped shaft, a
// counterbore, a pocket, the HexMe notch). The one-slab case is sweep_extrusion.h's.
#pragma once
#include <string>
#include <vector>

#include "blocks/planar/sweep_extrusion.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct SteppedExtrusion {
  Extrusion frame;              // d, e1, e2, origin (on the lowest level); height = total height
  std::vector<double> levels;   // increasing, levels[0] = 0 (the bottom cap), back() = height
  // Per slab (between levels[i] and levels[i + 1]): its section's outline loops in (e1, e2),
  // counter-clockwise around the section (the section on their left), and the largest
  // segment of the loops (the sagitta tolerances follow it).
  std::vector<std::vector<std::vector<Vec2>>> sections;
  // Per slab, per loop point: the cut edge runs along a feature curve (both ends on curves:
  // an edge of the prism, where the section may have a corner).
  std::vector<std::vector<std::vector<char>>> on_feature;
  std::vector<double> max_segment;
  std::vector<Index> lateral_tris;  // boundary triangles off the level planes
};

// Empty string when the mesh is a stepped extrusion with at least two slabs (ex filled), else
// why not (a one-slab extrusion is refused too: that is the plain sweep's domain).
std::string detect_stepped_extrusion(const TetMesh &mesh, SteppedExtrusion &ex);

}  // namespace hb
