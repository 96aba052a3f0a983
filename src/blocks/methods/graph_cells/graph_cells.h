// Blocks from the singularity graph's cell complex, step 1: the combinatorial complex. Where
// every separatrix surface ends on singular lines, boundary lines or feature curves, the graph
// alone bounds the blocks: its points (singular points, boundary points, CAD corners) are the
// block corners, its lines (inner and boundary singular lines, feature-curve pieces) the block
// edges, its 4-cycles the block faces and the closed shells of six 4-cycles that form a
// topological cube the blocks (the 7-block cubed sphere: the tesseract graph, 24 4-cycles).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "graph/singularity_graph.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct CellEdge {
  std::vector<Vec3> polyline;  // from vertex v[0] to vertex v[1], ends exactly at them
  std::array<int, 2> v{{-1, -1}};
  bool on_boundary = false;  // a boundary singular line or a feature-curve piece
  bool on_curve = false;     // a feature-curve piece
};

// A 4-cycle: edge k runs between verts[k] and verts[(k + 1) % 4].
struct CellFace {
  std::array<int, 4> verts{};
  std::array<int, 4> edges{};
  bool on_boundary = false;  // its four edges lie on the boundary
};

// A topological cube: corners in the Gmsh order of a hex (0-1-2-3 one face, 4-7 above them,
// corner k + 4 joined to corner k by an edge), its 12 edges and 6 faces.
struct Cell {
  std::array<int, 8> corners{};
  std::array<int, 6> faces{};
};

struct GraphCellComplex {
  std::vector<Vec3> vertices;
  // Per vertex: on the boundary; a CAD corner; on a feature curve (corners, ends of boundary
  // lines on a curve, crossings of a boundary line with a curve).
  std::vector<char> vertex_on_boundary, vertex_is_corner, vertex_on_curve;
  std::vector<CellEdge> edges;
  std::vector<CellFace> faces;
  std::vector<Cell> cells;
  // Boundary lines across a boundary face, corner to opposite corner, in no 4-cycle: a
  // separatrix traced twice, or bent onto another point's (seen on the sphere at h = 0.05).
  // The block structure does not need them; they are left out and counted.
  int num_ignored_lines = 0;
};

// "(x, y, z)" with 3 decimals: where, in the reasons given.
std::string format_point(const Vec3 &p);

// Builds the complex from the graph; vertices closer than merge_distance are one. Returns ""
// on success, else what stops it and where (the caller reports NotImplemented).
std::string build_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, double merge_distance,
                              GraphCellComplex &out);

}  // namespace hb
