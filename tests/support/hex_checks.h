// Independent checks of hex meshes for the tests: Verdict's hex scaled Jacobian, the six
// faces of a hex, its volume, point-to-triangle distance. Written from the definitions, not
// shared with the engine, so that the tests do not grade the mesher with its own code.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "mesh/tet_mesh.h"

namespace hbtest {

using hb::Index;
using hb::Vec3;

// Corner (a, b, c) in {0,1}^3 of a hex in Gmsh node order.
int gmsh_corner(int a, int b, int c);
// Verdict: min over the 8 corners of det of the three normalised edge vectors (1 for a cube,
// <= 0 for an inverted corner).
double scaled_jacobian(const std::vector<Vec3> &x, const std::array<Index, 8> &h);
// The 6 faces of a Gmsh hex, clockwise seen from outside.
extern const int kHexFaces[6][4];
// The sorted nodes of face f of hex h (the key under which two hexes share it).
std::array<Index, 4> face_key(const std::array<Index, 8> &h, int f);
// 24 tets (centroid, face centre, edge): exact for planar faces, consistent across shared faces.
double hex_volume(const std::vector<Vec3> &x, const std::array<Index, 8> &h);
double point_triangle_distance(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c);
// |hex volume - tet volume| / tet volume.
double relative_volume_error(const std::vector<Vec3> &x, const std::vector<std::array<Index, 8>> &hexes,
                             const hb::TetMesh &mesh);
// Largest distance of the flagged hex nodes to the tet mesh's boundary, over its bbox diagonal.
double max_boundary_distance(const std::vector<Vec3> &x, const std::vector<char> &on_boundary,
                             const hb::TetMesh &mesh);

// Conformity of a hex mesh: every quad in 1 or 2 hexes, every edge of the boundary quads in
// exactly 2 of them (the boundary closes up). Fills on_boundary (nodes of boundary quads).
// Empty string when it holds, else what is wrong.
std::string check_conformity(const std::vector<std::array<Index, 8>> &hexes, size_t num_nodes,
                             std::vector<char> &on_boundary);

// Whether block_corners describes the blocks of a structured hex mesh: for each block, the
// nodes that lie in exactly one of its hexes are exactly its 8 corners (true of any n x m x l
// grid of hexes), and corner p sits at position p of one of the block's hexes (the Gmsh order,
// in the hexes' own orientation). Empty string when it does, else what is wrong.
std::string check_block_corners(const std::vector<std::array<Index, 8>> &hexes, const std::vector<int32_t> &hex_block,
                                const std::vector<std::array<Index, 8>> &block_corners);

// check_block_corners, after checking that every block id of the hexes is in range and that
// every block has hexes.
std::string check_blocks(const std::vector<std::array<Index, 8>> &hexes, const std::vector<int32_t> &hex_block,
                         int num_blocks, const std::vector<std::array<Index, 8>> &block_corners);

// Every check above on one result of mesh_blocks over its tet mesh, measured (nothing
// asserted): the suites assert what they expect of it.
struct HexMeshReport {
  double min_sj = 0, mean_sj = 0;     // scaled_jacobian over the hexes
  std::string conformity, blocks;     // check_conformity, check_blocks ("" when they hold)
  size_t class_mismatches = 0;        // nodes on the boundary quads iff of class Surface or above
  double volume_error = 0;            // relative_volume_error
  double boundary_distance = 0;       // max_boundary_distance of the boundary quads' nodes
};
HexMeshReport check_hex_mesh(const hb::BlockMeshResult &b, const hb::TetMesh &mesh);

}  // namespace hbtest
