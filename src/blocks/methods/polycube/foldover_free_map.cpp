#include "blocks/methods/polycube/foldover_free_map.h"

#include <LBFGS.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace hb {

namespace {

// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, in the form without cancellation for D < 0,
// with dchi/dD = chi / sqrt(eps^2 + D^2).
struct Chi {
  double value, derivative;
};
Chi chi(double d, double eps) {
  const double s = std::sqrt(eps * eps + d * d);
  const double c = d >= 0 ? 0.5 * (d + s) : 0.5 * eps * eps / (s - d);
  return {c, c / s};
}

// dD/dJ for D = det J: the cofactor matrix (columns: cross products of the other two).
Mat3 cofactor(const Mat3 &j) {
  Mat3 c;
  c.col(0) = j.col(1).cross(j.col(2));
  c.col(1) = j.col(2).cross(j.col(0));
  c.col(2) = j.col(0).cross(j.col(1));
  return c;
}

constexpr double kEpsFloor = 1e-10;

// The LBFGS++ objective over the free coordinates, keeping the lowest point it evaluates (a
// failed line search leaves x at a trial point).
class Objective {
 public:
  Objective(const FoldoverFreeEnergy &energy, const std::vector<std::array<Index, 3>> &var, std::vector<Vec3> &uvw)
      : energy_(energy), var_(var), uvw_(uvw) {}
  double eps = 1.0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;

  void scatter(const Eigen::VectorXd &x) const {
    for (size_t v = 0; v < var_.size(); ++v)
      for (int d = 0; d < 3; ++d)
        if (var_[v][size_t(d)] >= 0) uvw_[v][d] = x[var_[v][size_t(d)]];
  }
  double operator()(const Eigen::VectorXd &x, Eigen::VectorXd &g) {
    scatter(x);
    const double e = energy_(uvw_, eps, &grad_);
    g.resize(x.size());
    for (size_t v = 0; v < var_.size(); ++v)
      for (int d = 0; d < 3; ++d)
        if (var_[v][size_t(d)] >= 0) g[var_[v][size_t(d)]] = grad_[v][d];
    if (e < best) best = e, best_x = x;
    return e;
  }

 private:
  const FoldoverFreeEnergy &energy_;
  const std::vector<std::array<Index, 3>> &var_;
  std::vector<Vec3> &uvw_;
  std::vector<Vec3> grad_;
};

}  // namespace

FoldoverFreeEnergy::FoldoverFreeEnergy(const TetMesh &mesh, double lambda)
    : mesh_(mesh), lambda_(lambda), grad_(mesh.tets.size()), weight_(mesh.tets.size()) {
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto &tet = mesh.tets[t];
    Mat3 e;
    for (int c = 0; c < 3; ++c) e.col(c) = mesh.points[size_t(tet[size_t(c + 1)])] - mesh.points[size_t(tet[0])];
    const Mat3 inv = e.inverse();
    weight_[t] = e.determinant() / 6.0;
    for (int k = 0; k < 3; ++k) grad_[t][size_t(k + 1)] = inv.row(k).transpose();
    grad_[t][0] = -(grad_[t][1] + grad_[t][2] + grad_[t][3]);
  }
}

Mat3 FoldoverFreeEnergy::jacobian(const std::vector<Vec3> &uvw, size_t t) const {
  Mat3 j = Mat3::Zero();
  for (size_t i = 0; i < 4; ++i) j += uvw[size_t(mesh_.tets[t][i])] * grad_[t][i].transpose();
  return j;
}

double FoldoverFreeEnergy::operator()(const std::vector<Vec3> &uvw, double eps, std::vector<Vec3> *grad) const {
  if (grad) grad->assign(uvw.size(), Vec3::Zero());
  double e = 0;
  for (size_t t = 0; t < weight_.size(); ++t) {
    const Mat3 j = jacobian(uvw, t);
    const double d = j.determinant(), tr = j.squaredNorm();
    const Chi c = chi(d, eps);
    const double c23 = std::cbrt(c.value * c.value);  // chi^(2/3)
    e += weight_[t] * (tr / c23 + lambda_ * (d * d + 1) / c.value);
    if (!grad) continue;
    // df/dJ = 2 J / chi^(2/3) + df/dD cof(J), with chi' = dchi/dD and
    // df/dD = -2/3 tr chi^(-5/3) chi' + lambda (2 D / chi - (D^2 + 1) chi' / chi^2).
    const double dfd = -2.0 / 3.0 * tr / (c23 * c.value) * c.derivative +
                       lambda_ * (2 * d / c.value - (d * d + 1) / (c.value * c.value) * c.derivative);
    const Mat3 dfdj = weight_[t] * (2.0 / c23 * j + dfd * cofactor(j));
    for (size_t i = 0; i < 4; ++i) (*grad)[size_t(mesh_.tets[t][i])] += dfdj * grad_[t][i];
  }
  return e;
}

double FoldoverFreeEnergy::min_det(const std::vector<Vec3> &uvw, Index *inverted) const {
  double m = std::numeric_limits<double>::infinity();
  Index bad = 0;
  for (size_t t = 0; t < weight_.size(); ++t) {
    const double d = jacobian(uvw, t).determinant();
    m = std::min(m, d);
    bad += !(d > 0);
  }
  if (inverted) *inverted = bad;
  return m;
}

FoldoverFreeResult untangle_foldover_free(const TetMesh &mesh, const std::vector<std::array<char, 3>> &free_coord,
                                          std::vector<Vec3> &uvw, const FoldoverFreeOptions &options) {
  const FoldoverFreeEnergy energy(mesh, options.lambda);
  FoldoverFreeResult r;
  r.min_det_before = r.min_det_after = energy.min_det(uvw, &r.inverted_before);
  r.inverted_after = r.inverted_before;
  std::vector<std::array<Index, 3>> var(uvw.size(), std::array<Index, 3>{{-1, -1, -1}});
  Index nv = 0;
  for (size_t v = 0; v < uvw.size(); ++v)
    for (size_t d = 0; d < 3; ++d)
      if (free_coord[v][d]) var[v][d] = nv++;
  if (nv == 0 || mesh.tets.empty()) return r;
  Eigen::VectorXd x(nv);
  for (size_t v = 0; v < uvw.size(); ++v)
    for (size_t d = 0; d < 3; ++d)
      if (var[v][d] >= 0) x[var[v][d]] = uvw[v][int(d)];

  Objective objective(energy, var, uvw);
  const double dmin0 = std::min(r.min_det_before, 0.0);
  objective.eps = std::sqrt(1e-6 + 0.04 * dmin0 * dmin0);
  LBFGSpp::LBFGSParam<double> lp;
  lp.m = 8;
  lp.epsilon = 1e-8;
  lp.epsilon_rel = 1e-8;
  lp.max_iterations = std::max(1, options.lbfgs_iterations);
  lp.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  lp.max_linesearch = 40;
  double e_prev = std::numeric_limits<double>::infinity();
  for (int round = 0; round < options.max_rounds; ++round) {
    objective.best = std::numeric_limits<double>::infinity();
    double fx = 0;
    try {
      LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(lp);
      solver.minimize(objective, x, fx);
    } catch (const std::exception &) {
      // The line search found no lower point: the minimisation ends at the best one seen.
    }
    if (objective.best_x.size() == x.size()) x = objective.best_x;
    objective.scatter(x);
    r.rounds = round + 1;
    const double e = objective.best;
    const double dmin = energy.min_det(uvw, &r.inverted_after);
    r.min_det_after = dmin;
    const double decrease = std::isfinite(e_prev) ? 1 - e / e_prev : 1.0;
    if (r.inverted_after == 0 && objective.eps <= kEpsFloor && decrease < options.relative_decrease) break;
    const double sigma = std::max(decrease, 0.1);
    const double mu = (1 - sigma) * chi(dmin, objective.eps).value;
    objective.eps = dmin < mu ? std::max(2 * std::sqrt(mu * (mu - dmin)), kEpsFloor) : kEpsFloor;
    e_prev = energy(uvw, objective.eps, nullptr);
  }
  return r;
}

std::vector<std::array<char, 3>> polycube_free_coordinates(const TetMesh &mesh, const std::vector<int> &tri_axis) {
  std::vector<std::array<char, 3>> free(mesh.points.size(), std::array<char, 3>{{1, 1, 1}});
  for (size_t b = 0; b < mesh.boundary_tris.size(); ++b)
    for (Index v : mesh.boundary_tris[b]) {
      if (tri_axis[b] >= 0) free[size_t(v)][size_t(tri_axis[b])] = 0;
      else free[size_t(v)] = {{0, 0, 0}};
    }
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto &t : mesh.tets)
    for (Index v : t) used[size_t(v)] = 1;
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) free[v] = {{0, 0, 0}};
  return free;
}

}  // namespace hb
