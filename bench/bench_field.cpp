// Stage timings on a cylinder at growing sizes: hb_init_field (advancing front), its literal
// quadratic reference at ~50k tets, smoothing and the graph. Prints seconds, peak memory and the
// fitted exponent of the front's time against the number of tets.
//   bench_field [tets ...]        default: 10000 100000 1000000
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/timer.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "smooth_study.h"
#include "test_shapes.h"

using namespace hb;

static double peak_mb() {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

static double size_for(double n) { return cylinder_size_for(n); }

int main(int argc, char **argv) {
  std::vector<double> targets;
  for (int i = 1; i < argc; ++i) targets.push_back(std::atof(argv[i]));
  if (targets.empty()) targets = {1e4, 1e5, 1e6};
  Params p;
  p.num_threads = 1;
  std::printf("%9s %9s %8s %8s %8s %8s %8s %6s %9s %9s\n", "tets", "nodes", "mesh_s", "init_s", "smooth_s",
              "graph_s", "peak_MB", "iters", "E_init", "E_smooth");
  std::vector<double> xs, ys;
  for (double n : targets) {
    const MeshInput in = hbtest::mesh_shape("cylinder", size_for(n));
    Timer t0;
    const TetMesh mesh = build_tet_mesh(in, p, Progress());
    const double s_mesh = t0.seconds();
    Timer t1;
    const FrameField f = init_field(mesh, p, Progress());
    const double s_init = t1.seconds();
    Timer t2;
    const SmoothResult s = smooth_field(mesh, f, p, Progress());
    const double s_smooth = t2.seconds();
    Timer t3;
    const SingularityGraph g = extract_graph(mesh, s.frames, p, Progress());
    const double s_graph = t3.seconds();
    std::printf("%9d %9d %8.2f %8.2f %8.2f %8.2f %8.0f %6d %9.1f %9.1f\n", mesh.num_tets(), mesh.num_nodes(), s_mesh,
                s_init, s_smooth, s_graph, peak_mb(), s.iterations, field_energy(mesh, f, 1),
                s.energy_history.back());
    xs.push_back(std::log(double(mesh.num_tets())));
    ys.push_back(std::log(s_init));
    std::fflush(stdout);
  }
  if (xs.size() >= 2) {
    const double k = (ys.back() - ys.front()) / (xs.back() - xs.front());
    std::printf("advancing front: time ~ tets^%.2f\n", k);
  }
  // The literal O(n^2) selection against the heap, at about 50k tets.
  const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape("cylinder", size_for(5e4)), p, Progress());
  Timer a;
  init_field(mesh, p, Progress());
  const double fast = a.seconds();
  Params q = p;
  q.init_method = InitMethod::AdvancingFrontQuadratic;
  Timer b;
  init_field(mesh, q, Progress());
  const double slow = b.seconds();
  std::printf("at %d tets: heap %.2f s, quadratic reference %.2f s, speed-up %.1fx\n", mesh.num_tets(), fast, slow,
              slow / fast);
  return 0;
}
