// Step 2: the polycube map. Per tet, the mean of its nodes' aligned frames gives three target
// gradients a_1, a_2, a_3; each coordinate u_k solves the P1 least-squares problem
//   min sum_t vol_t |grad u_k - a_k(t)|^2
// under the constraint that u_k is constant on every boundary surface aligned with axis k.
// The constraint is imposed by giving all nodes of such a surface ONE unknown (variable
// elimination), which makes every boundary surface planar in parameter space: the image of
// the mesh is a union of axis-aligned boxes. Parameter units are physical lengths.
#pragma once
#include <array>
#include <vector>

#include "frame/frame.h"  // Mat3
#include "mesh/tet_mesh.h"

namespace hb {

struct PolycubeMap {
  std::vector<Vec3> uvw;          // per node (0 for nodes no tet uses)
  std::vector<int> chart_axis;    // per chart (boundary surface): the axis (0..2) it is flattened along
  // Per axis k, the sorted distinct values of u_k over the charts aligned with k (after
  // merging values closer than the tolerance): the block planes.
  std::array<std::vector<double>, 3> planes;
};

// frames: consistent_frames(). merge_tolerance: surfaces of one axis whose values differ by
// less than this are put on the same plane (a second solve makes that exact). Where the least
// squares fold, the foldover-free map untangles them.
// Throws Error(NotImplemented) when a surface is aligned with no frame axis within 20 degrees
// or when the map still folds (a tet with non-positive parametric volume).
PolycubeMap compute_polycube_map(const TetMesh &mesh, const std::vector<Mat3> &frames, double merge_tolerance);

// What the fallback adds to the least squares before the fold check.
struct PolycubeRelaxation {
  // Local/global rounds (as rigid as possible): each tet's target axes become the rotation
  // nearest its Jacobian (polar decomposition), then the coordinates are solved again. A
  // map that must bend far from the frame (a dodecahedron flattened onto a cube) spreads the
  // bending instead of folding where the charts force it.
  int rigid_iterations = 0;
  // Where the map folds, its inner nodes (and chart nodes within their charts' planes) are
  // moved by the foldover-free map (foldover_free_map.h), which keeps every plane.
  bool foldover_free = false;
  // Nodes move to turn inverted tets right side up (param_untangle.h), where the
  // foldover-free map leaves some.
  bool untangle = false;
  // When the map still folds: filled with the tets not positive (before the throw), if set.
  std::vector<Index> *folded_tets = nullptr;
};

// The same map on any charts of the boundary (the fallback's labelling, polycube_charts.h):
// tri_chart per boundary triangle, chart_axis per chart (-1: unconstrained). The CAD-surface
// version above is this one with the surfaces as charts and foldover_free set.
PolycubeMap compute_polycube_map(const TetMesh &mesh, const std::vector<Mat3> &frames,
                                 const std::vector<Index> &tri_chart, const std::vector<int> &chart_axis,
                                 double merge_tolerance, const PolycubeRelaxation &relax);

}  // namespace hb
