// Stage 4 cost and coverage: the full pipeline on every test shape (or the ones named), with
// the seconds of hb::mesh_blocks, its outcome (blocks, hexes, scaled Jacobian) or the
// NotImplemented message for shapes beyond the singularity-free slice.
//   bench_blocks [h] [shape ...]   tet size h (default 0.1), shapes default to all
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "core/error.h"
#include "core/timer.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

using namespace hb;

int main(int argc, char **argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.1;
  std::vector<std::string> shapes(argv + (argc > 2 ? 2 : argc), argv + argc);
  if (shapes.empty()) shapes = hbtest::shape_names();
  const Params params;
  std::printf("%-12s %8s %8s %6s %8s %8s %8s %9s  %s\n", "shape", "tets", "sing.f", "blocks", "hexes", "SJ min",
              "SJ mean", "seconds", "status");
  for (const std::string &shape : shapes) {
    const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, h), params, Progress());
    const FrameField init = init_field(mesh, params, Progress());
    const SmoothResult sm = smooth_field(mesh, init, params, Progress());
    const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
    Timer timer;
    try {
      const BlockMeshResult r = mesh_blocks(mesh, sm.frames, graph, params, Progress());
      std::printf("%-12s %8d %8lld %6d %8zu %8.4f %8.4f %9.3f  ok\n", shape.c_str(), mesh.num_tets(),
                  (long long)graph.num_singular_faces, r.num_blocks, r.hexes.size(), r.min_scaled_jacobian,
                  r.mean_scaled_jacobian, timer.seconds());
    } catch (const Error &e) {
      std::printf("%-12s %8d %8lld %6s %8s %8s %8s %9.3f  status %d: %s\n", shape.c_str(), mesh.num_tets(),
                  (long long)graph.num_singular_faces, "-", "-", "-", "-", timer.seconds(), int(e.status()), e.what());
    }
  }
  return 0;
}
