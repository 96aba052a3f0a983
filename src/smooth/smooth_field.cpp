// Stage 2 driver: L-BFGS (LBFGS++) on Eq. 5, with the iteration history, the stopping tests,
// the relative-Euler restarts and the error handling.
#include "smooth/smooth_field.h"

#include <LBFGS.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "smooth/field_objective.h"
#include "smooth/frame_parametrization.h"
#include "smooth/multilevel_smooth.h"

namespace hb {

namespace {

// Relative mode: iterations per block before the angles are folded into R0 and restarted at 0
// (they stay small, far from the Euler lock; the price is the L-BFGS memory at each restart).
constexpr int kRestartBlock = 20;
// Relative decrease test: stop when E fell by less than tol * E over the last kPast iterations.
constexpr int kPast = 5;

// Thrown from the per-iteration hook to end the L-BFGS run at an accepted point.
struct StopIterating {};

// The LBFGS++ objective plus the bookkeeping of accepted iterates. LBFGS++ has no
// per-iteration callback; RecordingLineSearch below calls accept() after each successful line
// search, i.e. exactly once per iteration, with the new iterate.
struct Driver {
  FieldObjective &objective;
  const Eigen::VectorXd &scale;  // x = scale .* y (all ones: no scaling); L-BFGS works on y
  const Progress &progress;
  const int max_iterations;
  const double tolerance;
  std::vector<double> history;  // E at the start and after every accepted iteration
  Eigen::VectorXd best_x;       // the last accepted iterate y (of the current block)
  int iterations = 0;

  double operator()(const Eigen::VectorXd &y, Eigen::VectorXd &grad) {
    const double e = objective(scale.cwiseProduct(y), grad);
    grad.array() *= scale.array();
    return e;
  }

  void accept(const Eigen::VectorXd &x, double fx) {
    // Armijo makes fx < E at the block start; after a re-centring that start is re-evaluated
    // and may differ from history.back() by round-off, so a "decrease" below round-off is
    // rejected here: the history never rises, and that point counts as converged.
    if (!(fx <= history.back())) throw StopIterating{};
    history.push_back(fx);
    best_x = x;
    ++iterations;
    progress.report(double(iterations) / double(max_iterations), "smoothing the frame field");
    const std::size_t k = history.size() - 1;
    if (k >= std::size_t(kPast) && history[k - kPast] - fx <= tolerance * std::abs(fx)) throw StopIterating{};
  }
};

template <typename Scalar>
class RecordingLineSearch {
 public:
  template <typename Foo>
  static void LineSearch(Foo &f, Scalar &fx, Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &x,
                         Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &grad, Scalar &step,
                         const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &drt,
                         const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> &xp,
                         const LBFGSpp::LBFGSParam<Scalar> &param) {
    LBFGSpp::LineSearchBacktracking<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
    f.accept(x, fx);
  }
};

void check_finite(double e, const char *when) {
  if (!std::isfinite(e)) fail(Status::Numerical, std::string("smooth: non-finite energy ") + when);
}

// Per unknown, 1 / sqrt(degree of its node) when scaling, else 1.
Eigen::VectorXd unknown_scale(const TetMesh &mesh, const FrameParametrization &par, bool by_degree) {
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(par.num_unknowns);
  if (!by_degree) return scale;
  for (Index v = 0; v < par.num_nodes(); ++v) {
    const double degree = double(mesh.node_edge_offsets[v + 1] - mesh.node_edge_offsets[v]);
    for (int p = 0; p < int(par.kind[v]); ++p) scale[par.first[v] + p] = 1.0 / std::sqrt(std::max(1.0, degree));
  }
  return scale;
}

}  // namespace

SmoothResult smooth_single_level(const TetMesh &mesh, const FrameField &initial, const Params &params,
                                 const Progress &progress, const SmoothOptions &options) {
  Eigen::VectorXd x;
  FrameParametrization par =
      make_parametrization(mesh, initial, params.smooth_variables, params.smooth_surface_nodes, &x);
  FieldObjective objective(mesh, par, resolve_threads(params.num_threads));
  const Eigen::VectorXd scale = unknown_scale(mesh, par, options.scale_by_degree);
  x.array() /= scale.array();  // from here on x holds the scaled unknowns y

  const int max_iterations = std::max(0, params.smooth_max_iterations);
  const double tolerance = std::max(0.0, params.smooth_tolerance);
  Driver driver{objective, scale, progress, std::max(1, max_iterations), tolerance, {}, x, 0};
  Eigen::VectorXd grad;
  const double e0 = driver(x, grad);
  check_finite(e0, "for the initial field");
  driver.history.push_back(e0);
  progress.report(0.0, "smoothing the frame field");

  if (par.num_unknowns > 0 && max_iterations > 0) {
    LBFGSpp::LBFGSParam<double> lp;
    lp.m = std::max(1, options.lbfgs_memory);
    // Relative gradient test: ||g|| <= tol ||g0||, scale-free in the mesh size and energy.
    // (LBFGS++'s epsilon_rel is relative to ||x||, meaningless for angles; its past/delta test
    // has an absolute floor of 1 that stops near-zero energies too early: both replaced.)
    lp.epsilon = tolerance * grad.norm();
    lp.epsilon_rel = 0.0;
    lp.past = 0;
    lp.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
    lp.max_linesearch = 40;
    const bool relative = params.smooth_variables == SmoothVariables::RelativeEuler;
    while (driver.iterations < max_iterations) {
      const int remaining = max_iterations - driver.iterations;
      const int block = relative ? std::min(kRestartBlock, remaining) : remaining;
      lp.max_iterations = block;
      const int before = driver.iterations;
      bool stopped = false, line_search_failed = false;
      double fx = 0.0;
      driver.best_x = x;
      try {
        LBFGSpp::LBFGSSolver<double, RecordingLineSearch> solver(lp);
        solver.minimize(driver, x, fx);
      } catch (const Error &) {
        throw;  // cancellation from the progress callback (hb::Error is a runtime_error too)
      } catch (const StopIterating &) {
        stopped = true;
      } catch (const std::exception &) {
        // Line search failure (no step decreases E enough, or round-off made the direction
        // uphill): converged at the last accepted point.
        line_search_failed = true;
      }
      x = driver.best_x;
      check_finite(driver.history.back(), "during smoothing");
      const int done = driver.iterations - before;
      if (stopped || !relative || done == 0) break;
      // Relative mode: returning early from a block means the gradient test passed.
      if (!line_search_failed && done < block) break;
      x.array() *= scale.array();
      recentre(par, x);  // x = 0 afterwards, in either form
    }
  }

  x.array() *= scale.array();
  SmoothResult result;
  result.frames = frames_at(par, x.data(), initial);
  result.energy_history = std::move(driver.history);
  result.iterations = driver.iterations;
  result.evaluations = int(objective.evaluations());
  progress.report(1.0, "smoothing the frame field");
  return result;
}

SmoothResult smooth_field(const TetMesh &mesh, const FrameField &initial, const Params &params,
                          const Progress &progress, const SmoothOptions &options) {
  if (options.levels > 0) return smooth_multilevel(mesh, initial, params, progress, options);
  return smooth_single_level(mesh, initial, params, progress, options);
}

SmoothResult smooth_field(const TetMesh &mesh, const FrameField &initial, const Params &params,
                          const Progress &progress) {
  return smooth_field(mesh, initial, params, progress, SmoothOptions{});
}

}  // namespace hb
