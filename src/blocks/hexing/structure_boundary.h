// The boundary of a block structure named from its blocks alone: a block face that only one
// block has lies on the boundary, on the surface of the facet nearest its centre (the Coons
// patch of its edge paths at (1/2, 1/2)); a block edge between boundary faces of two surfaces
// lies on the feature curve nearest its middle, one between faces of one surface on that
// surface; a corner on boundary edges of two curves or more is the CAD corner within `within`,
// one on edges of one curve on it, one on surface edges on their surface. For layouts built in
// space whose boundary is where their blocks end (the stepped extrusion's slabs).
#pragma once
#include "blocks/hexing/entity_finder.h"
#include "blocks/structure/block_structure.h"

namespace hb {

// Fills s.boundary_faces, s.boundary_edges and s.corner_on.
void name_structure_boundary(const EntityFinder &find, double within, BlockStructure &s);

}  // namespace hb
