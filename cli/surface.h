// Closed triangulated surfaces: readers for .stl .off .ply .smesh .poly, and their checks.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hbcli {

struct Surface {
  std::vector<double> xyz;    // 3 per vertex
  std::vector<int64_t> tris;  // 3 per triangle, 0-based
  std::vector<double> holes;  // 3 per point inside a cavity (TetGen's hole list)
  int64_t num_vertices() const { return int64_t(xyz.size() / 3); }
  int64_t num_triangles() const { return int64_t(tris.size() / 3); }
};

// Each throws InputError with one line on a bad, truncated or empty file.
Surface read_stl(const std::string &path);
Surface read_off(const std::string &path);
Surface read_ply(const std::string &path);
Surface read_tetgen_plc(const std::string &path);  // .poly or .smesh (nodes inline or in .node)

// Merges vertices with equal coordinates (STL), drops unused vertices, then checks that the
// surface can be given to TetGen: finite coordinates, no degenerate triangle, every edge
// shared by exactly two triangles. Throws InputError naming the first problem.
void clean_and_validate(Surface &s, const std::string &path);

// Without hole points from the file: the shells (edge-connected triangle sets) nested at an odd
// depth inside others bound cavities; a point inside each becomes a hole (surface_shells.cpp).
// Returns the number of cavities found.
int find_cavities(Surface &s);

// Volume enclosed (absolute value of the divergence-theorem sum) and mean edge length.
double enclosed_volume(const Surface &s);
double mean_edge_length(const Surface &s);

}  // namespace hbcli
