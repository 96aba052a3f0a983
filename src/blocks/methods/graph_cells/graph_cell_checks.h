// Blocks from the singularity graph's cell complex, step 3: whether the meshed cells are the
// domain. The complex is combinatorial: a 4-cycle around no disc of its own (a belt of the
// surface) or a cell the graph missed or counted twice gives valid hexes of the wrong domain.
// Both checks throw NotImplemented with what they measured.
#pragma once
#include <string>

#include "blocks/block_mesh.h"

namespace hb {

// The boundary quads of the hexes must cover the tet mesh's boundary once (area within 5%) and
// the hexes fill its volume (within 5%, the faceting of curved boundaries added back).
void check_cells_are_domain(const TetMesh &mesh, const BlockMeshResult &out);

// The message prefix of the method's refusals.
[[noreturn]] void graph_cells_not_implemented(const std::string &why);

}  // namespace hb
