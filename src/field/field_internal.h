// Pieces of hb_init_field shared by its files (not part of the engine's interface).
#pragma once
#include <vector>

#include "field/frame_field.h"

namespace hb {

// Frames on curve and corner nodes (fixed for the rest of the pipeline); assigned[v] set to 1
// for them. Returns the number of nodes assigned.
Index assign_feature_frames(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned);

// For every connected component of the mesh without any assigned node (a sphere, a torus:
// no feature curve), assigns one seed frame on its lowest-numbered boundary node.
void seed_featureless_components(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned);

// The interpolated frame of node v from its assigned mesh neighbours (weights 1 / distance),
// snapped to the normal on surface nodes. Requires at least one assigned neighbour.
Quat neighbour_frame(const TetMesh &mesh, const FrameField &field, const std::vector<char> &assigned, Index v);

// Eq. 3 restricted to r <= radius: the integral over r of the largest distance (Eq. 1)
// between frame fv and the assigned frames within B(v, r).
class SpatialGrid;
double steadiness_integral(const TetMesh &mesh, const SpatialGrid &grid, const FrameField &field,
                           const std::vector<char> &assigned, Index v, const Quat &fv, double radius,
                           std::vector<std::pair<double, double>> &scratch);

// Section 3.1: fills every unassigned node by the advancing front (only the surface nodes when
// fill_volume is false). quadratic: the literal selection (linear scan of all candidates, eager
// updates), for benchmarks only.
void advancing_front(const TetMesh &mesh, const Params &params, const Progress &progress, FrameField &field,
                     std::vector<char> &assigned, bool quadratic, bool fill_volume);

// Fig. 5's simple method: every inner node takes the frame of its nearest boundary node.
void nearest_boundary_fill(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned);

}  // namespace hb
