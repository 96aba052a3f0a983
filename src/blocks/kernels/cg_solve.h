// Conjugate gradients on a sparse symmetric positive definite system (Eigen's, both triangles
// of the matrix used).
//   Inputs: the n x n matrix a, the right-hand side rhs, a start guess (or null: zero), the
//           relative residual |a x - rhs| / |rhs| to reach, the iteration limit
//           (max(1000, 4 n) when 0).
//   Output: x, the solution reached.
//   Returns: an empty string when the residual was reached, else what stopped it (residual
//           and iterations).
#pragma once
#include <Eigen/Sparse>
#include <string>

namespace hb {

std::string cg_solve(const Eigen::SparseMatrix<double> &a, const Eigen::VectorXd &rhs, const Eigen::VectorXd *guess,
                     double tolerance, Eigen::Index max_iterations, Eigen::VectorXd &x);

}  // namespace hb
