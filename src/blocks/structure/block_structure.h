// The block structure a layout method hands to the hex mesher (hexing/mesh_block_structure.h):
// block corners in space, each block as 8 corner ids, and where the structure touches the
// boundary, which CAD entity it lies on. The mesher derives the block edges and faces from the
// blocks, gives every class of parallel block edges one interval count, meshes edges, faces and
// block interiors, and keeps each boundary node on the entity its edge or face lies on.
#pragma once
#include <array>
#include <cstdint>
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
  // Per block, the input tet it covers a part of (-1 when the method does not say).
  std::vector<Index> block_tet;

  Index num_corners() const { return Index(corners.size()); }
  Index num_blocks() const { return Index(blocks.size()); }
};

}  // namespace hb
