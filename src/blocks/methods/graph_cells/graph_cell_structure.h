// Blocks from the singularity graph's cell complex (graph_cells.h), step 2: the complex as the
// BlockStructure the shared hex mesher meshes (hexing/mesh_block_structure.h). Its vertices are
// the block corners (on the boundary: onto the tet mesh's facets or feature edges), its lines
// the block edges with the traced polylines as their paths, its cells the blocks (right-handed),
// and each boundary corner, edge and face knows the surface, curve or corner node it lies on.
#pragma once
#include <string>

#include "blocks/methods/graph_cells/graph_cells.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// hex_size and max_turn (curvature_intervals.h) give the interval counts the narrow corners are
// judged at. Returns "" on success, else why the complex is no block structure (two lines
// between the same two points, two 4-cycles on the same four). num_replaced: traced lines the
// structure does not follow (replaced by their chords at narrow corners).
std::string graph_cell_structure(const TetMesh &mesh, const GraphCellComplex &c, double hex_size, double max_turn,
                                 BlockStructure &out, int &num_replaced);

}  // namespace hb
