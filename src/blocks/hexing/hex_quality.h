// Step 4b: hex quality and the smoothing pass.
#pragma once
#include <array>
#include <functional>
#include <string>

#include "blocks/block_mesh.h"

namespace hb {

// Scaled Jacobian of a hex in Gmsh order: the minimum over its 8 corners of the determinant of
// the three unit edge vectors leaving the corner, ordered to be +1 on a right-handed cube.
double hex_scaled_jacobian(const std::array<Vec3, 8> &x);

// Minimum and mean scaled Jacobian of out.hexes at out.nodes.
void hex_quality(const BlockMeshResult &out, double &min_sj, double &mean_sj);

// Moves a boundary node's target back onto the boundary; false when the node must stay.
using BoundaryPull = std::function<bool(size_t node, Vec3 &target)>;

// A few Laplacian passes on the nodes inside the volume (block interior and block face
// nodes). A move is kept only when the smallest scaled Jacobian of the node's hexes does not
// drop and their mean does not drop: the global minimum never decreases. The boundary never
// moves, but for the Surface nodes `pull` lets go: those move toward the mean of their
// boundary neighbours, pulled back onto the boundary, under the same guard.
void smooth_hex_mesh(BlockMeshResult &out, int iterations, const BoundaryPull &pull = nullptr);

// A method's last step: the quality before (min_scaled_jacobian_unsmoothed), smooth_hex_mesh,
// the quality after; throws Status::Blocks ("mesh_blocks: the <what> has inverted hexes ...")
// when a hex is still inverted: never a wrong mesh.
void smooth_and_measure(BlockMeshResult &out, int iterations, const std::string &what,
                        const BoundaryPull &pull = nullptr);

}  // namespace hb
