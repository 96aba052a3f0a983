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
  int evaluations = 0;                // energy+gradient evaluations, line searches included
};

// Reads mesh.edges, node_edge_offsets/node_edges, node_kind, node_normal. Unknowns and
// variable modes: smooth/frame_parametrization.h; Eq. 5 and its gradient (OpenMP,
// params.num_threads, same bits for any thread count): smooth/field_objective.h.
// Stops after params.smooth_max_iterations iterations, or when ||grad|| <= tol ||grad_0||, or
// when E fell by less than tol * E over the last 5 iterations (tol = params.smooth_tolerance), or
// when the line search finds no decrease (converged at the last accepted point). Relative Euler
// angles are folded into the frames and restarted at 0 every 20 iterations.
// Curve and corner frames (and surface frames when !params.smooth_surface_nodes) are returned
// bit for bit; surface frames keep their third axis on node_normal.
// Throws Error: InvalidArgument (sizes), Numerical (non-finite energy), Cancelled (progress).
SmoothResult smooth_field(const TetMesh &mesh, const FrameField &initial, const Params &params,
                          const Progress &progress);

}  // namespace hb
