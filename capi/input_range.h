// Checks of the caller's numbers against the range the engine computes in, so that a mesh or a
// hex size outside it gets a message naming the range instead of a misleading one from deep in
// a stage (a cube of edge 1e200 had "zero volume (... = nan)": its squared lengths overflow; a
// hex size larger than the part had "polycube parametrization folds").
#pragma once
#include <vector>

#include "core/params.h"
#include "mesh/tet_mesh.h"

namespace hbc {

// Coordinates up to kMaxCoordinate in magnitude and a mesh spanning at least kMinExtent: where
// the whole pipeline meshes a part as it does at unit scale (input_range.cpp says why these
// bounds). Non-finite values are left to the mesh validation (HB_ERR_MESH_NONFINITE).
// InvalidArgument otherwise.
inline constexpr double kMaxCoordinate = 1e30, kMinExtent = 1e-30;
void check_coordinate_range(const std::vector<double> &xyz);

// A hex size (when set) no larger than the part's largest extent: InvalidArgument otherwise.
void check_hex_size_fits(const hb::TetMesh &mesh, const hb::Params &params);

}  // namespace hbc
