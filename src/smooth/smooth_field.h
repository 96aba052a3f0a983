// Stage 2 (hb_smooth): global smoothing of the frame field by L-BFGS on the energy of Eq. 5 in
// Euler angles (Section 3.2): 3 unknowns on inner nodes, 1 (the angle about the normal) on
// surface nodes, none on curve and corner nodes. Meshes of more than SmoothOptions::coarsest_nodes
// nodes are first smoothed on coarser node graphs (smooth/multilevel_smooth.h): the advancing
// front leaves long-range errors that single-level L-BFGS removes slowly.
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
  // Multilevel runs: the iterations and evaluations spent on the coarse levels (the fields
  // above are the finest level's, whose history starts at the prolonged field).
  int coarse_iterations = 0;
  int coarse_evaluations = 0;
};

// Internal knobs of the smoother (no ABI key): the defaults are what hb_smooth runs; the
// benchmarks vary them for the comparisons of issue 22.
struct SmoothOptions {
  int lbfgs_memory = 8;        // L-BFGS correction pairs
  // Coarse levels solved before the mesh, at most (0: single level). Each level has about an
  // eighth of the nodes of the one below; no level is made below one of at most coarsest_nodes
  // nodes: on smaller graphs most nodes are boundary nodes and the coarse minimum no longer
  // resembles the fine one (measured in docs/performance.md: 2 levels beat 1 at 1M tets, lose
  // at 100k). Meshes of at most coarsest_nodes nodes are smoothed on one level, as before.
  int levels = 3;
  Index coarsest_nodes = 5000;
  int prolong_sweeps = 1;      // Jacobi sweeps of the neighbour mean at dropped nodes (0.4 s per sweep at 1M tets)
  // Unknowns scaled by 1 / sqrt(number of incident edges): the diagonal of the Hessian grows
  // with the degree, so this is a Jacobi preconditioner of the L-BFGS start matrix.
  bool scale_by_degree = false;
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
// The same with explicit options: options.levels > 0 runs smooth_multilevel
// (smooth/multilevel_smooth.h), else smooth_single_level. The four-argument form runs the
// default options (multilevel on meshes of more than coarsest_nodes nodes).
SmoothResult smooth_field(const TetMesh &mesh, const FrameField &initial, const Params &params,
                          const Progress &progress, const SmoothOptions &options);
// One L-BFGS run on `mesh` (which may be a coarse level's node graph), options.levels ignored.
SmoothResult smooth_single_level(const TetMesh &mesh, const FrameField &initial, const Params &params,
                                 const Progress &progress, const SmoothOptions &options);

}  // namespace hb
