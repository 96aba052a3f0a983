#include "blocks/methods/tet_split/tet_split_blocks.h"

#include <string>

#include "blocks/hexing/hex_quality.h"
#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/methods/tet_split/tet_split_structure.h"
#include "blocks/structure/hex_topology.h"
#include "core/error.h"

namespace hb {

namespace {

// Rounds of local fallback before the whole boundary goes onto the facets: each takes the
// points around the folded blocks off the smooth surface.
constexpr int kLocalRounds = 3;

// The mesh nodes of the tets whose blocks hold an inverted hex, and of every tet sharing a
// node with those: their boundary points go back onto the facets. False when no hex is
// inverted (the mesher failed for another reason).
bool flatten_around_folds(const TetMesh &mesh, const BlockStructure &s, const BlockMeshResult &out,
                          std::vector<char> &lift_at) {
  std::vector<char> folded_node(size_t(mesh.num_nodes()), 0);
  bool any = false;
  for (size_t h = 0; h < out.hexes.size() && h < out.hex_block.size(); ++h) {
    std::array<Vec3, 8> x;
    for (size_t c = 0; c < 8; ++c) x[c] = out.nodes[size_t(out.hexes[h][c])];
    if (hex_scaled_jacobian(x) > 0) continue;
    const Index t = s.block_tet[size_t(out.hex_block[h])];
    for (Index v : mesh.tets[size_t(t)]) folded_node[size_t(v)] = 1;
    any = true;
  }
  if (!any) return false;
  for (const auto &tet : mesh.tets) {
    bool near = false;
    for (Index v : tet) near = near || folded_node[size_t(v)];
    if (near)
      for (Index v : tet) lift_at[size_t(v)] = 0;
  }
  return true;
}

}  // namespace

// The boundary points on the smooth surface first, the grid's boundary nodes too and sliding on
// it. Where that folds a block (a coarse mesh of a strongly curved part), the points of the
// tets around the fold go back onto the facets, where every block is convex, the rest stay
// lifted, and no grid node slides (a lifted grid node between flat points could fold a block
// again); after kLocalRounds such rounds every point goes onto the facets.
BlockMeshResult mesh_tet_split_blocks(const TetMesh &mesh, double hex_size, const Progress &progress) {
  BlockMeshResult out;
  std::vector<char> lift_at(size_t(mesh.num_nodes()), 1);
  for (int round = 0; round <= kLocalRounds; ++round) {
    progress.report(0.0, "tet split block structure");
    const BlockStructure s = tet_split_structure(mesh, lift_at);
    try {
      mesh_block_structure(mesh, s, hex_size, round == 0, progress, out);
      out.method = BlockMethod::TetSplit;
      return out;
    } catch (const Error &e) {
      if (e.status() != Status::Blocks) throw;
      if (!flatten_around_folds(mesh, s, out, lift_at)) break;
      size_t flat = 0;
      for (char l : lift_at) flat += l ? 0 : 1;
      const std::string note = "tet split: blocks folded on the smooth boundary; " + std::to_string(flat) +
                               " nodes' boundary points back on the facets";
      progress.report(0.0, note.c_str());
    }
  }
  progress.report(0.0, "tet split block structure on the facets");
  mesh_block_structure(mesh, tet_split_structure(mesh, false), hex_size, false, progress, out);
  out.method = BlockMethod::TetSplit;
  return out;
}

}  // namespace hb
