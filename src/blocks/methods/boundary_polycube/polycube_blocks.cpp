#include "blocks/methods/boundary_polycube/polycube_blocks.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "blocks/hexing/block_grid.h"
#include "blocks/hexing/boundary_padding.h"
#include "blocks/hexing/hex_grid.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/param_locator.h"
#include "blocks/methods/boundary_polycube/polycube_charts.h"
#include "blocks/methods/boundary_polycube/polycube_refine.h"
#include "blocks/hexing/sweep_projector.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

void mesh_polycube_map(const TetMesh &mesh, const PolycubeMap &map, double padding, const BoundaryPull &pull,
                       const Progress &progress, BlockMeshResult &out) {
  progress.report(0.5, "block structure");
  const ParamLocator locator(mesh, map.uvw);
  double param_volume = 0;
  for (const auto &t : mesh.tets) {
    Mat3 j;
    for (int c = 0; c < 3; ++c) j.col(c) = map.uvw[t[c + 1]] - map.uvw[t[0]];
    param_volume += j.determinant() / 6.0;
  }
  const BlockGrid grid = build_block_grid(map.planes, locator, param_volume);

  progress.report(0.6, "hex mesh");
  build_hex_grid(grid, out.hex_size, out);
  out.nodes.resize(out.node_param.size());
  for (size_t v = 0; v < out.nodes.size(); ++v) {
    const ParamLocation loc = locator.locate(out.node_param[v]);
    // Grid nodes lie in the closed parameter domain; beyond round-off is a bug.
    if (loc.tet < 0 || loc.min_bary < -1e-6)
      fail(Status::Internal, "mesh_blocks: a hex node falls outside the parameter domain");
    out.nodes[v] = locator.to_physical(loc);
    if (v % 4096 == 0) progress.report(0.6 + 0.2 * double(v) / double(out.nodes.size()), "hex mesh");
  }

  progress.report(0.8, "hex smoothing");
  const int iterations = pull ? 20 : 10;
  if (!(padding > 0)) {
    smooth_and_measure(out, iterations, "hex mesh", pull);
  } else {
    // Padding helps where block edges cross smooth surfaces and hurts where a thin feature
    // leaves it no room: both meshes are smoothed, the one with the better worst hex is kept.
    BlockMeshResult padded = out;
    pad_boundary(padded, padding);
    bool padded_ok = true;
    try {
      smooth_and_measure(padded, iterations, "padded hex mesh", pull);
    } catch (const Error &e) {
      if (e.status() != Status::Blocks) throw;
      padded_ok = false;
    }
    try {
      smooth_and_measure(out, iterations, "hex mesh", pull);
    } catch (const Error &e) {
      if (e.status() != Status::Blocks || !padded_ok) throw;
      out = std::move(padded);
      padded_ok = false;
    }
    if (padded_ok && padded.min_scaled_jacobian > out.min_scaled_jacobian) out = std::move(padded);
  }
  progress.report(1.0, "hex mesh");
}

namespace {

// The inner edges of tets whose two ends are boundary nodes, sorted, once each.
std::vector<std::array<Index, 2>> edges_between_boundary_nodes(const TetMesh &mesh, const std::vector<Index> &tets) {
  std::vector<char> on_boundary(mesh.points.size(), 0);
  for (const auto &t : mesh.boundary_tris)
    for (Index v : t) on_boundary[size_t(v)] = 1;
  std::vector<std::array<Index, 2>> edges;
  for (Index t : tets) {
    const auto &tet = mesh.tets[size_t(t)];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Index a = std::min(tet[size_t(i)], tet[size_t(j)]), b = std::max(tet[size_t(i)], tet[size_t(j)]);
        if (!on_boundary[size_t(a)] || !on_boundary[size_t(b)]) continue;
        const auto it = std::lower_bound(mesh.edges.begin(), mesh.edges.end(), std::array<Index, 2>{{a, b}});
        if (it != mesh.edges.end() && *it == std::array<Index, 2>{{a, b}} &&
            mesh.edge_boundary_tris[size_t(it - mesh.edges.begin())][0] < 0)
          edges.push_back({{a, b}});
      }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The fallback with one labelling: charts -> refinement -> map -> hexes. The map is the plain
// least squares, untangled where it folds. Where that fails, two repairs, each meshed, and the
// mesh with the better worst hex kept: 3 rounds as rigid as possible (which spread a large
// bending but move the planes) and the plain map untangled by the foldover-free map
// (foldover_free_map.h, which keeps every plane); neither is better on every shape.
void mesh_with_labelling(const TetMesh &mesh, const FrameField &field, ChartLabelling how, const Progress &progress,
                         BlockMeshResult &out) {
  progress.report(0.0, "polycube labelling");
  const PolycubeCharts charts = label_polycube_charts(mesh, field, out.hex_size, how);
  progress.report(0.1, "polycube parametrization");
  // The map and the hexes are made on the refined mesh (polycube_refine.h); the tets each block
  // covers (tet_blocks) are still found on the caller's mesh.
  PolycubeRefinement split = refine_for_polycube(mesh, charts.tri_chart, charts.chart_axis);
  // The boundary quads come from a least-squares map, uneven where charts meet on a smooth
  // surface: the Surface nodes slide on the boundary while the smoothing evens them. The
  // block edges on smooth parts of the boundary may need the padding layer
  // (boundary_padding.h), half a hex thick: the hexes it squeezes and the new ones start at
  // half the size.
  std::vector<Index> all_tris(mesh.boundary_tris.size());
  for (size_t b = 0; b < all_tris.size(); ++b) all_tris[b] = Index(b);
  const SideProjector surface(mesh, all_tris);
  const BlockMeshResult empty = out;
  std::string folds;
  bool found = false;
  // Where even the foldover-free map leaves folds, their tets' nodes are pinned by the charts'
  // planes: the inner edges of those tets between boundary nodes are split (a free midpoint
  // each) and the foldover-free map tried again, twice at most.
  for (int pass = 0; pass < 3 && !found; ++pass) {
    const std::vector<Mat3> frames(size_t(split.mesh.num_nodes()), charts.frame);
    std::vector<Index> folded;
    for (int attempt = pass == 0 ? 0 : 2; attempt < 3; ++attempt) {
      PolycubeRelaxation relax;
      relax.untangle = true;
      relax.rigid_iterations = attempt == 1 ? 3 : 0;
      relax.foldover_free = attempt == 2;
      relax.folded_tets = attempt == 2 ? &folded : nullptr;
      static const char *const kAttempt[3] = {"", "; as rigid as possible: ", "; foldover-free: "};
      try {
        const PolycubeMap map =
            compute_polycube_map(split.mesh, frames, split.tri_chart, charts.chart_axis, out.hex_size / 3.0, relax);
        BlockMeshResult hexes = empty;
        mesh_polycube_map(split.mesh, map, 0.5 * out.hex_size,
                          [&](size_t, Vec3 &p) {
                            p = surface.onto_surface(p);
                            return true;
                          },
                          progress, hexes);
        if (!found || hexes.min_scaled_jacobian > out.min_scaled_jacobian) out = std::move(hexes);
        found = true;
        if (attempt == 0) return;
      } catch (const Error &e) {
        if (e.status() != Status::NotImplemented && e.status() != Status::Blocks) throw;
        folds += (pass > 0 ? "; after splitting edges, foldover-free: " : kAttempt[attempt]) + std::string(e.what());
      }
    }
    if (found) break;
    const std::vector<std::array<Index, 2>> edges = edges_between_boundary_nodes(split.mesh, folded);
    if (edges.empty()) break;
    split = refine_for_polycube(split.mesh, split.tri_chart, charts.chart_axis, edges);
  }
  if (!found) fail(Status::NotImplemented, std::to_string(charts.chart_axis.size()) + " charts: " + folds);
}

}  // namespace

BlockMeshResult mesh_polycube_fallback(const TetMesh &mesh, const FrameField &field, const Params & /*params*/,
                                       double hex_size, const Progress &progress) {
  if (mesh.num_components != 1)
    fail(Status::NotImplemented, "polycube fallback: the mesh has " + std::to_string(mesh.num_components) +
                                     " connected components");
  BlockMeshResult base;
  base.hex_size = hex_size;
  // The nearest-direction labelling first (where it settles, its charts keep the small
  // features); where it does not, or its map cannot be meshed, the graph cut's (compact charts
  // with borders on the features, repaired until valid).
  std::string why;
  Status last = Status::NotImplemented;
  for (const ChartLabelling how : {ChartLabelling::Nearest, ChartLabelling::GraphCut}) {
    BlockMeshResult out = base;
    try {
      mesh_with_labelling(mesh, field, how, progress, out);
      return out;
    } catch (const Error &e) {
      if (e.status() != Status::NotImplemented && e.status() != Status::Blocks) throw;
      last = e.status();
      why += std::string(why.empty() ? "" : "; ") + (how == ChartLabelling::GraphCut ? "graph cut: " : "nearest: ") + e.what();
    }
  }
  fail(last, "polycube fallback: " + why);
}

}  // namespace hb
