// Which entity of the tet mesh's boundary a point of a block structure lies on: the surface of
// its nearest boundary facet, the curve of its nearest feature edge, the nearest CAD corner
// node. Layout methods that build their structure in space (not from the mesh's own nodes) name
// their boundary corners, edges and faces with it.
#pragma once
#include <vector>

#include "blocks/hexing/sweep_projector.h"
#include "blocks/structure/block_structure.h"

namespace hb {

class EntityFinder {
 public:
  explicit EntityFinder(const TetMesh &mesh);
  // Projections onto all boundary facets and feature edges.
  const SideProjector &facets() const { return facets_; }
  EntityRef surface_at(const Vec3 &p) const;
  // The surface when the mesh has no feature curve.
  EntityRef curve_at(const Vec3 &p) const;
  // The curve when the mesh has no CAD corner within `within` of p.
  EntityRef corner_at(const Vec3 &p, double within = 1e300) const;

 private:
  const TetMesh &mesh_;
  SideProjector facets_;
  std::vector<Index> curve_edges_, corner_nodes_;
};

// The right-handed corner order of block b (Gmsh order, corner k + 4 above corner k): b itself,
// or its mirror image (corners 1 and 3, 5 and 7 swapped) when its corners turn left.
std::array<Index, 8> right_handed_block(const std::vector<Vec3> &corners, std::array<Index, 8> b);

}  // namespace hb
