// Private to src/mesh/: the steps build_tet_mesh() is made of, each in its own file, and the
// small geometric helpers they share. Nothing outside src/mesh/ should include this.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {
namespace detail {

// Maps a step's own 0..1 progress onto [lo, hi] of the stage, so that build_tet_mesh() reports
// one monotone fraction although it runs two halves that can also be called separately.
struct ProgressSpan {
  const Progress &progress;
  double lo, hi;
  void report(double f, const char *message) const { progress.report(lo + (hi - lo) * f, message); }
};

// validate_input.cpp: sizes, finiteness, indices, repeated nodes, zero volume; copies points
// and tets, reorients inverted tets (counted in num_reoriented).
void validate_and_copy(const MeshInput &input, TetMesh &mesh, int threads);

// boundary_slivers.cpp: removes the flat tets (input numbers, ascending) that lie between two
// boundary faces and whose removal keeps the boundary manifold, also those that become such as
// others go; fills removed_tets and sliver_faces. Any other flat tet fails with MeshDegenerate
// and why_flat(tet) (its nodes and relative volume).
void remove_boundary_slivers(TetMesh &mesh, const std::vector<Index> &flat,
                             const std::function<std::string(Index)> &why_flat);
// The removed sliver (index into sliver_faces) that had the face {a, b, c} on the boundary
// (former) or exposed it (!former); -1 if none.
Index sliver_with_face(const TetMesh &mesh, Index a, Index b, Index c, bool former);

// build_edges.cpp: edges, node_edge_offsets, node_edges.
void build_edges(TetMesh &mesh, int threads);

// build_faces.cpp: faces, face_tets, tet_faces (MeshNonManifold for a face in > 2 tets), then
// face_edges (needs the edges).
void build_faces(TetMesh &mesh, int threads);

// build_boundary.cpp: boundary_faces, boundary_tris (outward), edge_boundary_tris,
// node_btri_offsets/node_btris, and the manifold checks of the boundary surface.
void build_boundary(TetMesh &mesh);

// fold_check.cpp: after reorientation, no inner face with both tets on one side and the tets'
// volume equal to the boundary's (MeshDegenerate with the place otherwise).
void check_folds(const TetMesh &mesh);

// build_topology.cpp: connected components through faces; the whole first half.
int count_components(const TetMesh &mesh);
TetMesh build_topology_impl(const MeshInput &input, const ProgressSpan &span, int threads);

// classify_features.cpp: the whole second half.
void classify_features_impl(TetMesh &mesh, const MeshInput &input, const Params &params,
                            const ProgressSpan &span);

// derive_surfaces.cpp: dihedral-angle flood fill of the boundary triangles.
void derive_surfaces(TetMesh &mesh, double feature_angle_deg);
// Unit outward normal per boundary triangle (zero for a zero-area one).
std::vector<Vec3> unit_tri_normals(const TetMesh &mesh);

// cad_surfaces.cpp: sizes, ranges and indices of the classification arrays (Classification).
void check_classification_arrays(const TetMesh &mesh, const MeshInput &input);

// cad_surfaces.cpp: surfaces from input.tri/tri_tag, or from node tags; returns false when the
// node tags leave some triangle undecided (the caller then derives the surfaces).
bool cad_surfaces(TetMesh &mesh, const MeshInput &input, double feature_angle_deg);

// build_curves.cpp: curves from input.seg (cad) or as chains of the edges between different
// surfaces split at corners (derived); fills edge_curve, curve_cad_tag, node_curve,
// corner_nodes, node_kind, node_surface and checks them against input.node_dim. Returns the
// direction of every curve edge along its curve: +1 from edges[e][0] to edges[e][1], -1 the
// other way, 0 for non-curve edges (consistent along each chain).
std::vector<int8_t> build_curves_and_kinds(TetMesh &mesh, const MeshInput &input);

// surface_normals.cpp: node_normal, node_tangent, node_side_normals, node_sharp_corner.
void compute_normals_and_tangents(TetMesh &mesh, const std::vector<int8_t> &edge_dir);

// boundary_distance.cpp: boundary_distance.
void compute_boundary_distance(TetMesh &mesh, int threads);

// ---- helpers
std::string node_list(std::initializer_list<Index> nodes);  // "(a, b, c)"

// Twice the area times the unit normal of triangle (a, b, c), counter-clockwise = outward.
inline Vec3 area_normal(const TetMesh &m, const std::array<Index, 3> &t) {
  const Vec3 &a = m.points[t[0]];
  return (m.points[t[1]] - a).cross(m.points[t[2]] - a);
}

// Squared distance from p to the closest point of triangle (a, b, c) (exact, handles
// degenerate triangles through the edge/vertex regions).
double point_triangle_distance2(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c);

}  // namespace detail
}  // namespace hb
