// The polycube validity criteria of a boundary labelling, checked explicitly so that a repair
// knows what to fix and where (Livesu et al. 2013; Mestrallet, Bourcier & Ledoux):
//  1. every chart (a connected region of one label) is a topological disc: Euler characteristic
//     1, and one fan of its triangles around each of its nodes (no pinched node);
//  2. no two charts of opposite labels (+k, -k) share an edge: they would share a plane;
//  3. every node where three charts or more meet (a polycube corner) has valence 3: three chart
//     borders, between charts of three different axes;
//  4. every chart has at least four neighbouring charts (a polycube face has four sides or more).
// Chart borders that turn back along their axis (non-monotone borders) are not checked here.
#pragma once
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

enum class LabellingCriterion { Valid = 0, ChartNotDisc, OppositeNeighbours, CornerNotValence3, TooFewNeighbours };

struct LabellingFault {
  LabellingCriterion criterion = LabellingCriterion::Valid;
  Index chart = -1;  // the chart at fault (criteria 1, 2, 4), one of the corner's (3)
  Index other = -1;  // criterion 2: the opposite chart
  Index node = -1;   // criterion 1: the pinched node, if that is the reason; criterion 3: the corner
  long euler = 1;    // criterion 1: the chart's Euler characteristic (pinched nodes counted per fan)
  std::string message;
  bool valid() const { return criterion == LabellingCriterion::Valid; }
};

// Connected regions of one label across boundary-triangle edges. tri_label: per boundary
// triangle of mesh, 2k for +axis k, 2k+1 for -axis k. Returns the chart count; tri_chart gets
// per triangle its chart, numbered in the order of their first triangle.
Index label_charts(const TetMesh &mesh, const std::vector<int> &tri_label, std::vector<Index> &tri_chart);

// Every fault, ordered by criterion (1 to 4), then by chart or node index.
std::vector<LabellingFault> labelling_faults(const TetMesh &mesh, const std::vector<int> &tri_label);

// The first of labelling_faults, or a Valid fault (empty message) when there is none.
LabellingFault check_polycube_labelling(const TetMesh &mesh, const std::vector<int> &tri_label);

}  // namespace hb
