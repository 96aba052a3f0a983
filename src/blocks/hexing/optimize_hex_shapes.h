// Shape optimisation of a valid hex mesh: the nodes inside the volume (block interior and block
// face nodes; the boundary stays) minimise
//   E = sum over hexes, over their 8 corners, of  f(J) = tr(J^T J) / chi(det J, eps)^(2/3),
// J = [e1 e2 e3] the corner's three edge vectors (the Gmsh corner order, right-handed),
// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2 the regularised determinant of Garanzha, Kaporin,
// Kudryavtseva, Protais, Ray & Sokolov (SIGGRAPH 2021). f is scale-free and at its least, 3,
// where the corner's edges are orthogonal and of one length (a scaled Jacobian of 1); with
// eps a millionth of the mean corner volume it is a barrier against inverting a corner. By
// L-BFGS (LBFGS++) with the analytic gradient:
//   dE/de_k = 2 e_k / chi^(2/3) - (2/3) tr(J^T J) chi^(-5/3) chi'(D) dD/de_k,
//   chi'(D) = (1 + D / sqrt(eps^2 + D^2)) / 2,  dD/de1 = e2 x e3, dD/de2 = e3 x e1, dD/de3 = e1 x e2.
// The energy weighs every corner, so the mean scaled Jacobian rises while the minimum may fall a
// little: raise_worst_hexes.h, which follows, takes care of the worst hexes. The result is kept
// when no hex is inverted; otherwise every node goes back. Deterministic (no threads).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "blocks/block_mesh.h"

namespace hb {

struct HexShapeReport {
  double energy_before = 0, energy_after = 0;  // E / (8 * hexes): 3 for a mesh of cubes
  int iterations = 0;
  bool kept = false;
  double min_before = 0, min_after = 0, mean_before = 0, mean_after = 0;  // scaled Jacobian
};

// E and its gradient for the positions x (3 per node of out.nodes) (exposed for the tests).
double hex_shape_energy(const BlockMeshResult &out, const std::vector<Vec3> &x, double eps, std::vector<Vec3> *grad);

HexShapeReport optimize_hex_shapes(BlockMeshResult &out, int max_iterations);

}  // namespace hb
