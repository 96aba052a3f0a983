// The method table (block_methods.h). The order is the engine's preference: the field's own
// structures first (a polycube of a singularity-free field; sweeps between two caps and around
// a closed ring, whose results the cells must not change; the cells the singularity graph bounds,
// the cubed sphere), then the stepped extrusion, whose layout does not follow the field (after
// every method that does, so that it changes none of their results), then the boundary
// polycube, whose layout follows the boundary only, and last the tet split, which lays out
// every tet mesh: the last two compete (the better of their results is kept).
#include "blocks/block_methods.h"

#include <string>
#include <utility>

#include "blocks/methods/boundary_polycube/polycube_blocks.h"
#include "blocks/methods/graph_cells/graph_cell_mesh.h"
#include "blocks/methods/polycube/consistent_frames.h"
#include "blocks/methods/polycube/polycube_map.h"
#include "blocks/methods/ring/ring_cut.h"
#include "blocks/methods/ring/sweep_ring.h"
#include "blocks/methods/stepped/stepped_blocks.h"
#include "blocks/methods/sweep/sweep_blocks.h"
#include "blocks/methods/tet_split/tet_split_blocks.h"
#include "blocks/structure/feature_fidelity.h"
#include "core/error.h"

namespace hb {

struct SharedAnalysis {
  bool frames_done = false, map_done = false;
  std::optional<Refusal> frames_refused, map_refused;
  std::vector<Mat3> frames;
  PolycubeMap map;
};

MethodContext::MethodContext(const BlockInputs &inputs) : in(inputs), shared_(std::make_unique<SharedAnalysis>()) {}
MethodContext::~MethodContext() = default;

namespace {

// The entry point's refusal (Status::NotImplemented) as a Refusal; every other error goes on.
template <class Run>
BlockLayout refusal_of(BlockMethod method, Run &&run) {
  try {
    return run();
  } catch (const Error &e) {
    if (e.status() != Status::NotImplemented) throw;
    return Refusal{method, e.what()};
  }
}

// The frames of a singularity-free field, made consistent across the mesh (once per dispatch).
const std::optional<Refusal> &consistent_frames_of(const MethodContext &c) {
  SharedAnalysis &s = c.shared();
  if (!s.frames_done) {
    s.frames_done = true;
    c.in.progress.report(0.0, "consistent frames");
    BlockLayout r = refusal_of(BlockMethod::Polycube, [&]() -> BlockLayout {
      s.frames = consistent_frames(c.in.mesh, c.in.field);
      return BlockMeshResult();
    });
    if (auto *no = std::get_if<Refusal>(&r)) s.frames_refused = std::move(*no);
  }
  return s.frames_refused;
}

// A singularity-free field's structures need one connected component and frames that are
// consistent across it; a field with singular lines has its own tests in each method.
std::optional<Refusal> singularity_free_domain(const MethodContext &c, BlockMethod method) {
  if (c.in.graph.num_singular_faces > 0) return std::nullopt;
  if (c.in.mesh.num_components != 1)
    return Refusal{method, "block structures of meshes with " + std::to_string(c.in.mesh.num_components) +
                               " connected components are not implemented yet"};
  if (const auto &no = consistent_frames_of(c)) return Refusal{method, no->reason};
  return std::nullopt;
}

// ---------------------------------------------------------------- polycube

std::optional<Refusal> polycube_fits(const MethodContext &c) {
  if (c.in.graph.num_singular_faces > 0)
    return Refusal{BlockMethod::Polycube, "the field has singular lines, which a polycube map has not"};
  if (auto no = singularity_free_domain(c, BlockMethod::Polycube)) return no;
  SharedAnalysis &s = c.shared();
  if (!s.map_done) {
    s.map_done = true;
    c.in.progress.report(0.1, "polycube parametrization");
    // Planes closer than a third of a hex would give slabs of one squashed hex layer: one plane.
    BlockLayout r = refusal_of(BlockMethod::Polycube, [&]() -> BlockLayout {
      s.map = compute_polycube_map(c.in.mesh, s.frames, c.in.hex_size / 3.0);
      return BlockMeshResult();
    });
    if (auto *no = std::get_if<Refusal>(&r)) s.map_refused = std::move(*no);
  }
  return s.map_refused;
}

BlockLayout polycube_lay_out(const MethodContext &c) {
  BlockMeshResult out;
  out.hex_size = c.in.hex_size;
  mesh_polycube_map(c.in.mesh, c.shared().map, 0.0, nullptr, c.in.progress, out);
  return out;
}

// ---------------------------------------------------------------- sweeps

std::optional<Refusal> sweep_fits(const MethodContext &c) { return singularity_free_domain(c, BlockMethod::Sweep); }

BlockLayout sweep_lay_out(const MethodContext &c) {
  return refusal_of(BlockMethod::Sweep,
                    [&] { return mesh_swept_blocks(c.in.mesh, c.in.graph, c.in.params, c.in.hex_size, c.in.progress); });
}

std::optional<Refusal> ring_fits(const MethodContext &c) {
  if (auto no = singularity_free_domain(c, BlockMethod::Ring)) return no;
  if (!is_ring(c.in.mesh))
    return Refusal{BlockMethod::Ring, "not a closed ring: a boundary piece is no closed surface of genus 1"};
  return std::nullopt;
}

BlockLayout ring_lay_out(const MethodContext &c) {
  return refusal_of(BlockMethod::Ring, [&] {
    return mesh_ring_blocks(c.in.mesh, c.in.field, c.in.graph, c.in.params, c.in.hex_size, c.in.progress);
  });
}

// ---------------------------------------------------------------- graph cells

std::optional<Refusal> graph_cells_fit(const MethodContext &c) {
  if (c.in.graph.num_singular_faces == 0)
    return Refusal{BlockMethod::GraphCells, "the field has no singular line to bound cells"};
  return std::nullopt;
}

BlockLayout graph_cells_lay_out(const MethodContext &c) {
  return refusal_of(BlockMethod::GraphCells,
                    [&] { return mesh_graph_cells(c.in.mesh, c.in.graph, c.in.params, c.in.hex_size, c.in.progress); });
}

// ---------------------------------------------------------------- stepped extrusion

std::optional<Refusal> stepped_fits(const MethodContext &c) {
  return singularity_free_domain(c, BlockMethod::Stepped);
}

BlockLayout stepped_lay_out(const MethodContext &c) {
  return refusal_of(BlockMethod::Stepped, [&] { return mesh_stepped_blocks(c.in.mesh, c.in.params, c.in.hex_size, c.in.progress); });
}

// ---------------------------------------------------------------- boundary polycube

std::optional<Refusal> boundary_polycube_fits(const MethodContext &) { return std::nullopt; }

BlockLayout boundary_polycube_lay_out(const MethodContext &c) {
  return refusal_of(BlockMethod::BoundaryPolycube,
                    [&] { return mesh_polycube_fallback(c.in.mesh, c.in.field, c.in.params, c.in.hex_size, c.in.progress); });
}

// ---------------------------------------------------------------- tet split

std::optional<Refusal> tet_split_fits(const MethodContext &) { return std::nullopt; }

BlockLayout tet_split_lay_out(const MethodContext &c) {
  return mesh_tet_split_blocks(c.in.mesh, c.in.hex_size, c.in.progress);
}

}  // namespace

const std::vector<BlockMethodRow> &block_method_rows() {
  static const std::vector<BlockMethodRow> rows = {
      {BlockMethod::Polycube, "polycube", polycube_fits, polycube_lay_out, false},
      {BlockMethod::Sweep, "sweep", sweep_fits, sweep_lay_out, false},
      {BlockMethod::Ring, "ring", ring_fits, ring_lay_out, false},
      {BlockMethod::GraphCells, "graph cells", graph_cells_fit, graph_cells_lay_out, false},
      {BlockMethod::Stepped, "stepped extrusion", stepped_fits, stepped_lay_out, false},
      {BlockMethod::BoundaryPolycube, "boundary polycube", boundary_polycube_fits, boundary_polycube_lay_out, true},
      {BlockMethod::TetSplit, "tet split", tet_split_fits, tet_split_lay_out, true, true},
  };
  return rows;
}

const BlockMethodRow *find_block_method(BlockMethod id) {
  for (const BlockMethodRow &row : block_method_rows())
    if (row.id == id) return &row;
  return nullptr;
}

bool better_blocks(const TetMesh &mesh, RankedBlocks &ra, RankedBlocks &rb) {
  for (RankedBlocks *r : {&ra, &rb})
    if (!r->keeps_features) r->keeps_features = feature_fidelity(mesh, r->blocks).all_kept();
  if (*ra.keeps_features != *rb.keeps_features) return *ra.keeps_features;
  const BlockMeshResult &a = ra.blocks, &b = rb.blocks;
  const double round_off = 1e-9;
  if (a.min_scaled_jacobian > b.min_scaled_jacobian + round_off) return true;
  if (b.min_scaled_jacobian > a.min_scaled_jacobian + round_off) return false;
  return a.num_blocks < b.num_blocks;
}

}  // namespace hb
