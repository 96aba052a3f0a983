#include "blocks/methods/tet_split/tet_split_blocks.h"

#include "blocks/hexing/mesh_block_structure.h"
#include "blocks/methods/tet_split/tet_split_structure.h"
#include "core/error.h"

namespace hb {

// The boundary points on the smooth surface first, the grid's boundary nodes too and sliding on
// it; where that folds a block (a very coarse mesh of a curved part), every point on the
// facets, where every block is convex, and staying there.
BlockMeshResult mesh_tet_split_blocks(const TetMesh &mesh, double hex_size, const Progress &progress) {
  BlockMeshResult out;
  for (const bool lift : {true, false}) {
    progress.report(0.0, "tet split block structure");
    try {
      mesh_block_structure(mesh, tet_split_structure(mesh, lift), hex_size, lift, progress, out);
      break;
    } catch (const Error &e) {
      if (e.status() != Status::Blocks || !lift) throw;
    }
  }
  out.method = BlockMethod::TetSplit;
  return out;
}

}  // namespace hb
