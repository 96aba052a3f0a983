// Where the hex mesher of a block structure puts and moves its boundary nodes: on the tet mesh's
// boundary facets and feature edges, or on the smooth surface and curves through its nodes
// (kernels/pn_surface.h, kernels/hermite_curve.h), each node on its own entity only, so that it
// never crosses a feature curve onto the neighbouring surface nor leaves its curve. A surface
// node goes to its nearest facet point (then, smooth, onto that facet's PN patch; on a plane the
// facet itself), a curve node to its nearest feature edge point (then, smooth, onto that edge's
// Hermite segment; on a straight curve the edge itself).
#pragma once
#include <memory>
#include <vector>

#include "blocks/hexing/sweep_projector.h"
#include "blocks/structure/block_structure.h"
#include "mesh/tet_mesh.h"

namespace hb {

// Stay: the boundary nodes stay where the structure's edges and faces put them. Facets: onto
// the tet mesh's boundary, where a method's measure of the boundary (its volume, its area) is
// the tets'. Smooth: onto the smooth surface through the mesh's nodes.
enum class BoundaryOnto { Stay, Facets, Smooth };

class BoundarySlides {
 public:
  // node_entity: per hex node the entity it lies on; it may still be filled after this is
  // made (the grid numbers its nodes first). Projectors are made for the surfaces and curves
  // the structure has a block corner, edge or face on. smooth: onto the PN patches and Hermite
  // segments, else onto the facets and feature edges.
  BoundarySlides(const TetMesh &mesh, const BlockStructure &s, const std::vector<EntityRef> &node_entity, bool smooth);

  // Moves x onto node v's surface; false (x unchanged) when v is no surface node.
  bool onto_surface(size_t v, Vec3 &x) const { return onto_surface(node_entity_[v], x); }
  // Moves x onto node v's curve; false (x unchanged) when v is no curve node.
  bool onto_curve(size_t v, Vec3 &x) const { return onto_curve(node_entity_[v], x); }
  // The same for a point on entity e.
  bool onto_surface(const EntityRef &e, Vec3 &x) const;
  bool onto_curve(const EntityRef &e, Vec3 &x) const;

 private:
  const TetMesh &mesh_;
  const std::vector<EntityRef> &node_entity_;
  bool smooth_;
  std::vector<std::unique_ptr<SideProjector>> surfaces_;
  std::vector<std::vector<Index>> curve_edges_;  // per curve its feature edges, when used
};

}  // namespace hb
