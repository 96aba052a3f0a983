// A point of the CAD model the hex mesh has no node at (the point where a closed curve, a circle,
// starts and ends, on a cylinder's seam): the curve's nearest hex node moves onto it. Gmsh meshes
// surfaces on the curves' 1D mesh (Mesh 2 after the plugin), which must then run from the point's
// node around the curve; without it Gmsh 4.8.4's 2D mesher crashes. Reads the model only.
#pragma once

#include "GmshConfig.h"

#include <cstddef>
#include <vector>

#include "EngineResults.h"

class GRegion;

namespace hbgmsh {

struct PointSnapStats {
  std::size_t points = 0;   // points of the volume without a hex node
  std::size_t snapped = 0;  // given the nearest node of their curves
  std::size_t refused = 0;  // the move was too far or lowered the hexes' quality
};

// Moves r's nodes in place (coordinates, class, entity, CAD classification). A move is kept when
// it is at most half the shortest hex edge at the node and every hex around the node keeps a
// scaled Jacobian > 0 and >= the minimum over all hexes before.
PointSnapStats snapNodesToPoints(const std::vector<GRegion *> &regions, Results &r);

}  // namespace hbgmsh
