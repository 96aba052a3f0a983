#include "blocks/hexing/hex_grid.h"

#include <algorithm>
#include <cmath>

#include "core/checked_size.h"
#include "core/clamped_count.h"

namespace hb {

namespace {

// The fine grid of one axis: node coordinates and, per fine interval, its slab.
struct AxisGrid {
  std::vector<double> coord;     // size cells+1
  std::vector<int> slab;         // size cells
  std::vector<char> on_plane;    // per fine node: lies on a block plane
  int cells() const { return int(slab.size()); }
};

constexpr const char *kHexSizeHint = "the hex size is too small for this part: choose a larger one";

AxisGrid axis_grid(const std::vector<double> &planes, double hex_size) {
  AxisGrid a;
  // Each slab's count is at most kMaxCount, but their sum along the axis is an int too.
  int64_t cells = 0;
  for (size_t s = 0; s + 1 < planes.size(); ++s)
    cells += clamped_count(std::round((planes[s + 1] - planes[s]) / hex_size), 1);
  const size_t nodes = checked_size({cells + 1}, sizeof(double) + sizeof(int) + 1,
                                    "the hex grid's nodes along one axis", kHexSizeHint);
  a.coord.reserve(nodes);
  for (size_t s = 0; s + 1 < planes.size(); ++s) {
    const double len = planes[s + 1] - planes[s];
    const int count = clamped_count(std::round(len / hex_size), 1);
    for (int c = 0; c < count; ++c) {
      a.coord.push_back(planes[s] + len * c / count);
      a.on_plane.push_back(c == 0);
      a.slab.push_back(int(s));
    }
  }
  a.coord.push_back(planes.back());  // exact: boundary nodes must sit on the boundary plane
  a.on_plane.push_back(1);
  return a;
}

}  // namespace

void build_hex_grid(const BlockGrid &grid, double hex_size, BlockMeshResult &out) {
  const AxisGrid ax[3] = {axis_grid(grid.planes[0], hex_size), axis_grid(grid.planes[1], hex_size),
                          axis_grid(grid.planes[2], hex_size)};
  const int n[3] = {ax[0].cells(), ax[1].cells(), ax[2].cells()};
  out.num_blocks = grid.num_blocks;
  out.num_inner_block_faces = grid.num_inner_faces;
  out.num_boundary_block_faces = grid.num_boundary_faces;
  for (int k = 0; k < 3; ++k) out.num_planes[k] = int(grid.planes[k].size());

  // Block of fine cell (i, j, l), -1 outside.
  auto cell_block = [&](int i, int j, int l) -> int32_t {
    if (i < 0 || j < 0 || l < 0 || i >= n[0] || j >= n[1] || l >= n[2]) return -1;
    return grid.block_at(ax[0].slab[i], ax[1].slab[j], ax[2].slab[l]);
  };
  // Nodes: the fine grid points touching at least one inside cell, numbered x fastest. A grid
  // node may become a hex node (its coordinates and class) and a hex (8 ids and a block).
  const int64_t m0 = n[0] + 1, m1 = n[1] + 1, m2 = n[2] + 1;
  const size_t per_node = sizeof(Index) + sizeof(Vec3) + sizeof(HexNodeClass) + 9 * sizeof(Index);
  std::vector<Index> node_id(checked_size({m0, m1, m2}, per_node, "the hex grid's nodes", kHexSizeHint), -1);
  out.node_param.clear();
  out.node_class.clear();
  for (int l = 0; l <= n[2]; ++l)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        // The 8 cells around the node: inside or not.
        bool in[2][2][2];
        int count = 0;
        for (int c = 0; c < 8; ++c) {
          const int di = c & 1, dj = (c >> 1) & 1, dl = (c >> 2) & 1;
          in[di][dj][dl] = cell_block(i - 1 + di, j - 1 + dj, l - 1 + dl) >= 0;
          count += in[di][dj][dl];
        }
        if (count == 0) continue;
        HexNodeClass cls;
        if (count == 8) {
          const bool face = ax[0].on_plane[i] || ax[1].on_plane[j] || ax[2].on_plane[l];
          cls = face ? HexNodeClass::BlockFace : HexNodeClass::BlockInterior;
        } else {
          // The boundary passes across axis k at this node when two cells differing only in
          // their k offset disagree: 1 such axis on a surface, 2 on a curve, 3 at a corner.
          int axes = 0;
          for (int k = 0; k < 3; ++k) {
            bool cut = false;
            for (int c = 0; c < 8 && !cut; ++c) {
              int o[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
              if (o[k]) continue;
              const bool a = in[o[0]][o[1]][o[2]];
              o[k] = 1;
              cut = a != in[o[0]][o[1]][o[2]];
            }
            axes += cut;
          }
          cls = axes >= 3 ? HexNodeClass::Corner : axes == 2 ? HexNodeClass::Curve : HexNodeClass::Surface;
        }
        node_id[size_t((l * m1 + j) * m0 + i)] = Index(out.node_param.size());
        out.node_param.emplace_back(ax[0].coord[i], ax[1].coord[j], ax[2].coord[l]);
        out.node_class.push_back(cls);
      }
  // Hexes in Gmsh order: bottom face (w = l) 0-1-2-3 counter-clockwise about +w, top 4-7.
  out.hexes.clear();
  out.hex_block.clear();
  auto id = [&](int i, int j, int l) { return node_id[size_t((l * m1 + j) * m0 + i)]; };
  // Each block is a box of fine cells: its corners are the grid nodes at the box's corners.
  std::vector<std::array<int, 6>> box(size_t(grid.num_blocks), {{n[0], n[1], n[2], -1, -1, -1}});
  for (int l = 0; l < n[2]; ++l)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int32_t b = cell_block(i, j, l);
        if (b < 0) continue;
        out.hexes.push_back({{id(i, j, l), id(i + 1, j, l), id(i + 1, j + 1, l), id(i, j + 1, l), id(i, j, l + 1),
                              id(i + 1, j, l + 1), id(i + 1, j + 1, l + 1), id(i, j + 1, l + 1)}});
        out.hex_block.push_back(b);
        auto &bx = box[size_t(b)];
        bx = {{std::min(bx[0], i), std::min(bx[1], j), std::min(bx[2], l), std::max(bx[3], i + 1),
               std::max(bx[4], j + 1), std::max(bx[5], l + 1)}};
      }
  out.block_corners.clear();
  for (const auto &bx : box)
    out.block_corners.push_back({{id(bx[0], bx[1], bx[2]), id(bx[3], bx[1], bx[2]), id(bx[3], bx[4], bx[2]),
                                  id(bx[0], bx[4], bx[2]), id(bx[0], bx[1], bx[5]), id(bx[3], bx[1], bx[5]),
                                  id(bx[3], bx[4], bx[5]), id(bx[0], bx[4], bx[5])}});
}

}  // namespace hb
