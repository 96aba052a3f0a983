// Stepped extrusions, step 2: one 2D block structure for all slabs. Every slab's section
// outline is imprinted on the others (projected along the axis): the overlay is a planar graph
// whose regions are each inside or outside every section (a concave corner is cut along both
// its sides' continuations, and so is every corner of a hole that touches no other outline).
// A region with 4 corners is one block; one with n others is split into n quads around its
// centre, joined to the midpoints of its sides; a side split at its midpoint is split in both
// regions it bounds (a 4-cornered neighbour is then split too), so the layout conforms. Loops
// without corners (round sections) get one O-grid for all slabs (stepped_ogrid.h), whose
// square, rays and arcs join the overlay's curves. The field plays no part: every region is a
// polygon whose corners are the outlines' corners, their meeting points, the continuations'
// ends and the O-grid's vertices.
#pragma once
#include <string>
#include <vector>

#include "blocks/methods/stepped/stepped_extrusion.h"
#include "blocks/planar/sweep_cap_graph.h"

namespace hb {

struct SteppedLayout {
  CapGraph graph;                       // the 2D blocks (4 corners each) of the overlay
  std::vector<std::vector<char>> in_slab;  // per 2D block, per slab: inside that slab's section
  // Per slab, the corners of its section outline (2D points): a node there is sharp in that slab.
  std::vector<std::vector<Vec2>> slab_corners;
  int num_regions = 0;                  // overlay regions inside the domain
};

// Empty string on success, else why the overlay has no such layout.
std::string build_stepped_layout(const SteppedExtrusion &ex, double tol, SteppedLayout &out);

}  // namespace hb
