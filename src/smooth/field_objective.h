// Eq. 5 (sum of Eq. 4 over the mesh edges) and its gradient with respect to the unknowns of a
// FrameParametrization, evaluated with OpenMP in three passes:
//   1. per node: its rotation (computed once, read by every neighbour) and unknown axes;
//   2. per edge: Eq. 4 and the world-frame torque T on its first node (the second gets -T);
//   3. per node: gather +-T over its incident edges (CSR adjacency), turn it into the body
//      frame, project on the axes of its unknowns.
// Each pass writes only its own entries (no atomics, no write conflicts), and the energy is
// summed over fixed blocks of edges in a fixed order: results are bit-identical for any number
// of threads. Evaluating each edge once and storing 3 doubles per edge costs less than
// evaluating it from both ends.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

#include "mesh/tet_mesh.h"
#include "smooth/frame_parametrization.h"

namespace hb {

class FieldObjective {
 public:
  // mesh and par must outlive the objective; par may be re-centred between evaluations.
  FieldObjective(const TetMesh &mesh, const FrameParametrization &par, int num_threads);

  // E(x); when grad is given, also dE/dx (resized to par.num_unknowns).
  double evaluate(const Eigen::VectorXd &x, Eigen::VectorXd *grad);
  // The LBFGS++ functor form.
  double operator()(const Eigen::VectorXd &x, Eigen::VectorXd &grad) { return evaluate(x, &grad); }

  long long evaluations() const { return evaluations_; }

 private:
  const TetMesh &mesh_;
  const FrameParametrization &par_;
  int num_threads_;
  long long evaluations_ = 0;
  // Per-evaluation caches.
  std::vector<Mat3> rotation_;               // per node
  std::vector<std::array<Vec3, 3>> axes_;    // per node: body axes of its unknowns
  std::vector<Vec3> edge_torque_;            // per edge: world torque on its first node
  std::vector<double> block_energy_;         // per block of kEnergyBlock edges
};

}  // namespace hb
