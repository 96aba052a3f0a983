// The smoother comparisons of issue 22, shared by the benchmarks (header only: every bench_*.cpp
// is its own executable). Timings are wall seconds, the lower of two runs (the machine is shared).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/timer.h"
#include "field/frame_field.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"

// Uniform size giving about n tets in the cylinder r = 0.5, height 1 (regular-tet volume h^3/(6 sqrt 2)).
// Gmsh meshes come out ~1.85 times coarser than regular tets of that edge: calibrated on this cylinder.
static inline double cylinder_size_for(double n) { return std::cbrt(6.0 * std::sqrt(2.0) * M_PI * 0.25 / (1.85 * n)); }

struct TimedSmooth {
  hb::SmoothResult result;
  double seconds = 0;
};

static inline TimedSmooth timed_smooth(const hb::TetMesh &mesh, const hb::FrameField &f, const hb::Params &p,
                                       const hb::SmoothOptions &o, int runs = 2) {
  TimedSmooth best;
  best.seconds = 1e300;
  for (int r = 0; r < runs; ++r) {
    hb::Timer t;
    hb::SmoothResult s = hb::smooth_field(mesh, f, p, hb::Progress(), o);
    const double sec = t.seconds();
    if (sec < best.seconds) best = {std::move(s), sec};
  }
  return best;
}

// First iteration whose energy is within `rel` of target (-1: never).
static inline int iterations_to(const hb::SmoothResult &r, double target, double rel) {
  for (std::size_t k = 0; k < r.energy_history.size(); ++k)
    if (r.energy_history[k] <= target * (1.0 + rel)) return int(k);
  return -1;
}

// Single level against the default levels and 1 or 2 forced levels.
static inline void levels_table(const char *name, const hb::TetMesh &mesh, const hb::FrameField &f, const hb::Params &p) {
  std::printf("\n# smoothing levels: %s, %d tets, %d nodes, 1 thread, tol %.0e\n", name, int(mesh.num_tets()),
              int(mesh.num_nodes()), p.smooth_tolerance);
  std::printf("%-8s %8s %7s %7s %12s %12s %8s %8s\n", "levels", "sec", "fine_it", "coarse", "E_fine_start", "E_final", "dE_%",
              "it_to_1%");
  double e_ref = 0;
  // Single level, the default, then 1 and 2 levels forced (coarsest 500 nodes).
  const char *labels[] = {"single", "default", "1", "2"};
  for (int row = 0; row < 4; ++row) {
    hb::SmoothOptions o;
    o.levels = row == 0 ? 0 : row == 1 ? o.levels : row - 1;
    if (row >= 2) o.coarsest_nodes = 500;
    const TimedSmooth t = timed_smooth(mesh, f, p, o);
    const double e = t.result.energy_history.back();
    if (row == 0) e_ref = e;
    std::printf("%-8s %8.2f %7d %7d %12.2f %12.2f %+8.2f %8d\n", labels[row], t.seconds, t.result.iterations,
                t.result.coarse_iterations, t.result.energy_history.front(), e, 100.0 * (e - e_ref) / e_ref,
                iterations_to(t.result, e_ref, 0.01));
    std::fflush(stdout);
  }
}

// The stop tolerance that gives the default run's final energy, then the iterations and seconds
// to reach that energy within 1% for L-BFGS memories, the degree scaling, single level and the
// default levels.
static inline void iteration_table(const char *name, const hb::TetMesh &mesh, const hb::FrameField &f, const hb::Params &p) {
  hb::SmoothOptions single;
  single.levels = 0;
  const TimedSmooth ref = timed_smooth(mesh, f, p, single, 1);
  const double e_ref = ref.result.energy_history.back();
  std::printf("\n# iteration study: %s, %d tets; reference (tol %.0e, m 8, single level): E %.2f in %d iterations, %.2f s\n",
              name, int(mesh.num_tets()), p.smooth_tolerance, e_ref, ref.result.iterations, ref.seconds);
  std::printf("%-6s %6s %12s %8s\n", "tol", "iters", "E_final", "dE_%");
  for (double tol : {1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6}) {
    hb::Params q = p;
    q.smooth_tolerance = tol;
    q.smooth_max_iterations = 1000;
    const TimedSmooth t = timed_smooth(mesh, f, q, single, 1);
    const double e = t.result.energy_history.back();
    std::printf("%-6.0e %6d %12.2f %+8.2f\n", tol, t.result.iterations, e, 100.0 * (e - e_ref) / e_ref);
    std::fflush(stdout);
  }
  std::printf("to E_ref + 1%% (tol 1e-7, at most 1000 iterations; seconds prorated by iterations):\n");
  std::printf("%-3s %-7s %-6s %8s %7s %8s %12s\n", "m", "scaling", "levels", "it_to_1%", "coarse", "sec_to", "E_final");
  for (int levels : {0, hb::SmoothOptions{}.levels})
    for (bool scaled : {false, true})
      for (int m : {5, 8, 10, 20}) {
        hb::Params q = p;
        q.smooth_tolerance = 1e-7;
        q.smooth_max_iterations = 1000;
        hb::SmoothOptions o;
        o.lbfgs_memory = m;
        o.scale_by_degree = scaled;
        o.levels = levels;
        const TimedSmooth t = timed_smooth(mesh, f, q, o, 1);
        const int k = iterations_to(t.result, e_ref, 0.01);
        const double per_it = t.seconds / std::max(1, t.result.iterations);
        std::printf("%-3d %-7s %-6d %8d %7d %8.2f %12.2f\n", m, scaled ? "degree" : "none", levels, k,
                    t.result.coarse_iterations, k < 0 ? -1.0 : per_it * k, t.result.energy_history.back());
        std::fflush(stdout);
      }
}
