// Which block covers each tet of the input mesh: the link back from the block structure to
// the tets (to carry tet data onto blocks, or to show which part of the domain a block is).
#pragma once
#include <cstdint>
#include <vector>

#include "blocks/block_mesh.h"
#include "mesh/tet_mesh.h"

namespace hb {

// Per tet, the block id of the hex that holds the tet's centroid; when no hex holds it (the
// hex mesh only approximates a curved boundary), of the hex it lies least far outside of
// (largest minimum barycentric coordinate over the hex's 6 tets) among those whose
// circumradius about their centroid reaches it, else of the hex with the nearest centroid.
// Ties go to the smaller hex index: deterministic. Empty when there is no hex.
std::vector<int32_t> tet_blocks(const TetMesh &mesh, const BlockMeshResult &r);

}  // namespace hb
