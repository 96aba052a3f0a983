// hb_mesh_blocks: the hex size resolved once, the method table (block_methods.h) walked in
// priority order (or the one method the parameters force), the result's structure checked.
#include "blocks/block_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "blocks/block_methods.h"
#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/structure/blocks_error.h"
#include "blocks/structure/tet_blocks.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {

// One row: its fit, then its layout; the result says which method made it.
BlockLayout run_row(const BlockMethodRow &row, const MethodContext &context) {
  const TetMesh &mesh = context.in.mesh;
  if (mesh.num_volumes > 1 && !row.keeps_volumes)
    return Refusal{row.id, std::string("its blocks could cross the interfaces between the mesh's ") +
                               std::to_string(mesh.num_volumes) + " volumes (only the tet split keeps each block in one volume)"};
  if (std::optional<Refusal> no = row.fits(context)) return std::move(*no);
  BlockLayout laid = row.lay_out(context);
  if (auto *blocks = std::get_if<BlockMeshResult>(&laid)) blocks->method = row.id;
  return laid;
}

// The reasons of every refusal, the empty and repeated ones left out, joined by "; ".
std::string joined_reasons(const std::vector<Refusal> &refusals) {
  std::vector<std::string> seen;
  std::string why;
  for (const Refusal &r : refusals) {
    if (r.reason.empty() || std::find(seen.begin(), seen.end(), r.reason) != seen.end()) continue;
    seen.push_back(r.reason);
    why += (why.empty() ? "" : "; ") + r.reason;
  }
  return why;
}

// The forced method alone: its refusal is the stage's NotImplemented, with its reason.
BlockMeshResult run_forced(BlockMethod id, const MethodContext &context) {
  const BlockMethodRow *row = find_block_method(id);
  if (!row) fail(Status::InvalidArgument, "block_method " + std::to_string(int(id)) + " is no block method");
  BlockLayout laid = run_row(*row, context);
  if (auto *no = std::get_if<Refusal>(&laid))
    fail(Status::NotImplemented, std::string("block method '") + row->name + "' (forced by block_method) does not fit" +
                                     (no->reason.empty() ? std::string() : ": " + no->reason));
  return std::get<BlockMeshResult>(std::move(laid));
}

// The rows in order: the first result wins, except against a later row that competes with the
// competing row that made it, whose result is kept when it is better. A row whose hexes stay
// inverted, or that fails with an internal error, counts as refused. All refused: NotImplemented with their reasons.
BlockMeshResult run_table(const MethodContext &context) {
  std::optional<RankedBlocks> best;
  bool best_competes = false;
  std::vector<Refusal> refusals;
  for (const BlockMethodRow &row : block_method_rows()) {
    if (best && !(row.competes && best_competes)) continue;
    BlockLayout laid;
    try {
      laid = run_row(row, context);
    } catch (const Error &e) {
      // A method whose hexes stay inverted, or that fails on its own (an internal error of one
      // layout), leaves the domain to the next rows: the last of them meshes every tet mesh.
      if (e.status() != Status::Blocks && e.status() != Status::Internal) throw;
      laid = Refusal{row.id, e.what()};
    }
    if (auto *no = std::get_if<Refusal>(&laid)) {
      refusals.push_back(std::move(*no));
      continue;
    }
    RankedBlocks ranked{std::move(std::get<BlockMeshResult>(laid)), std::nullopt};
    if (!best || better_blocks(context.in.mesh, ranked, *best)) best = std::move(ranked), best_competes = row.competes;
  }
  if (!best) fail(Status::NotImplemented, joined_reasons(refusals));
  return std::move(best->blocks);
}

// The part's volume over the hex size cubed is fewer hexes than any method makes: when even that
// is beyond the mesher's limit, no method is tried (a sweep's caps would be laid out first, with
// a million nodes a side, before its hex grid is counted and refused).
void refuse_beyond_node_limit(const TetMesh &mesh, double hex_size) {
  double volume = 0;
  for (const auto &t : mesh.tets) {
    const Vec3 &a = mesh.points[size_t(t[0])];
    volume += std::abs((mesh.points[size_t(t[1])] - a).dot((mesh.points[size_t(t[2])] - a).cross(mesh.points[size_t(t[3])] - a))) / 6.0;
  }
  // In powers of ten: the count itself overflows a double for a subnormal hex size.
  const double log10_hexes = std::log10(volume) - 3.0 * std::log10(hex_size);
  if (!(log10_hexes > std::log10(kMaxHexNodes))) return;
  char text[240];  // worded as every counted refusal (core/checked_size.h): "... would need N ..."
  std::snprintf(text, sizeof text,
                "the hex grid's nodes would need at least 1e+%.0f entries (the part's volume at hex size %.6g), more than "
                "the limit of %.3g: the hex size is too small",
                std::floor(log10_hexes), hex_size, kMaxHexNodes);
  fail(Status::OutOfMemory, text);
}

}  // namespace

// Every method's result, whichever returned it, is checked here once: its blocks must form a
// valid structure by their hexes alone (block_topology.h), else it is refused with it.
BlockMeshResult mesh_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                            const Params &params, const Progress &progress) {
  const double hex_size = effective_hex_size(mesh, params);
  if (!(hex_size > 0)) fail(Status::InvalidArgument, "mesh_blocks: the hex size must be positive");
  refuse_beyond_node_limit(mesh, hex_size);
  const BlockInputs inputs{mesh, field, graph, params, progress, hex_size};
  const MethodContext context(inputs);
  BlockMeshResult out = params.block_method != 0 ? run_forced(BlockMethod(params.block_method), context)
                                                 : run_table(context);
  try {
    out.topology = block_topology(out);
  } catch (const Error &e) {
    if (e.status() != Status::Blocks) throw;
    reject_blocks(e.what(), std::move(out));
  }
  out.tet_block = tet_blocks(mesh, out);
  // One volume: every hex has its tag, whichever method made it (several volumes: the tet
  // split's mesher gave each hex its own, hexing/volume_interfaces.h).
  if (out.hex_volume.empty() && !mesh.tet_volume.empty()) out.hex_volume.assign(out.hexes.size(), mesh.tet_volume.front());
  return out;
}

}  // namespace hb
