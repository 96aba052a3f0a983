#include "blocks/kernels/cg_solve.h"

#include <Eigen/IterativeLinearSolvers>
#include <algorithm>

namespace hb {

std::string cg_solve(const Eigen::SparseMatrix<double> &a, const Eigen::VectorXd &rhs, const Eigen::VectorXd *guess,
                     double tolerance, Eigen::Index max_iterations, Eigen::VectorXd &x) {
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(max_iterations > 0 ? max_iterations : std::max<Eigen::Index>(1000, 4 * a.rows()));
  cg.compute(a);
  x = guess ? Eigen::VectorXd(cg.solveWithGuess(rhs, *guess)) : Eigen::VectorXd(cg.solve(rhs));
  if (cg.info() == Eigen::Success) return "";
  return "residual " + std::to_string(cg.error()) + " after " + std::to_string(cg.iterations()) + " iterations";
}

}  // namespace hb
