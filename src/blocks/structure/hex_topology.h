// The topology of one hexahedron in Gmsh's corner order, the order of every hex the blocks
// stage builds and returns (BlockMeshResult::hexes, the ABI's hexes, the .msh files):
//
//        7-------6        corner c sits at kHexCorner[c] = (x, y, z) in {0,1}^3 of the unit
//       /|      /|        cube: 0-3 the bottom (z = 0) counter-clockwise seen from above,
//      4-------5 |        4-7 the top, each above its bottom corner (4 above 0, ...).
//      | 3-----|-2
//      |/      |/         A hex is positively oriented when this map from the unit cube keeps
//      0-------1          its orientation (the scaled Jacobian of hex_quality.h is +1 there).
//
// One table a question asked of a hex, kept here only, so that a method, the quality measure
// and the checks cannot disagree on which corner is where.
#pragma once

namespace hb {

// Position of corner c in the unit cube: the grid offset (i, j, k) of a cell's corner c, so
// that a structured grid's cell (i, j, k) is the hex of nodes at (i, j, k) + kHexCorner[c].
inline constexpr int kHexCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// The corner at position (x, y, z) in {0,1}^3: kHexCorner read backwards.
inline constexpr int hex_corner_at(int x, int y, int z) {
  constexpr int kAt[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};
  return kAt[x][y][z];
}

// The 12 edges: the bottom ring (0-3), the top ring (4-7), then the four edges from the
// bottom to the top (8-11). Node adjacency of a hex mesh (smoothing, untangling) is these.
inline constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                         {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// Per corner, its three edge neighbours ordered as the local +u, +v, +w axes of a right-handed
// frame at the corner: the determinant of (x[n[0]] - x[c], x[n[1]] - x[c], x[n[2]] - x[c]) is
// the corner's Jacobian, positive at every corner of a positively oriented hex. The scaled
// Jacobian, the untangling cost and the orientation test all read their corners from it.
inline constexpr int kHexNeighbour[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                            {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

// The 6 faces: bottom, top, then the four sides from the side through 0-1 on; each
// counter-clockwise seen from outside a positively oriented hex (its normal by the right-hand
// rule points out). Two hexes share a face when their faces hold the same 4 nodes.
inline constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// The 6 tets of a hex around its diagonal 0-6, each positively oriented when the hex is a
// positively oriented parallelepiped: point-in-hex tests by barycentric coordinates.
inline constexpr int kHexTets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                       {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};

}  // namespace hb
