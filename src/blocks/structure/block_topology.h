// The block structure as a cell complex, derived from the hexes alone, whatever method built
// them: each block's structured grid (recovered by walking its hexes from a corner), its 6
// faces and 12 edges, the faces and edges merged between blocks, and the check that the
// blocks form a valid structure (every block a topological cube, every block face either on
// the boundary or the whole face of exactly one other block: no T-junction).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

struct BlockMeshResult;

struct BlockTopology {
  // Block faces: 4 corner node ids in cyclic order, counter-clockwise seen from outside
  // blocks[0]; the two blocks they bound (the smaller id first), blocks[1] = -1 for a
  // boundary face.
  std::vector<std::array<Index, 4>> face_corners;
  std::vector<std::array<int32_t, 2>> face_blocks;
  // Block edges: the 2 end corners and the hex nodes along the edge, ends included, the
  // chain of edge e at edge_nodes[edge_offsets[e] .. edge_offsets[e+1]-1], from corners[0] to
  // corners[1]. Two edges may join the same two corners (around a ring): they differ by chain.
  std::vector<std::array<Index, 2>> edge_corners;
  std::vector<int64_t> edge_offsets{0};
  std::vector<Index> edge_nodes;
  std::vector<Index> vertices;  // the distinct block corners, ascending
  int num_inner_faces() const;
};

// Face 2d+s of a block, in messages, is the side s (0 low, 1 high) of the block grid's axis d
// (the grid's axes leave corner 0 towards corners 1, 3, 4).
// Derives the topology of r's blocks (r.hexes, r.hex_block, r.block_corners, r.num_blocks).
// Throws Status::Blocks, naming the block, when a block's hexes form no ni x nj x nk grid
// with its 8 corners, when a block is no topological cube (two of its grid nodes coincide),
// or when a block face meets several blocks, or a block and the boundary, or only part of a
// face of the other block (a T-junction). Deterministic: faces and edges are numbered in
// order of first appearance over the blocks in id order.
BlockTopology block_topology(const BlockMeshResult &r);

}  // namespace hb
