// Blocks from the singularity graph's cell complex (graph_cells.h), step 2: the hex mesh. One
// interval count per class of opposite block edges (union-find over every face), edge nodes by
// arc length along the graph's polylines, face grids by transfinite (Coons) interpolation of
// their 4 edges (boundary faces pulled onto the boundary surface), block interiors by Coons
// volume interpolation of their 6 faces; shared corners, edges and faces use the same nodes.
// Throws NotImplemented (with the complex's reason) when the graph does not bound the blocks.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// hex_size: the resolved hex edge length (> 0), the dispatcher's.
BlockMeshResult mesh_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                 double hex_size, const Progress &progress);

}  // namespace hb
