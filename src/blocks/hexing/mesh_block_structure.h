// The hex mesher of a block structure: interval counts per class of parallel block edges
// (structure_intervals.h), the conforming grid (structure_grid.h), then the smoothing pass with
// the nodes on a surface sliding on it, and the quality check that refuses inverted hexes.
#pragma once
#include "blocks/block_mesh.h"
#include "blocks/hexing/boundary_slides.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// More grid nodes than this is no hex size for this machine: refused as out of memory (about
// 100 bytes per node in the result and the passes over it).
inline constexpr double kMaxHexNodes = 5e7;

// How the mesher treats a structure's boundary.
struct StructureMeshing {
  // Where the grid nodes of boundary block edges and faces go (boundary_slides.h), and where
  // the surface nodes slide while the mesh is smoothed (curve and corner nodes stay): Stay
  // leaves them on the edge paths and Coons faces where the structure put them, and none slides.
  BoundaryOnto boundary = BoundaryOnto::Stay;
  // The turn one interval of a boundary edge, or of a boundary face's middle line, may take
  // (radians, curvature_intervals.h); 0: the hex size alone sets the counts.
  double max_turn = 0.0;
};

// Fills out (nodes, classes, hexes, blocks, quality); out.hex_size is the size used. Throws
// Error(OutOfMemory) for a hex size that asks too many nodes, Error(Blocks) when a hex stays
// inverted after untangling.
void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size, const StructureMeshing &how,
                          const Progress &progress, BlockMeshResult &out);

// The tet split's call: its boundary nodes onto the smooth surface, or left on the facets where
// its structure puts them; no curvature bound.
inline void mesh_block_structure(const TetMesh &mesh, const BlockStructure &s, double hex_size,
                                 bool slide_on_surfaces, const Progress &progress, BlockMeshResult &out) {
  mesh_block_structure(mesh, s, hex_size, StructureMeshing{slide_on_surfaces ? BoundaryOnto::Smooth : BoundaryOnto::Stay, 0.0},
                       progress, out);
}

}  // namespace hb
