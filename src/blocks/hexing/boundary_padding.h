// Padding (pillowing the whole boundary): one layer of hexes between the boundary and the
// blocks. A polycube puts block edges and corners on the boundary wherever its charts meet,
// and where the surface is smooth there (a chart edge across a cylinder, a chart corner on a
// sphere) the hex along that edge has two faces on one nearly flat surface: a scaled
// Jacobian near 0, or below. With a padding layer no hex has two faces on the boundary unless
// the boundary itself turns there (Gregson, Sheffer & Zhang 2011, section 6).
//
// The layer is a block structure of its own: one padding block per boundary block face (its
// quads extruded one hex inward), conforming with the blocks and with each other.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

// Every boundary node of out keeps its place and class; its inner copy (class BlockFace, the
// same parameter position) is moved inward by `thickness` from every boundary face around it
// (least squares over the faces' normals, so the copy of a node on a sharp edge or corner
// moves along the bisector). The hexes that held the boundary node hold its copy; each
// boundary quad gets the hex between the quad and its copies. Block counts, corners and face
// counts are updated; the hexes are not smoothed here.
void pad_boundary(BlockMeshResult &out, double thickness);

}  // namespace hb
