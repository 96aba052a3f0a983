// Blocks from the singularity graph's cell complex: the complex (graph_cells.h), its block
// structure (graph_cell_structure.h), the shared hex mesher (hexing/mesh_block_structure.h) with
// the boundary nodes on the tet mesh's facets and the curvature bound on the intervals, and the
// check that the meshed cells are the domain (graph_cell_checks.h).
// Throws NotImplemented (with the complex's reason) when the graph does not bound the blocks.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                 double hex_size, const Progress &progress);

}  // namespace hb
