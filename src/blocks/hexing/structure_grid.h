// The conforming hex grid of a block structure: one node per block corner, count-1 nodes
// inside every block edge, a grid inside every block face and block, shared by id between the
// blocks that meet there, and each block's (n0+1) x (n1+1) x (n2+1) structured hexes.
//
// Positions: edges straight between their corners (uniform), faces by Coons patches of their
// edges, block interiors by the transfinite interpolation of their faces, edges and corners
// (Gordon & Hall 1973): P = sum of the face blends - sum of the edge blends + sum of the
// corner blends, which reproduces every boundary node of the block.
#pragma once
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/structure_intervals.h"

namespace hb {

// Fills out.nodes, out.node_class, out.hexes (Gmsh order), out.hex_block, out.block_corners,
// out.num_blocks, out.num_inner_block_faces, out.num_boundary_block_faces; node_entity gets,
// per node, the entity it lies on (Inner inside the volume).
void build_structure_grid(const BlockStructure &s, const StructureEdges &edges, BlockMeshResult &out,
                          std::vector<EntityRef> &node_entity);

}  // namespace hb
