// Interval assignment of a block structure: the 12 edges of every block fall into three
// classes of 4 parallel edges (one per block axis), and a class spans every block it reaches
// through shared edges (a sheet of hexes). Each class gets one interval count,
// max(1, round(longest edge / hex size)), so that neighbouring blocks see the same grid on
// their common face: the union of the block grids is conforming.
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

// Throws Error(InvalidArgument) when hex_size is not positive, Error(OutOfMemory) when the
// counts ask for more than max_nodes grid nodes in all (the message gives the count).
StructureEdges assign_intervals(const BlockStructure &s, double hex_size, double max_nodes);

}  // namespace hb
