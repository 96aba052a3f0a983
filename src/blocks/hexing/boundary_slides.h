// Where the hex mesher of a block structure puts and moves its boundary nodes: on the smooth
// surface and curves through the tet mesh's boundary (kernels/pn_surface.h,
// kernels/hermite_curve.h), each node on its own entity only, so that it never crosses a
// feature curve onto the neighbouring surface nor leaves its curve. A surface node goes from its
// nearest facet point onto that facet's PN patch (on a plane the facet itself), a curve node
// from its nearest feature edge point onto that edge's Hermite segment (on a straight curve the
// edge itself).
#pragma once
#include <memory>
#include <vector>

#include "blocks/hexing/sweep_projector.h"
#include "blocks/structure/block_structure.h"
#include "mesh/tet_mesh.h"

namespace hb {

class BoundarySlides {
 public:
  // node_entity: per hex node the entity it lies on; it may still be filled after this is
  // made (the grid numbers its nodes first). Projectors are made for the surfaces and curves
  // the structure has a block corner, edge or face on.
  BoundarySlides(const TetMesh &mesh, const BlockStructure &s, const std::vector<EntityRef> &node_entity);

  // Moves x onto node v's surface; false (x unchanged) when v is no surface node.
  bool onto_surface(size_t v, Vec3 &x) const;
  // Moves x onto node v's curve; false (x unchanged) when v is no curve node.
  bool onto_curve(size_t v, Vec3 &x) const;

 private:
  const TetMesh &mesh_;
  const std::vector<EntityRef> &node_entity_;
  std::vector<std::unique_ptr<SideProjector>> surfaces_;
  std::vector<std::vector<Index>> curve_edges_;  // per curve its feature edges, when used
};

}  // namespace hb
