// The tet mesh refined where a polycube map cannot keep it positive, whatever the solve does.
// A polycube map flattens each chart onto one plane:
//  - An inner edge whose two ends lie on charts of one axis that share that plane (a chord
//    under a curved chart, or across a crease inside one chart) is mapped into the plane too,
//    and the ring of tets around it cannot keep positive volumes: it would have to turn a full
//    circle inside a half space. Every such chord is split at its midpoint, which gives the
//    ring a free inner node.
//  - A boundary triangle whose three corners each lie on two charts' axes or more (a triangle
//    across a polycube corner, from one chart border to another) has no free corner: at a
//    concave corner its chart must turn 270 degrees there, which one triangle cannot. It is
//    split at its centroid, a node free in its chart's plane.
// The charts carry over: a split triangle's three parts keep its chart.
#pragma once
#include <array>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

struct PolycubeRefinement {
  TetMesh mesh;                  // the refined mesh (topology and boundary rebuilt; no features)
  std::vector<Index> tri_chart;  // its boundary triangles' charts
  Index num_chords = 0;          // inner edges split
  Index num_corner_triangles = 0;  // boundary triangles split
};

// tri_chart / chart_axis: the labelling of mesh's boundary (polycube_charts.h). also_split:
// more inner edges to split at their midpoints (where a map still folds), counted in num_chords.
PolycubeRefinement refine_for_polycube(const TetMesh &mesh, const std::vector<Index> &tri_chart,
                                       const std::vector<int> &chart_axis,
                                       const std::vector<std::array<Index, 2>> &also_split = {});

}  // namespace hb
