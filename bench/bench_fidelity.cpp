// Stage 4 geometric fidelity: where the hex mesh's volume error comes from, per test shape.
// For every shape: the hex size against the tet mesh's boundary edge length, the boundary
// quads, the distance of their nodes to the faceted tet boundary (mean and max, over the hex
// size), the volume error as meshed, the volume error once every boundary node is moved to its
// closest point on the tet boundary (what is left is the chords of the quads, not the nodes),
// and the mean sag of the boundary quads' centres below the tet surface (positive: inside).
//   bench_fidelity [h] [shape ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "hex_checks.h"
#include "mesh/closest_point.h"
#include "pipeline_run.h"
#include "test_shapes.h"

using namespace hb;

namespace {

// Closest point of the tet boundary (brute force: a bench, not the mesher).
Vec3 closest_on_boundary(const TetMesh &mesh, const Vec3 &p) {
  Vec3 best = p;
  double d = 1e300;
  for (const auto &t : mesh.boundary_tris) {
    const Vec3 q = closest_point_on_triangle(p, mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
    const double e = (q - p).squaredNorm();
    if (e < d) d = e, best = q;
  }
  return best;
}

}  // namespace

int main(int argc, char **argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.1;
  std::vector<std::string> shapes(argv + (argc > 2 ? 2 : argc), argv + argc);
  if (shapes.empty()) shapes = hbtest::shape_names();
  std::printf("%-12s %6s %6s %7s %7s %9s %9s %9s %9s %9s %6s %6s\n", "shape", "hex h", "tet e", "hexes", "b.quads",
              "dist mean", "dist max", "vol.err", "proj.err", "sag/h", "SJ0", "SJ");
  for (const std::string &shape : shapes) {
    const hbtest::PipelineRun run = hbtest::run_pipeline(hbtest::mesh_shape(shape, h));
    if (run.status != Status::Ok) {
      std::printf("%-12s status %d: %s\n", shape.c_str(), int(run.status), run.message.c_str());
      continue;
    }
    const TetMesh &mesh = run.mesh;
    const BlockMeshResult &r = run.blocks;
    double tet_edge = 0;
    for (const auto &t : mesh.boundary_tris)
      for (int k = 0; k < 3; ++k) tet_edge += (mesh.points[t[k]] - mesh.points[t[(k + 1) % 3]]).norm();
    tet_edge /= 3.0 * double(mesh.boundary_tris.size());
    // Boundary quads: hex faces used once.
    std::map<std::array<Index, 4>, std::pair<int, std::array<Index, 4>>> faces;
    for (const auto &hx : r.hexes)
      for (int f = 0; f < 6; ++f) {
        auto &e = faces[hbtest::face_key(hx, f)];
        ++e.first;
        for (int k = 0; k < 4; ++k) e.second[size_t(k)] = hx[size_t(hbtest::kHexFaces[f][k])];
      }
    std::vector<char> on_b(r.nodes.size(), 0);
    size_t nquads = 0;
    double sag = 0;
    for (const auto &kv : faces) {
      if (kv.second.first != 1) continue;
      ++nquads;
      const auto &q = kv.second.second;
      Vec3 c = Vec3::Zero();
      for (Index v : q) c += r.nodes[v] / 4.0, on_b[v] = 1;
      // kHexFaces are clockwise seen from outside: this normal points inward.
      const Vec3 inward = (r.nodes[q[2]] - r.nodes[q[0]]).cross(r.nodes[q[3]] - r.nodes[q[1]]).normalized();
      sag -= (closest_on_boundary(mesh, c) - c).dot(inward);
    }
    sag /= double(std::max<size_t>(1, nquads));
    double dmean = 0, dmax = 0;
    size_t nb = 0;
    std::vector<Vec3> projected = r.nodes;
    for (size_t v = 0; v < r.nodes.size(); ++v) {
      if (!on_b[v]) continue;
      projected[v] = closest_on_boundary(mesh, r.nodes[v]);
      const double d = (projected[v] - r.nodes[v]).norm();
      dmean += d, dmax = std::max(dmax, d), ++nb;
    }
    dmean /= double(std::max<size_t>(1, nb));
    double tet_vol = 0, hex_vol = 0, proj_vol = 0;
    for (const auto &t : mesh.tets) {
      const auto &p = mesh.points;
      tet_vol += (p[t[1]] - p[t[0]]).dot((p[t[2]] - p[t[0]]).cross(p[t[3]] - p[t[0]])) / 6.0;
    }
    for (const auto &hx : r.hexes) {
      hex_vol += hbtest::hex_volume(r.nodes, hx);
      proj_vol += hbtest::hex_volume(projected, hx);
    }
    std::printf("%-12s %6.3f %6.3f %7zu %7zu %9.2e %9.2e %+9.2e %+9.2e %+9.2e %6.3f %6.3f\n", shape.c_str(), r.hex_size,
                tet_edge, r.hexes.size(), nquads, dmean / r.hex_size, dmax / r.hex_size, (hex_vol - tet_vol) / tet_vol,
                (proj_vol - tet_vol) / tet_vol, sag / r.hex_size, r.min_scaled_jacobian_unsmoothed,
                r.min_scaled_jacobian);
  }
  return 0;
}
