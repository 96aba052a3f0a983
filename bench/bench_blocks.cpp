// Stage 4 cost and coverage: the full pipeline on every test shape (or the ones named): the
// seconds of hb::mesh_blocks and of the whole pipeline, its outcome (blocks, their distinct
// corners, hexes, scaled
// Jacobian and volume error computed by tests/support/hex_checks, not by the mesher) or the
// NotImplemented message, side by side with Gmsh 4.8.4's subdivision of the same tets
// (Mesh.SubdivisionAlgorithm = 2): its hexes, scaled Jacobian, volume error against the tets
// and seconds (Gmsh's tet meshing included: subdivision is a mesh option, not a separate step).
//   bench_blocks [h] [shape ...]   tet size h (default 0.1), shapes default to all
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "core/error.h"
#include "core/timer.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "hex_checks.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

using namespace hb;

int main(int argc, char **argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.1;
  std::vector<std::string> shapes(argv + (argc > 2 ? 2 : argc), argv + argc);
  if (shapes.empty()) shapes = hbtest::shape_names();
  const Params params;
  std::printf("%-12s %7s %6s %6s %7s %7s %7s %7s %8s %7s %7s | %7s %7s %7s %8s %6s  %s\n", "shape", "tets", "sing.f",
              "blocks", "corners", "hexes", "SJ min", "SJ mean", "vol.err", "s.block", "s.all", "gmsh hx", "SJ min",
              "SJ mean", "vol.err", "s.gmsh", "status");
  for (const std::string &shape : shapes) {
    Timer all;
    const TetMesh mesh = build_tet_mesh(hbtest::mesh_shape(shape, h), params, Progress());
    const FrameField init = init_field(mesh, params, Progress());
    const SmoothResult sm = smooth_field(mesh, init, params, Progress());
    const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
    Timer timer;
    std::string status = "ok";
    BlockMeshResult r;
    try {
      r = mesh_blocks(mesh, sm.frames, graph, params, Progress());
      if (r.num_ignored_lines > 0) status = "ok, " + std::to_string(r.num_ignored_lines) + " lines ignored";
    } catch (const Error &e) {
      status = "status " + std::to_string(int(e.status())) + ": " + e.what();
    }
    const double block_seconds = timer.seconds(), all_seconds = all.seconds();
    // Gmsh's subdivision of the same shape and size.
    std::vector<double> gx;
    std::vector<std::array<int32_t, 8>> gh;
    double tet_volume = 0;
    Timer gmsh_timer;
    hbtest::subdivision_hexes(shape, h, gx, gh, tet_volume);
    const double gmsh_seconds = gmsh_timer.seconds();
    std::vector<Vec3> gp(gx.size() / 3);
    for (size_t i = 0; i < gp.size(); ++i) gp[i] = Vec3(gx[3 * i], gx[3 * i + 1], gx[3 * i + 2]);
    double gmin = 1e300, gmean = 0, gvolume = 0;
    for (const auto &hx : gh) {
      std::array<Index, 8> q;
      for (int c = 0; c < 8; ++c) q[size_t(c)] = hx[size_t(c)];
      const double sj = hbtest::scaled_jacobian(gp, q);
      gmin = std::min(gmin, sj);
      gmean += sj / double(gh.size());
      gvolume += hbtest::hex_volume(gp, q);
    }
    const double gerr = std::abs(gvolume - tet_volume) / tet_volume;
    if (r.hexes.empty()) {
      std::printf("%-12s %7d %6lld %6s %7s %7s %7s %7s %8s %7.3f %7.2f | %7zu %7.3f %7.3f %8.1e %6.2f  %s\n", shape.c_str(),
                  mesh.num_tets(), (long long)graph.num_singular_faces, "-", "-", "-", "-", "-", "-", block_seconds,
                  all_seconds, gh.size(), gmin, gmean, gerr, gmsh_seconds, status.c_str());
      continue;
    }
    double min_sj = 1e300, mean_sj = 0;
    for (const auto &hx : r.hexes) {
      const double sj = hbtest::scaled_jacobian(r.nodes, hx);
      min_sj = std::min(min_sj, sj);
      mean_sj += sj / double(r.hexes.size());
    }
    // Block corners shared by several blocks count once: the vertices of the block structure.
    std::vector<Index> corners;
    for (const auto &bc : r.block_corners) corners.insert(corners.end(), bc.begin(), bc.end());
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    std::printf("%-12s %7d %6lld %6d %7zu %7zu %7.3f %7.3f %8.1e %7.3f %7.2f | %7zu %7.3f %7.3f %8.1e %6.2f  %s\n", shape.c_str(),
                mesh.num_tets(), (long long)graph.num_singular_faces, r.num_blocks, corners.size(), r.hexes.size(),
                min_sj, mean_sj,
                hbtest::relative_volume_error(r.nodes, r.hexes, mesh), block_seconds, all_seconds, gh.size(), gmin,
                gmean, gerr, gmsh_seconds, status.c_str());
  }
  return 0;
}
