// VTK legacy ASCII files for ParaView: the frame field on the tets, the singularity graph,
// and the hex mesh with its quality.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hbcli {

// Tets with, per node, the frame axes axis1/2/3 (columns of the rotation matrix of the
// quaternion w,x,y,z) when `frames` holds 4 per node, and node_kind when given.
void write_vtk_field(const std::string &path, const std::vector<double> &xyz, const std::vector<int64_t> &tets,
                     const int32_t *node_kind, const double *frames);

struct GraphArrays {
  const int64_t *line_offsets = nullptr;  // L+1
  int64_t num_lines = 0;
  const double *line_xyz = nullptr;       // 3 * line_offsets[L]
  const int32_t *line_valence = nullptr;  // L
  const int32_t *line_kind = nullptr;     // L
  const double *point_xyz = nullptr;      // 3p
  const int32_t *point_kind = nullptr;    // p
  int64_t num_points = 0;
};
// POLYDATA: graph points as VERTICES and singular lines as LINES; cell data "valence"
// (-1 on points), "kind" (line kind, or point kind on points) and "is_point".
void write_vtk_graph(const std::string &path, const GraphArrays &g);

// The singular lines as an UNSTRUCTURED_GRID of segments (VTK type 3): the form the gmsh
// program reads, for the --png picture.
void write_vtk_segments(const std::string &path, const GraphArrays &g);

// Hexes with cell data scaled_jacobian and block, point data node_class when given.
void write_vtk_hex(const std::string &path, const double *xyz, int64_t num_nodes, const int64_t *hexes,
                   int64_t num_hexes, const std::vector<double> &scaled_jacobian, const int32_t *block,
                   const int32_t *node_class);

// The block structure over the hex nodes (POLYDATA): each block face as a quad through its 4
// corners (POLYGONS), each block edge as the segments of its chain of hex nodes (LINES, in
// that order after the quads); cell data "block" and "other_block" (a face's two blocks, -1
// for the boundary; -1 on segments) and "edge" (the block edge of a segment, -1 on faces).
struct BlockArrays {
  const int64_t *face_corners = nullptr;  // 4f
  const int32_t *face_blocks = nullptr;   // 2f
  int64_t num_faces = 0;
  const int64_t *edge_offsets = nullptr;  // e+1
  const int64_t *edge_nodes = nullptr;    // edge_offsets[e]
  int64_t num_edges = 0;
};
void write_vtk_blocks(const std::string &path, const double *xyz, int64_t num_nodes, const BlockArrays &b);

// Rotation matrix (row-major) of a unit quaternion (w, x, y, z); normalises first.
void quaternion_to_matrix(const double *q, double r[9]);

}  // namespace hbcli
