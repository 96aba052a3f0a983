// The volumes of a multi-volume mesh in its hex mesh: each hex gets the volume of the tet its
// block covers, and the nodes on the interfaces (hex faces between two volumes) are pinned, so
// that the smoothing and the shape passes, which move every other node, keep them where the
// layout put them (on the smooth surface through the tets' interface) and the two sides sharing
// them.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// Sets out.hex_volume and out.node_pinned from mesh.tet_volume and s.block_tet; leaves both
// empty on a mesh of one volume (mesh_blocks then gives every hex its tag). Throws Internal when
// a block does not say which tet it covers.
void assign_hex_volumes(const TetMesh &mesh, const BlockStructure &s, BlockMeshResult &out);

}  // namespace hb
