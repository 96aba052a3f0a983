// hb_mesh_blocks, singularity-free slice: consistent frames -> polycube map -> block grid ->
// structured hexes mapped back -> smoothing.
#include "blocks/block_mesh.h"

#include <functional>
#include <string>
#include <vector>

#include "blocks/structure/blocks_error.h"
#include "blocks/methods/polycube/consistent_frames.h"
#include "blocks/methods/graph_cells/graph_cell_mesh.h"
#include "blocks/methods/boundary_polycube/polycube_blocks.h"
#include "blocks/methods/polycube/polycube_map.h"
#include "blocks/methods/ring/ring_cut.h"
#include "blocks/methods/stepped/stepped_blocks.h"
#include "blocks/methods/tet_split/tet_split_blocks.h"
#include "blocks/methods/sweep/sweep_blocks.h"
#include "blocks/methods/ring/sweep_ring.h"
#include "blocks/structure/tet_blocks.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

using Method = std::function<BlockMeshResult()>;

// A method whose result says which method it was.
Method named(BlockMethod which, std::function<BlockMeshResult()> run) {
  return [which, run = std::move(run)] {
    BlockMeshResult r = run();
    r.method = which;
    return r;
  };
}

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
  return {named(BlockMethod::Sweep, [&] { return mesh_swept_blocks(mesh, graph, params, progress); }),
          named(BlockMethod::Ring, [&] {
            if (!is_ring(mesh)) fail(Status::NotImplemented, "");
            return mesh_ring_blocks(mesh, field, graph, params, progress);
          })};
}

BlockMeshResult build_field_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                             const Params &params, const Progress &progress) {
  // Singular lines: sweeps first (between two caps, around a closed ring), whose results the
  // cells must not change; then the blocks the graph's cell complex bounds (the cubed sphere);
  // last, stepped extrusions, whose layout does not follow the field (tried after every
  // method that does, so that it changes none of their results).
  if (graph.num_singular_faces > 0) {
    std::vector<Method> methods = sweep_methods(mesh, field, graph, params, progress);
    methods.push_back(named(BlockMethod::GraphCells, [&] { return mesh_graph_cells(mesh, graph, params, progress); }));
    methods.push_back(named(BlockMethod::Stepped, [&] { return mesh_stepped_blocks(mesh, params, progress); }));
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
      methods.push_back(named(BlockMethod::Stepped, [&] { return mesh_stepped_blocks(mesh, params, progress); }));
      return first_implemented(methods);
    } catch (const Error &sweep) {
      if (sweep.status() != Status::NotImplemented) throw;
      fail(Status::NotImplemented, std::string(e.what()) + "; as a sweep: " + sweep.what());
    }
  }

  mesh_polycube_map(mesh, map, 0.0, nullptr, progress, out);
  out.method = BlockMethod::Polycube;
  return out;
}

// The field's own methods first; when they all refuse, the boundary polycube, whose layout
// follows the boundary only, and the tet split, which never refuses: the polycube's mesh is
// kept when its worst hex is at least as good as the split's.
BlockMeshResult build_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                             const Params &params, const Progress &progress) {
  try {
    return build_field_blocks(mesh, field, graph, params, progress);
  } catch (const Error &e) {
    if (e.status() != Status::NotImplemented) throw;
  }
  BlockMeshResult split = mesh_tet_split_blocks(mesh, params, progress);
  try {
    BlockMeshResult polycube = mesh_polycube_fallback(mesh, field, params, progress);
    polycube.method = BlockMethod::BoundaryPolycube;
    if (polycube.min_scaled_jacobian >= split.min_scaled_jacobian) return polycube;
  } catch (const Error &fallback) {
    if (fallback.status() != Status::NotImplemented && fallback.status() != Status::Blocks) throw;
  }
  return split;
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
