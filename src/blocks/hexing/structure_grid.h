// The conforming hex grid of a block structure: one node per block corner, count-1 nodes
// inside every block edge, a grid inside every block face and block, shared by id between the
// blocks that meet there, and each block's (n0+1) x (n1+1) x (n2+1) structured hexes.
//
// Positions: edges by arc length along their paths (BlockStructure::edge_paths; uniform on the
// segment between their corners when they have none), faces by Coons patches of their
// edges, block interiors by the transfinite interpolation of their faces, edges and corners
// (Gordon & Hall 1973): P = sum of the face blends - sum of the edge blends + sum of the
// corner blends, which reproduces every boundary node of the block. A structure with a
// placement map (BlockStructure::placement) has every node but its corners where the map puts
// it, its boundary edge and face nodes then onto the boundary.
#pragma once
#include <functional>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/structure_intervals.h"

namespace hb {

// Moves a grid node on a boundary block edge or face (not a corner) from its straight or Coons
// place onto the surface or curve it lies on.
using BoundaryPlacer = std::function<void(size_t node, Vec3 &x)>;

// Fills out.nodes, out.node_class, out.hexes (Gmsh order), out.hex_block, out.block_corners,
// out.num_blocks, out.num_inner_block_faces, out.num_boundary_block_faces; node_entity gets,
// per node, the entity it lies on (Inner inside the volume).
// With onto_boundary, the boundary edge nodes go onto the boundary before the faces are
// interpolated from them, and the boundary face nodes before the blocks are.
void build_structure_grid(const BlockStructure &s, const StructureEdges &edges, BlockMeshResult &out,
                          std::vector<EntityRef> &node_entity, const BoundaryPlacer &onto_boundary = nullptr);

}  // namespace hb
