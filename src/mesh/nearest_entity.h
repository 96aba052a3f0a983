// The CAD entity a point lies on, found from the tet mesh's boundary: the nearest boundary
// triangle for a point on a surface, the nearest feature edge for a point on a curve, the
// nearest corner node for a corner. Used for the hex nodes (HB_ARRAY_HEX_NODE_ENTITY), so that a
// client can move them onto its exact CAD geometry (the Gmsh plugin projects them).
//
// Tags are reported only where the user gave them (hb_set_node_classification,
// hb_set_boundary_triangles, hb_set_feature_segments); an entity the engine derived itself (from
// the feature angle) has no CAD tag and gives -1, so a tag is never an engine-internal number
// that a client could mistake for one of its own.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/mesh_input.h"
#include "mesh/tet_mesh.h"

namespace hb {

// What a query point is on. The values are the entity dimensions; None asks for nothing (-1).
enum class EntityDim : int8_t { None = -1, Corner = 0, Curve = 1, Surface = 2 };

// Which of mesh's entities carry the user's CAD tags (surface_cad_tag, curve_cad_tag, the
// node_tag of corner nodes classified on dimension 0), as opposed to derived numbers.
struct CadTagsKnown {
  bool surfaces = false;  // triangles were tagged, or the node tags decided every surface
  bool curves = false;    // a node classification was given (curves without a tag stay -1)
  bool corners = false;   // a node classification was given
};
CadTagsKnown cad_tags_known(const TetMesh &mesh, const MeshInput &input);

// For each points[i], the CAD tag of the nearest boundary entity of dimension dims[i] (see the
// file comment), -1 for EntityDim::None, for an entity without a known tag, or when the mesh has
// no entity of that dimension. Exact nearest element (point-triangle / point-segment distance),
// ties to the lower element index: deterministic for any num_threads (0 = all cores).
// Throws Error(InvalidArgument) when the sizes of points and dims differ.
std::vector<int32_t> nearest_entity_tags(const TetMesh &mesh, const MeshInput &input,
                                         const std::vector<Vec3> &points,
                                         const std::vector<EntityDim> &dims, int num_threads);

}  // namespace hb
