// Step 4b: hex quality and the smoothing pass.
#pragma once
#include <array>

#include "blocks/block_mesh.h"

namespace hb {

// Scaled Jacobian of a hex in Gmsh order: the minimum over its 8 corners of the determinant of
// the three unit edge vectors leaving the corner, ordered to be +1 on a right-handed cube.
double hex_scaled_jacobian(const std::array<Vec3, 8> &x);

// Minimum and mean scaled Jacobian of out.hexes at out.nodes.
void hex_quality(const BlockMeshResult &out, double &min_sj, double &mean_sj);

// A few Laplacian passes on the nodes inside the volume (block interior and block face
// nodes). A move is kept only when the smallest scaled Jacobian of the node's hexes does not
// drop and their mean does not drop: the global minimum never decreases, the boundary never
// moves.
void smooth_hex_mesh(BlockMeshResult &out, int iterations);

}  // namespace hb
