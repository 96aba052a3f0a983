// Stage 1 (hb_init_field): a unit frame on every node of the tet mesh.
#pragma once
#include <vector>

#include "core/params.h"
#include "core/progress.h"
#include "frame/frame.h"
#include "mesh/tet_mesh.h"

namespace hb {

using FrameField = std::vector<Quat>;  // one frame per mesh node

// Fixed frames on curves and corners, normal-constrained on surfaces, then the advancing front
// (Section 3.1) or the nearest-boundary initialization, as params.init_method says.
FrameField init_field(const TetMesh &mesh, const Params &params, const Progress &progress);

// Eq. 5: the sum over mesh edges of Eq. 4.
double field_energy(const TetMesh &mesh, const FrameField &field, int num_threads);

}  // namespace hb
