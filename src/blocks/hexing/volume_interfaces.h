// The volumes of a multi-volume mesh in its hex mesh: each hex gets the volume of the tet its
// block covers, and the nodes on the interfaces (hex faces between two volumes) are pinned, so
// that the smoothing and the shape passes, which move every other node, keep the interface
// where the tets' interface is and the two sides sharing its nodes.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// Sets out.hex_volume and out.node_pinned from mesh.tet_volume and s.block_tet; leaves both
// empty on a mesh of one volume. Throws Internal when a block does not say which tet it covers.
void assign_hex_volumes(const TetMesh &mesh, const BlockStructure &s, BlockMeshResult &out);

}  // namespace hb
