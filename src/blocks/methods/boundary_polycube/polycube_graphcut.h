// The polycube labelling as a graph cut (Livesu, Vining, Sheffer, Gregson & Scateni, PolyCut,
// 2013): each boundary triangle takes one of the six signed axes of a frame, minimising
//   E(l) = sum_t area_t (1 - n_t . d(l_t))  +  compactness * length_scale * sum_(t,s) len_ts w_ts V(l_t, l_s)
// over the pairs of triangles sharing an edge, where
//  - d(l) is label l's direction (2k: +axis k, 2k+1: -axis k); a label the triangle faces away
//    from (n . d <= 0) costs 2 area_t more, so that it is taken only where its neighbours force it;
//  - V(a, b) = 0 for a = b, 1 for labels of two axes, 2 for opposite labels (a metric: every
//    expansion move is a submodular binary problem);
//  - w_ts = feature_factor on a feature edge (a CAD curve, or a dihedral angle over 30 degrees),
//    1 elsewhere: chart borders are cheaper along features.
// Minimised by alpha-expansion (Boykov, Veksler & Zabih 2001) over the six labels, each move a
// Boykov-Kolmogorov max-flow (Boost.Graph), from the labels of the nearest direction.
#pragma once
#include <vector>

#include "frame/frame.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct GraphCutWeights {
  double compactness = 0.25;    // border cost per unit border length, in units of length_scale
  double feature_factor = 0.1;  // the border cost's factor on feature edges
  int max_cycles = 6;           // sweeps over the six labels
};

// frame: the axes (columns). length_scale: the hex size (a border as long as one hex costs
// about as much as one hex face's misalignment). Returns a label per boundary triangle.
std::vector<int> graphcut_labels(const TetMesh &mesh, const Mat3 &frame, double length_scale,
                                 const GraphCutWeights &weights = {});

// E(l) above (for tests and for keeping the better of two labellings).
double graphcut_energy(const TetMesh &mesh, const Mat3 &frame, double length_scale, const GraphCutWeights &weights,
                       const std::vector<int> &label);

}  // namespace hb
