// The block structure a layout method hands to the hex mesher (hexing/mesh_block_structure.h):
// block corners in space, each block as 8 corner ids, and where the structure touches the
// boundary, which CAD entity it lies on, and where a block edge is no straight segment, its path
// in space. The mesher derives the block edges and faces from the blocks, gives every class of
// parallel block edges one interval count, meshes edges, faces and block interiors, and keeps
// each boundary node on the entity its edge or face lies on.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>


#include "mesh/tet_mesh.h"

namespace hb {

// Where a corner, a block edge or a block face lies: inside the volume, or on one of the tet
// mesh's surfaces (id: TetMesh surface id), feature curves (curve id) or corner nodes (node id).
struct EntityRef {
  NodeKind kind = NodeKind::Inner;
  Index id = -1;
  bool operator==(const EntityRef &o) const { return kind == o.kind && id == o.id; }
};

struct BlockStructure {
  std::vector<Vec3> corners;
  std::vector<EntityRef> corner_on;          // per corner
  std::vector<std::array<Index, 8>> blocks;  // corner ids, Gmsh hex order, right-handed
  // Block edges and faces on the boundary, keyed by their sorted corner ids; every other edge
  // and face lies inside the volume.
  std::map<std::array<Index, 2>, EntityRef> boundary_edges;
  std::map<std::array<Index, 4>, EntityRef> boundary_faces;
  // Block edges that are no straight segment (a traced singular line, a piece of a feature
  // curve), keyed by their sorted corner ids: the path from corner key[0] to corner key[1], its
  // ends exactly at those corners. The edge's grid nodes go by arc length along it, its length
  // counts in its interval class; every other edge is the segment between its corners.
  std::map<std::array<Index, 2>, std::vector<Vec3>> edge_paths;
  // Block edges that need at least this many intervals, keyed by their sorted corner ids: their
  // class of parallel edges gets no fewer (a method whose counts come from lines the mesh no
  // longer follows), or with a placement map exactly that many. Every other count comes from the
  // lengths (hexing/structure_intervals.h).
  std::map<std::array<Index, 2>, int> edge_intervals;
  // Per block, the input tet it covers a part of (-1 when the method does not say).
  std::vector<Index> block_tet;
  // Optional, for methods whose blocks are no transfinite interpolation of their faces: where
  // grid node (i, j, k) of block b goes when the block has n[0] x n[1] x n[2] intervals along
  // its axes (corner 0 -> 1, 0 -> 3, 0 -> 4). A node that blocks share must get the same point
  // from each. Unset: edges along their paths, Coons faces, transfinite interiors.
  std::function<Vec3(Index b, const std::array<int, 3> &ijk, const std::array<int, 3> &n)> placement;

  Index num_corners() const { return Index(corners.size()); }
  // The path of the edge between corners key[0] < key[1]: its edge_paths entry, or the segment.
  std::vector<Vec3> edge_path(const std::array<Index, 2> &key) const {
    const auto it = edge_paths.find(key);
    if (it != edge_paths.end()) return it->second;
    return {corners[size_t(key[0])], corners[size_t(key[1])]};
  }
  Index num_blocks() const { return Index(blocks.size()); }
};

}  // namespace hb
