// hb_mesh_blocks, singularity-free slice: consistent frames -> polycube map -> block grid ->
// structured hexes mapped back -> smoothing.
#include "blocks/block_mesh.h"

#include <string>

#include "blocks/block_grid.h"
#include "blocks/consistent_frames.h"
#include "blocks/hex_grid.h"
#include "blocks/hex_quality.h"
#include "blocks/param_locator.h"
#include "blocks/polycube_map.h"
#include "blocks/ring_cut.h"
#include "blocks/sweep_blocks.h"
#include "blocks/sweep_ring.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

// A sweep between two caps, else, for a solid torus, a closed ring sweep; NotImplemented with
// both reasons when neither applies.
BlockMeshResult sweep_or_ring(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                              const Params &params, const Progress &progress) {
  try {
    return mesh_swept_blocks(mesh, graph, params, progress);
  } catch (const Error &sweep) {
    if (sweep.status() != Status::NotImplemented || !is_ring(mesh)) throw;
    try {
      return mesh_ring_blocks(mesh, field, graph, params, progress);
    } catch (const Error &ring) {
      if (ring.status() != Status::NotImplemented) throw;
      fail(Status::NotImplemented, std::string(sweep.what()) + "; " + ring.what());
    }
  }
}

}  // namespace

BlockMeshResult mesh_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                            const Params &params, const Progress &progress) {
  // Singular lines: only sweeps so far (between two caps, or around a closed ring); they throw
  // NotImplemented, with the reason, for everything else.
  if (graph.num_singular_faces > 0) return sweep_or_ring(mesh, field, graph, params, progress);
  if (mesh.num_components != 1)
    fail(Status::NotImplemented, "block structures of meshes with " + std::to_string(mesh.num_components) +
                                     " connected components are not implemented yet");
  BlockMeshResult out;
  out.hex_size = effective_hex_size(mesh, params);
  if (!(out.hex_size > 0)) fail(Status::InvalidArgument, "mesh_blocks: the hex size must be positive");

  progress.report(0.0, "consistent frames");
  const std::vector<Mat3> frames = consistent_frames(mesh, field);
  progress.report(0.1, "polycube parametrization");
  // Planes closer than a third of a hex would give slabs of one squashed hex layer: one plane.
  // A singularity-free field that is no polycube (its frames turn around a hole: a pipe, a
  // bend) may still be a sweep of a ring; the polycube's reason is kept when that fails too.
  PolycubeMap map;
  try {
    map = compute_polycube_map(mesh, frames, out.hex_size / 3.0);
  } catch (const Error &e) {
    if (e.status() != Status::NotImplemented) throw;
    try {
      return sweep_or_ring(mesh, field, graph, params, progress);
    } catch (const Error &sweep) {
      if (sweep.status() != Status::NotImplemented) throw;
      fail(Status::NotImplemented, std::string(e.what()) + "; as a sweep: " + sweep.what());
    }
  }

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
  double unused_mean = 0;
  hex_quality(out, out.min_scaled_jacobian_unsmoothed, unused_mean);
  smooth_hex_mesh(out, 10);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  if (!(out.min_scaled_jacobian > 0))
    fail(Status::Blocks, "mesh_blocks: the hex mesh has inverted hexes (minimum scaled Jacobian " +
                             std::to_string(out.min_scaled_jacobian) + ")");
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace hb
