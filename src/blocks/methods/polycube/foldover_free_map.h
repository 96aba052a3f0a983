// Untangling a volume map by the foldover-free map method (Garanzha, Kaporin, Kudryavtseva,
// Protais, Ray & Sokolov, "Foldover-free maps in 50 lines of code", SIGGRAPH 2021).
//
// Inputs: a tet mesh whose positively oriented tets are the reference shapes (their rest
// shape in the input mesh), a map uvw (one point per node, possibly with inverted tets), and
// per node and coordinate whether that coordinate is free (a fixed one keeps its value: the
// boundary on its polycube target, or a chart node only within its chart's plane).
// Per tet t with reference hat-function gradients g_i and volume w_t, the Jacobian of the map
// is J = sum_i uvw_i g_i^T (det J = parametric volume / reference volume), and the energy is
//   E_eps = sum_t w_t f(J_t),  f(J) = tr(J^T J) / chi(det J, eps)^(2/3) + lambda (det J^2 + 1) / chi(det J, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// a regularised barrier: chi > 0 for every D, so inverted tets are allowed while eps > 0, and
// chi tends to max(D, 0) as eps -> 0, where f is the (shape + volume) distortion of the tet.
// E_eps is minimised over the free coordinates by L-BFGS (LBFGS++), eps lowered after each
// minimisation from the smallest det J (D-) and the energy decrease, as in the paper:
//   sigma = max(1 - E_k / E_{k-1}, 1/10),  mu = (1 - sigma) chi(D-, eps),
//   eps <- 2 sqrt(mu (mu - D-)) while D- < mu, else a floor of 1e-10 (the plain barrier).
// Output: uvw changed in place, with the counts of inverted tets before and after.
#pragma once
#include <array>
#include <vector>

#include "frame/frame.h"  // Mat3, Vec3
#include "mesh/tet_mesh.h"

namespace hb {

// The energy E_eps and its analytic gradient, per node (zero at fixed coordinates' nodes too:
// the caller masks). Exposed for its finite-difference test.
class FoldoverFreeEnergy {
 public:
  FoldoverFreeEnergy(const TetMesh &mesh, double lambda);
  // grad (resized to the node count) gets dE/duvw when non-null.
  double operator()(const std::vector<Vec3> &uvw, double eps, std::vector<Vec3> *grad) const;
  // The smallest det J over the tets and the number with det J <= 0.
  double min_det(const std::vector<Vec3> &uvw, Index *inverted) const;
  size_t num_tets() const { return weight_.size(); }

 private:
  Mat3 jacobian(const std::vector<Vec3> &uvw, size_t t) const;
  const TetMesh &mesh_;
  double lambda_;
  std::vector<std::array<Vec3, 4>> grad_;  // per tet, reference hat-function gradients
  std::vector<double> weight_;              // per tet, reference volume
};

struct FoldoverFreeOptions {
  double lambda = 1.0;       // weight of the volume term
  int max_rounds = 40;       // eps updates (outer iterations)
  int lbfgs_iterations = 150;  // L-BFGS iterations per round
  // Stop once no tet is inverted, eps is at its floor and a round lowers E by less than this.
  double relative_decrease = 1e-3;
};

struct FoldoverFreeResult {
  Index inverted_before = 0, inverted_after = 0;  // tets with det J <= 0
  double min_det_before = 0, min_det_after = 0;
  int rounds = 0;
};

// free_coord[v][d]: coordinate d of node v may move. Deterministic (no threads, fixed order).
FoldoverFreeResult untangle_foldover_free(const TetMesh &mesh, const std::vector<std::array<char, 3>> &free_coord,
                                          std::vector<Vec3> &uvw, const FoldoverFreeOptions &options = {});

// The free coordinates of a polycube map: inner nodes move freely, a node on an axis-k chart
// keeps u_k (tri_axis per boundary triangle; -1: the triangle's nodes are fixed).
std::vector<std::array<char, 3>> polycube_free_coordinates(const TetMesh &mesh, const std::vector<int> &tri_axis);

}  // namespace hb
