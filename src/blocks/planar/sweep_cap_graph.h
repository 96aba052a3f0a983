// Sweep slice, step 1: the 2D block structure of one cap. The cap's separatrices (the parts
// of the graph's boundary lines lying on the cap plane) and the cap outline form a planar
// graph; its faces inside the cap are the 2D blocks, each with exactly 4 corners.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "blocks/planar/sweep_extrusion.h"
#include "graph/singularity_graph.h"

namespace hb {

struct CapVertex {
  Vec2 p;
  bool singular = false;    // a boundary singular point (end of an inner singular line)
  int valence = 0;          // of a singular point: how many separatrices it should have
  bool on_outline = false;
  bool sharp = false;       // a geometric corner of the outline (mesh corner or sharp turn)
  int degree = 0;
};

struct CapEdge {
  std::array<int, 2> v{{-1, -1}};
  std::vector<Vec2> poly;   // from v[0] to v[1]; outline edges run along outline mesh edges
  bool outline = false;     // outline edges have the cap on their left (v[0] -> v[1])
};

// Half-edge h = 2 * edge + dir; dir 0 runs v[0] -> v[1].
struct CapFace {
  std::vector<int> half_edges;   // counter-clockwise, the face on their left
  std::array<int, 4> corner{{0, 0, 0, 0}};  // positions in half_edges whose tail is a corner
};

struct CapGraph {
  std::vector<CapVertex> vertices;
  std::vector<CapEdge> edges;
  std::vector<CapFace> faces;   // only the faces inside the cap
  int num_singular = 0;
};

// Empty string on success, else why the cap has no valid block structure.
// skip_points: graph points (by index, may be empty) whose boundary lines are left out: the
// ends of inner lines the sweep does not follow. midpoint_split: when some 2D block has 3 or
// more corners but not 4, every block is split into as many quads as it has corners, around a
// centre joined to its sides' midpoints (sweep_cap_split.cpp), and the graph built again.
std::string build_cap_graph(const TetMesh &mesh, const SingularityGraph &graph, const Extrusion &ex, int cap,
                            double reconnect, double hex_size, const std::vector<char> &skip_points,
                            bool midpoint_split, CapGraph &out);

// Tail and head vertex of half-edge h, and its polyline in its own direction.
int half_tail(const CapGraph &g, int h);
int half_head(const CapGraph &g, int h);
std::vector<Vec2> half_poly(const CapGraph &g, int h);

}  // namespace hb
