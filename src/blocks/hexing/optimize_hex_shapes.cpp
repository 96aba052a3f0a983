#include "blocks/hexing/optimize_hex_shapes.h"

#include <LBFGS.h>

#include <cmath>
#include <limits>

#include "blocks/hexing/hex_quality.h"
#include "blocks/structure/hex_topology.h"

namespace hb {

double hex_shape_energy(const BlockMeshResult &out, const std::vector<Vec3> &x, double eps, std::vector<Vec3> *grad) {
  if (grad) grad->assign(x.size(), Vec3::Zero());
  double energy = 0;
  for (const auto &h : out.hexes)
    for (int c = 0; c < 8; ++c) {
      const size_t v = size_t(h[size_t(c)]);
      size_t n[3];
      Vec3 e[3];
      for (int k = 0; k < 3; ++k) {
        n[k] = size_t(h[size_t(kHexNeighbour[c][k])]);
        e[k] = x[n[k]] - x[v];
      }
      const Vec3 d[3] = {e[1].cross(e[2]), e[2].cross(e[0]), e[0].cross(e[1])};
      const double det = e[0].dot(d[0]), root = std::sqrt(eps * eps + det * det);
      const double chi = 0.5 * (det + root), trace = e[0].squaredNorm() + e[1].squaredNorm() + e[2].squaredNorm();
      const double chi23 = std::cbrt(chi * chi);
      energy += trace / chi23;
      if (!grad) continue;
      const double dchi = 0.5 * (1 + det / root), coef = (2.0 / 3.0) * trace / (chi23 * chi) * dchi;
      for (int k = 0; k < 3; ++k) {
        const Vec3 g = 2.0 * e[k] / chi23 - coef * d[k];
        (*grad)[n[k]] += g;
        (*grad)[v] -= g;
      }
    }
  return energy;
}

namespace {

bool is_free(HexNodeClass c) { return c == HexNodeClass::BlockInterior || c == HexNodeClass::BlockFace; }

// The LBFGS++ objective over the free nodes; it remembers the best point it evaluated, since a
// failed line search leaves the solver's own iterate anywhere.
class ShapeObjective {
 public:
  ShapeObjective(const BlockMeshResult &out, double eps) : out_(out), eps_(eps), x_(out.nodes) {
    for (size_t v = 0; v < out.nodes.size(); ++v)
      if (is_free(out.node_class[v]) && !is_pinned(out, v)) free_.push_back(v);
  }

  Eigen::VectorXd start() const {
    Eigen::VectorXd z(Eigen::Index(3 * free_.size()));
    for (size_t i = 0; i < free_.size(); ++i) z.segment<3>(Eigen::Index(3 * i)) = out_.nodes[free_[i]];
    return z;
  }

  double operator()(const Eigen::VectorXd &z, Eigen::VectorXd &g) {
    for (size_t i = 0; i < free_.size(); ++i) x_[free_[i]] = z.segment<3>(Eigen::Index(3 * i));
    const double e = hex_shape_energy(out_, x_, eps_, &grad_);
    g.resize(z.size());
    for (size_t i = 0; i < free_.size(); ++i) g.segment<3>(Eigen::Index(3 * i)) = grad_[free_[i]];
    if (e < best_energy && std::isfinite(e)) best_energy = e, best = x_;
    return e;
  }

  bool empty() const { return free_.empty(); }
  double best_energy = std::numeric_limits<double>::max();
  std::vector<Vec3> best;

 private:
  const BlockMeshResult &out_;
  const double eps_;
  std::vector<Vec3> x_, grad_;
  std::vector<size_t> free_;
};

double mean_corner_volume(const BlockMeshResult &out) {
  double sum = 0;
  for (const auto &h : out.hexes)
    for (int c = 0; c < 8; ++c) {
      const Vec3 &p = out.nodes[size_t(h[size_t(c)])];
      const Vec3 e1 = out.nodes[size_t(h[size_t(kHexNeighbour[c][0])])] - p;
      const Vec3 e2 = out.nodes[size_t(h[size_t(kHexNeighbour[c][1])])] - p;
      const Vec3 e3 = out.nodes[size_t(h[size_t(kHexNeighbour[c][2])])] - p;
      sum += std::abs(e1.dot(e2.cross(e3)));
    }
  return out.hexes.empty() ? 0.0 : sum / double(8 * out.hexes.size());
}

}  // namespace

HexShapeReport optimize_hex_shapes(BlockMeshResult &out, int max_iterations) {
  HexShapeReport report;
  const double corners = 8.0 * double(out.hexes.size());
  const double eps = 1e-6 * mean_corner_volume(out);
  ShapeObjective objective(out, eps);
  if (objective.empty() || !(eps > 0) || max_iterations <= 0) return report;
  Eigen::VectorXd z = objective.start(), g;
  report.energy_before = objective(z, g) / corners;
  LBFGSpp::LBFGSParam<double> param;
  param.m = 8;
  param.max_iterations = max_iterations;
  param.epsilon = 1e-6;
  param.epsilon_rel = 1e-6;
  param.max_linesearch = 40;
  double fx = 0;
  try {
    LBFGSpp::LBFGSSolver<double> solver(param);
    report.iterations = solver.minimize(objective, z, fx);
  } catch (const std::exception &) {
    // A line search that finds no decrease: the best point evaluated so far stands.
  }
  // No finite energy evaluated (the corner volumes underflow on a mesh of edge 1e-81): the
  // nodes stay where they are.
  if (objective.best.empty()) return report;
  report.energy_after = objective.best_energy / corners;
  double min_before, mean_before, min_after, mean_after;
  hex_quality(out, min_before, mean_before);
  const std::vector<Vec3> before = out.nodes;
  out.nodes = objective.best;
  hex_quality(out, min_after, mean_after);
  report.kept = min_after > 0;
  report.min_before = min_before, report.min_after = min_after, report.mean_before = mean_before, report.mean_after = mean_after;
  if (!report.kept) out.nodes = before;
  return report;
}

}  // namespace hb
