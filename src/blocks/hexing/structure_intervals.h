// Interval assignment of a block structure: the 12 edges of every block fall into three
// classes of 4 parallel edges (one per block axis), and a class spans every block it reaches
// through shared edges (a sheet of hexes). Each class gets one interval count, so that
// neighbouring blocks see the same grid on their common face: the union of the block grids is
// conforming.
//
// The count of a class is max(1, round(longest line / hex size)) over its edges' paths and the
// middle lines of the block faces across it (the Coons patch of the face's edge paths at the
// middle of its other axis, on the boundary for a boundary face): across a curved face the
// middle line is longer than its sides (by 28% across a face of the cubed sphere), and counting
// from the sides alone would leave its middle hexes that much larger than asked for. With a
// turn bound, the lines on the boundary (boundary edges, boundary faces' middle lines) also
// bound the count by their turning (curvature_intervals.h): the chords of the boundary quads
// then lose under 1% of the volume at the default bound. On straight edges and planar faces a
// middle line is no longer than the longest of its class's edges: the count is the edges'. A
// class gets at least the largest count the structure asks of one of its edges
// (BlockStructure::edge_intervals), and exactly that count when the structure has a placement
// map (made for the method's own counts).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "blocks/structure/block_structure.h"

namespace hb {

struct CornerPairHash {
  size_t operator()(const std::array<Index, 2> &k) const {
    return std::hash<uint64_t>()((uint64_t(uint32_t(k[0])) << 32) | uint32_t(k[1]));
  }
};

struct StructureEdges {
  std::vector<std::array<Index, 2>> corners;          // per edge, its sorted corner ids
  std::unordered_map<std::array<Index, 2>, Index, CornerPairHash> id;  // sorted corner ids -> edge
  std::vector<std::array<Index, 3>> block_axis_edge;  // per block, the edge from corner 0 along each axis
  std::vector<std::array<int, 3>> block_counts;       // per block, the interval count along each axis
  std::vector<int> count;                             // per edge
};

// The block's corner at local grid coordinates (x, y, z) in {0, 1}^3 (Gmsh hex order).
inline int block_corner_at(int x, int y, int z) {
  static constexpr int kCorner[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};  // [x][y][z]
  return kCorner[x][y][z];
}

// The corners of block face (axis d, side 0 or 1) at its local (u, v) = (0,0), (1,0), (1,1),
// (0,1), u along the lower of its two free axes.
inline std::array<Index, 4> block_face_corners(const std::array<Index, 8> &block, int d, int side) {
  static constexpr int kUV[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const int a1 = d == 0 ? 1 : 0, a2 = d == 2 ? 1 : 2;
  std::array<Index, 4> c{};
  for (size_t k = 0; k < 4; ++k) {
    int x[3];
    x[d] = side, x[a1] = kUV[k][0], x[a2] = kUV[k][1];
    c[k] = block[size_t(block_corner_at(x[0], x[1], x[2]))];
  }
  return c;
}

// Moves a point of a boundary face's middle line onto the entity the face lies on.
using EntityPlacer = std::function<void(const EntityRef &on, Vec3 &x)>;

// max_turn: the turn bound per interval (radians; 0: none); onto: where boundary face middle
// lines go (null: they stay on the Coons patch). Throws Error(InvalidArgument) when hex_size is
// not positive, Error(OutOfMemory) when the counts ask for more than max_nodes grid nodes in
// all (the message gives the count).
StructureEdges assign_intervals(const BlockStructure &s, double hex_size, double max_nodes, double max_turn = 0.0,
                                const EntityPlacer &onto = nullptr);

}  // namespace hb
