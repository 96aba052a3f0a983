// Stage 2 cost: seconds per energy+gradient evaluation of Eq. 5 (1 and 2 threads) and per
// L-BFGS iteration, absolute vs relative Euler angles, on a synthetic structured mesh: an
// n^3 grid of nodes, each cube split into 6 tets (Freudenthal: edges along the 7 directions
// with components in {0, 1}), made by hand: hbtest::grid_tet_mesh (tests/support).
//   bench_smooth [size ...]   sizes are approximate tet counts (default 100000 1000000)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "core/params.h"
#include "core/timer.h"
#include "field/frame_field.h"
#include "smooth/field_objective.h"
#include "smooth/frame_parametrization.h"
#include "smooth/smooth_field.h"
#include "grid_tet_mesh.h"  // tests/support

using namespace hb;

// Frames with an axis on the normal at surface nodes. `noise` in radians around a smooth
// twist of the box field (a rough stand-in for an initialised field); noise < 0: uniformly
// random frames.
static FrameField make_field(const TetMesh &m, int n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  FrameField f(m.node_kind.size());
  for (std::size_t v = 0; v < f.size(); ++v) {
    Quat q;
    if (noise < 0) {
      q = Quat(g(rng), g(rng), g(rng), g(rng));
    } else {
      const double twist = 0.8 * m.points[v].z() / double(n);
      q = Quat(Eigen::AngleAxisd(twist, Vec3::UnitZ())) *
          Quat(Eigen::AngleAxisd(noise * std::abs(g(rng)), Vec3(g(rng), g(rng), g(rng)).normalized()));
    }
    q.normalize();
    if (m.node_kind[v] == NodeKind::Surface) q = snap_axis_to(q, m.node_normal[v]);
    f[v] = q;
  }
  return f;
}

// Process CPU seconds: on a shared machine wall time also counts other people's processes.
static double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct EvalCost {
  double wall, cpu;  // seconds per evaluation (best of 3 runs of >= 0.5 s)
};

static EvalCost seconds_per_eval(const TetMesh &m, const FrameField &f, SmoothVariables mode, int threads) {
  Eigen::VectorXd x, g;
  const FrameParametrization par = make_parametrization(m, f, mode, true, &x);
  FieldObjective obj(m, par, threads);
  obj.evaluate(x, &g);  // warm-up
  EvalCost best{1e300, 1e300};
  for (int rep = 0; rep < 3; ++rep) {
    int count = 0;
    Timer t;
    const double c0 = cpu_seconds();
    do {
      obj.evaluate(x, &g);
      ++count;
    } while (t.seconds() < 0.5);
    best.wall = std::min(best.wall, t.seconds() / count);
    best.cpu = std::min(best.cpu, (cpu_seconds() - c0) / count);
  }
  return best;
}

int main(int argc, char **argv) {
  std::vector<double> sizes;
  for (int a = 1; a < argc; ++a) sizes.push_back(std::atof(argv[a]));
  if (sizes.empty()) sizes = {1e5, 1e6};
  for (double tets : sizes) {
    const int n = std::max(3, int(std::lround(std::cbrt(tets / 6.0))) + 1);
    const TetMesh m = hbtest::grid_tet_mesh(n);
    const double ntets = 6.0 * std::pow(n - 1, 3);
    std::printf("grid %d^3 nodes: %d nodes, %zu edges, %.0f tets\n", n, int(m.node_kind.size()), m.edges.size(), ntets);
    const FrameField random = make_field(m, n, -1.0, 1);
    for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
      const char *name = mode == SmoothVariables::AbsoluteEuler ? "absolute" : "relative";
      for (int threads : {1, 2}) {
        const EvalCost c = seconds_per_eval(m, random, mode, threads);
        std::printf("  %s, %d thread(s): %.4f s wall, %.4f s CPU per energy+gradient (per 1M tets: %.4f wall, %.4f CPU)\n",
                    name, threads, c.wall, c.cpu, c.wall * 1e6 / ntets, c.cpu * 1e6 / ntets);
      }
    }
    for (const char *field : {"random", "twist+noise"}) {
      const FrameField f = field[0] == 'r' ? random : make_field(m, n, 0.4, 2);
      for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
        Params p;
        p.smooth_variables = mode;
        p.num_threads = 2;
        p.smooth_max_iterations = 100;
        Timer t;
        const SmoothResult r = smooth_field(m, f, p, Progress());
        const double s = t.seconds();
        std::printf("  smooth %-11s %s: E %.6g -> %.6g, %d iterations, %d evaluations, %.3f s wall "
                    "(%.4f s per iteration, 2 threads)\n",
                    field, mode == SmoothVariables::AbsoluteEuler ? "absolute" : "relative", r.energy_history.front(),
                    r.energy_history.back(), r.iterations, r.evaluations, s, s / std::max(1, r.iterations));
      }
    }
  }
  return 0;
}
