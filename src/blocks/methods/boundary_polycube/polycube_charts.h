// The fallback's boundary labelling: when no method follows the field's singular lines, the
// domain is still meshed as a polycube (Gregson, Sheffer & Zhang 2011; Livesu et al. 2013).
// Every boundary triangle takes one of the six signed directions of ONE global frame, the one
// the boundary follows best among the field's frames; the connected regions of one label are
// the charts, each of which the polycube map flattens onto a plane of its axis.
//
// The labelling is what makes the polycube valid, so it is cleaned until:
//  - no triangle is labelled with a direction it faces away from (n . d > 0 always);
//  - no chart is smaller than one hex face (an area below hex_size^2 would hold a sliver);
//  - no two opposite labels (+k and -k) meet at a node: they would share the node's u_k and
//    give a block of zero thickness;
//  - no triangle has its three corners on the charts of another axis (it would collapse).
#pragma once
#include <vector>

#include "field/frame_field.h"
#include "frame/frame.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct PolycubeCharts {
  Mat3 frame = Mat3::Identity();   // the global axes (columns) the charts are labelled with
  std::vector<int> tri_label;      // per boundary triangle: 2k for +axis k, 2k+1 for -axis k
  std::vector<Index> tri_chart;    // per boundary triangle: its chart
  std::vector<int> chart_axis;     // per chart: the axis 0..2 it is flattened along
  double aligned_fraction = 0.0;   // boundary area whose normal is within 20 degrees of its label
};

// How the labels are found before the cleaning:
//  - Nearest: each triangle's nearest direction, smoothed by iterated conditional modes;
//  - GraphCut: the graph cut of polycube_graphcut.h (compact charts, borders on features),
//    and after the cleaning the local repair of polycube_repair.h until the validity criteria
//    of polycube_validity.h hold (charts with holes through the part allowed).
enum class ChartLabelling { Nearest, GraphCut };

// Throws Error(NotImplemented) when the cleaning does not converge or (GraphCut) the repair
// leaves validity faults; the message names the first.
PolycubeCharts label_polycube_charts(const TetMesh &mesh, const FrameField &field, double hex_size,
                                     ChartLabelling how = ChartLabelling::Nearest);

}  // namespace hb
