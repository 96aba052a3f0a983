// hb_mesh_blocks, singularity-free slice: consistent frames -> polycube map -> block grid ->
// structured hexes mapped back -> smoothing.
#include "blocks/block_mesh.h"

#include <functional>
#include <string>
#include <vector>

#include "blocks/block_grid.h"
#include "blocks/blocks_error.h"
#include "blocks/consistent_frames.h"
#include "blocks/graph_cell_mesh.h"
#include "blocks/hex_grid.h"
#include "blocks/hex_quality.h"
#include "blocks/param_locator.h"
#include "blocks/polycube_map.h"
#include "blocks/ring_cut.h"
#include "blocks/stepped_blocks.h"
#include "blocks/sweep_blocks.h"
#include "blocks/sweep_ring.h"
#include "blocks/tet_blocks.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

using Method = std::function<BlockMeshResult()>;

// Tries the methods in turn: the first one that does not say NotImplemented decides; when
// they all say it, NotImplemented with their reasons (the empty ones left out) joined.
BlockMeshResult first_implemented(const std::vector<Method> &methods) {
  std::string why;
  for (const Method &m : methods) {
    try {
      return m();
    } catch (const Error &e) {
      if (e.status() != Status::NotImplemented) throw;
      if (*e.what()) why += (why.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  fail(Status::NotImplemented, why);
}

// A sweep between two caps, else, for a solid torus, a closed ring sweep.
std::vector<Method> sweep_methods(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                                  const Params &params, const Progress &progress) {
  return {[&] { return mesh_swept_blocks(mesh, graph, params, progress); },
          [&] {
            if (!is_ring(mesh)) fail(Status::NotImplemented, "");
            return mesh_ring_blocks(mesh, field, graph, params, progress);
          }};
}

BlockMeshResult build_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                             const Params &params, const Progress &progress) {
  // Singular lines: sweeps first (between two caps, around a closed ring), whose results the
  // cells must not change; then the blocks the graph's cell complex bounds (the cubed sphere);
  // last, stepped extrusions, whose layout does not follow the field (tried after every
  // method that does, so that it changes none of their results).
  if (graph.num_singular_faces > 0) {
    std::vector<Method> methods = sweep_methods(mesh, field, graph, params, progress);
    methods.push_back([&] { return mesh_graph_cells(mesh, graph, params, progress); });
    methods.push_back([&] { return mesh_stepped_blocks(mesh, params, progress); });
    return first_implemented(methods);
  }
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
      std::vector<Method> methods = sweep_methods(mesh, field, graph, params, progress);
      methods.push_back([&] { return mesh_stepped_blocks(mesh, params, progress); });
      return first_implemented(methods);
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
  smooth_and_measure(out, 10, "hex mesh");
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace

// Every method's result, whichever returned it, is checked here once: its blocks must form a
// valid structure by their hexes alone (block_topology.h), else it is refused with it.
BlockMeshResult mesh_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                            const Params &params, const Progress &progress) {
  BlockMeshResult out = build_blocks(mesh, field, graph, params, progress);
  try {
    out.topology = block_topology(out);
  } catch (const Error &e) {
    if (e.status() != Status::Blocks) throw;
    reject_blocks(e.what(), std::move(out));
  }
  out.tet_block = tet_blocks(mesh, out);
  return out;
}

}  // namespace hb
