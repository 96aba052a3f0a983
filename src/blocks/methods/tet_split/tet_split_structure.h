// The general route's layout: every tet of the mesh split into four hexahedral blocks, one at
// each of its vertices, through the midpoints of its edges, the centroids of its faces and its
// own centroid. The hex at vertex a of tet (a, b, c, d) is the part of the tet where a's
// barycentric coordinate is the largest: the intersection of the tet with three half-spaces,
// a convex hexahedron with planar faces, so every block is valid by construction on any tet
// mesh of positive volume, of any genus, with any features. Its boundary faces lie on the
// mesh's boundary triangles (three quads per triangle) and its boundary edges on the feature
// curves (two per feature edge): every surface, curve and corner of the mesh is kept.
//
// The blocks follow the tets, not the field: this is the layout of last resort, for the parts
// no field-following method and no polycube can lay out.
#pragma once
#include <vector>

#include "blocks/structure/block_structure.h"

namespace hb {

// Corners: the mesh's nodes that tets use, then its edge midpoints, face centroids and tet
// centroids; four blocks per tet, in tet order. lift_boundary puts the midpoints and centres
// on the boundary on the smooth surface through the mesh's nodes (smooth_boundary_points.h)
// rather than on its facets; the blocks' faces then lie on the boundary's surfaces but are no
// longer planar, and on a very coarse mesh of a curved part a block can fold.
BlockStructure tet_split_structure(const TetMesh &mesh, bool lift_boundary = false);

// The same with the lift chosen per mesh node: a boundary edge's midpoint is lifted when both
// its nodes have lift_at set, a boundary triangle's centre when all three have (lift_at empty
// or shorter than the nodes: the rest on the facets).
BlockStructure tet_split_structure(const TetMesh &mesh, const std::vector<char> &lift_at);

}  // namespace hb
