// Stage 4 (hb_mesh_blocks): block structure and conforming all-hex mesh.
// First slice: fields with no singular face on a connected, simply connected mesh. There the
// frame field is globally consistent, its three axes integrate (least squares) into a polycube
// map u,v,w, the boundary planes of that map cut the parameter domain into boxes (the blocks),
// and a structured grid on every block, mapped back through the piecewise linear inverse, is
// the hex mesh. Anything else fails with Status::NotImplemented: never a wrong mesh.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "blocks/structure/block_topology.h"
#include "core/params.h"
#include "core/progress.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"

namespace hb {

// Mirrors hb_hex_node_class of the public header (capi/ checks it at compile time).
enum class HexNodeClass : int32_t { BlockInterior = 0, BlockFace = 1, Surface = 2, Curve = 3, Corner = 4 };

// Mirrors hb_block_method of the public header.
enum class BlockMethod : int32_t { None = 0, Sweep = 1, Ring = 2, GraphCells = 3, Stepped = 4, Polycube = 5, BoundaryPolycube = 6,
                                   TetSplit = 7 };

struct BlockMeshResult {
  std::vector<Vec3> nodes;                   // hex mesh nodes (physical space)
  std::vector<Vec3> node_param;              // the same nodes in parameter (u, v, w) space
  std::vector<HexNodeClass> node_class;      // per node
  std::vector<std::array<Index, 8>> hexes;   // Gmsh order: 0-1-2-3 bottom, 4-7 above, volume > 0
  std::vector<int32_t> hex_block;            // block id per hex
  // Per block, its 8 corners as hex node ids, in the Gmsh order of a hex (the corner hexes of
  // the block's structured grid, in the orientation of its hexes).
  std::vector<std::array<Index, 8>> block_corners;
  int num_blocks = 0;
  BlockMethod method = BlockMethod::None;   // set by mesh_blocks
  int num_inner_block_faces = 0, num_boundary_block_faces = 0;
  std::array<int, 3> num_planes{{0, 0, 0}};  // block planes per parameter axis
  double hex_size = 0.0;                     // target edge length used
  double min_scaled_jacobian = 0.0, mean_scaled_jacobian = 0.0;
  double min_scaled_jacobian_unsmoothed = 0.0;  // before the smoothing pass (diagnostics)
  // Inner singular lines the block structure does not follow: valence-3/valence-5 pairs
  // between two side points of a sweep (see sweep_blocks.cpp); 0 elsewhere.
  int num_ignored_lines = 0;
  // Derived from the hexes after any method (block_topology.h): merged block faces and edges,
  // the distinct corners. Checked: a method's structure that fails is refused.
  BlockTopology topology;
  std::vector<int32_t> tet_block;  // per input tet, the block that covers it (tet_blocks.h)
  // Per hex, the tag (TetMesh::tet_volume) of the volume its block lies in; empty with one volume.
  std::vector<int32_t> hex_volume;
  // Per node, 1 where the node is held in place while the others move (on an interface between
  // volumes: shared by the hexes of both sides); empty when none is.
  std::vector<char> node_pinned;
};

// Whether node v of r is held in place (r.node_pinned).
inline bool is_pinned(const BlockMeshResult &r, size_t v) { return v < r.node_pinned.size() && r.node_pinned[v]; }

// Throws Error: NotImplemented (singular field, disconnected or non simply connected mesh,
// boundary surface not aligned with a frame axis, folded parametrization), Cancelled, Internal;
// Blocks (inverted hexes, or a block structure that block_topology refuses) as a BlocksError
// (blocks_error.h) that carries the structure refused.
BlockMeshResult mesh_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                            const Params &params, const Progress &progress);

}  // namespace hb
