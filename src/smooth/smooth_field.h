// Stage 2 (hb_smooth): global smoothing of the frame field by L-BFGS on the energy of Eq. 5 in
// Euler angles (Section 3.2): 3 unknowns on inner nodes, 1 (the angle about the normal) on
// surface nodes, none on curve and corner nodes.
#pragma once
#include <vector>

#include "core/params.h"
#include "core/progress.h"
#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct SmoothResult {
  FrameField frames;                  // smoothed field
  std::vector<double> energy_history; // Eq. 5 at the start and after every iteration
  int iterations = 0;
};

SmoothResult smooth_field(const TetMesh &mesh, const FrameField &initial, const Params &params,
                          const Progress &progress);

}  // namespace hb
