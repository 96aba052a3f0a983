// The hex mesher of a block structure: interval counts per class of parallel block edges
// (structure_intervals.h), the conforming grid (structure_grid.h), then the smoothing pass with
// the nodes on a surface sliding on it, and the quality check that refuses inverted hexes.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// More grid nodes than this is no hex size for this machine: refused as out of memory (about
// 100 bytes per node in the result and the passes over it).
inline constexpr double kMaxHexNodes = 5e7;

// Fills out (nodes, classes, hexes, blocks, quality); out.hex_size is the size used. Throws
// Error(OutOfMemory) for a hex size that asks too many nodes, Error(Blocks) when a hex stays
// inverted after untangling.
// slide_on_surfaces puts the grid nodes of boundary block edges and faces on the smooth
// surface and curves through the tet mesh's boundary (hexing/boundary_slides.h) and lets the
// surface nodes move on their surface while the mesh is smoothed (curve and corner nodes stay);
// without it they stay on straight edges and Coons faces where the structure put them.
void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size, bool slide_on_surfaces,
                          const Progress &progress, BlockMeshResult &out);

}  // namespace hb
