// Local repair of a polycube labelling against the validity criteria (polycube_validity.h),
// one round at a time, each fault fixed by relabelling a few triangles (PolyCut's and
// Evocube's local moves):
//  - a chart with fewer than four neighbours, a chart pinched at a node, or a chart smaller
//    than min_area: the whole chart takes the neighbouring label it shares the longest border
//    with (among the labels its triangles face on average);
//  - two opposite charts sharing an edge: the triangles of the smaller one at their border (by
//    node) take their best label of another axis;
//  - a corner of valence other than 3: the triangles of one chart at the node take the label,
//    among the others at the node, that leaves the fewest chart borders there without making
//    two opposite labels share an edge (the smallest change first); where none leaves a valid
//    corner, the node's whole ring takes the label of an axis no chart there has.
// A chart that is not a disc because the part has a hole through it (Euler characteristic 0
// or less, no pinch) is left as it is: the polycube map flattens an annulus as well as a disc.
#pragma once
#include <vector>

#include "blocks/methods/boundary_polycube/polycube_validity.h"
#include "frame/frame.h"

namespace hb {

// The faults repair_labelling fixes: labelling_faults without the charts with holes, plus the
// charts smaller than min_area (as TooFewNeighbours, with that reason in the message).
std::vector<LabellingFault> faults_to_repair(const TetMesh &mesh, const std::vector<int> &label, double min_area);

// One round over faults_to_repair. Returns whether a label changed.
bool repair_round(const TetMesh &mesh, const Mat3 &frame, double min_area, std::vector<int> &label);

}  // namespace hb
