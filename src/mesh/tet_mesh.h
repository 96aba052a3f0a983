// A validated tetrahedral mesh with its topology and its boundary features (surfaces, curves,
// corners). Built once by build_tet_mesh(); read-only for every later stage.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of Vec3
#include <array>
#include <cstdint>
#include <vector>

#include "core/params.h"
#include "core/small_types.h"
#include "core/progress.h"
#include "mesh/mesh_input.h"

namespace hb {

enum class NodeKind : int8_t { Inner = 0, Surface = 1, Curve = 2, Corner = 3 };

struct TetMesh {
  // ---- geometry
  std::vector<Vec3> points;
  std::vector<std::array<Index, 4>> tets;  // all positively oriented after build
  Index num_reoriented = 0;                // input tets that had negative volume
  Index num_unused_nodes = 0;              // input nodes referenced by no tet (kept, Inner)
  // Zero-volume input tets between two boundary faces, removed (boundary_slivers.cpp): their
  // input numbers, ascending (tets keeps the input order of the others), and per removed tet
  // its two former boundary faces then the two faces it exposed (sorted node triples).
  std::vector<Index> removed_tets;
  std::vector<std::array<std::array<Index, 3>, 4>> sliver_faces;
  int num_components = 0;                  // connected components (through faces)
  // Per tet, the tag of the volume it belongs to (hb_set_tet_volumes); empty: one volume.
  // Faces between tets of different tags are interfaces: inner faces that blocks never cross.
  std::vector<int32_t> tet_volume;
  int num_volumes = 1;                     // distinct tags of tet_volume
  double mean_edge_length = 0.0;
  double bbox_diagonal = 0.0;

  // ---- topology
  std::vector<std::array<Index, 2>> edges;        // (i, j) with i < j, sorted
  std::vector<Index> node_edge_offsets;           // CSR, size num_nodes+1
  std::vector<Index> node_edges;                  // edge ids incident to each node, ascending
  std::vector<std::array<Index, 3>> faces;        // sorted node triples, sorted
  std::vector<std::array<Index, 3>> face_edges;   // edges (a,b), (b,c), (a,c) of sorted face (a,b,c)
  std::vector<std::array<Index, 2>> face_tets;    // the 1 or 2 tets of each face, -1 if none
  std::vector<std::array<Index, 4>> tet_faces;    // face opposite local vertex k

  // ---- boundary
  std::vector<Index> boundary_faces;              // face ids with one tet
  std::vector<std::array<Index, 3>> boundary_tris;// same order, oriented with outward normal
  std::vector<Index> boundary_tri_surface;        // surface id (0..num_surfaces-1) per boundary tri
  std::vector<int32_t> surface_cad_tag;           // CAD tag per surface id (= id when derived)
  // Boundary adjacency (added): per mesh edge, the two boundary triangles (indices into
  // boundary_tris) along it, {-1,-1} for an inner edge; per node, its boundary triangles (CSR).
  std::vector<std::array<Index, 2>> edge_boundary_tris;
  std::vector<Index> node_btri_offsets;           // CSR, size num_nodes+1
  std::vector<Index> node_btris;                  // boundary triangles around each node, ascending

  // ---- features
  std::vector<NodeKind> node_kind;                // per node
  std::vector<Index> node_surface;                // surface id of Surface nodes, -1 otherwise
  std::vector<Index> edge_curve;                  // curve id per mesh edge, -1 if not a feature edge
  std::vector<int32_t> curve_cad_tag;             // CAD tag per curve id
  std::vector<Index> node_curve;                  // (added) curve id of Curve nodes, -1 otherwise
  std::vector<Index> corner_nodes;                // (added) the Corner nodes, ascending
  // (added) per node, 1 at a Corner node that is a geometric corner (curves meeting at an angle,
  // not a tangent fillet end or a meeting of smooth seams); 0 elsewhere.
  std::vector<char> node_sharp_corner;
  int num_surfaces = 0, num_curves = 0, num_corners = 0;
  std::vector<Vec3> node_normal;    // Surface nodes: unit, area-weighted over triangles of its own
                                    // surface; other nodes: zero
  std::vector<Vec3> node_tangent;   // Curve nodes: unit tangent of its curve; others zero
  // Curve nodes: the unit normals of the two surfaces meeting there (area-weighted over each
  // side's triangles around the node); zero elsewhere.
  std::vector<std::array<Vec3, 2>> node_side_normals;
  std::vector<double> boundary_distance;  // per node, distance to the boundary surface (0 on it)

  Index num_nodes() const { return Index(points.size()); }
  Index num_tets() const { return Index(tets.size()); }
  Index num_edges() const { return Index(edges.size()); }
  Index num_faces() const { return Index(faces.size()); }
  bool is_boundary_node(Index v) const { return node_kind[v] != NodeKind::Inner; }
  // (added) Edge id of the edge {a, b} (any order), -1 if absent. O(log degree).
  Index find_edge(Index a, Index b) const;
  // (added) Face id of the face {a, b, c} (any order), -1 if absent. O(log faces).
  Index find_face(Index a, Index b, Index c) const;
};

// Validates the input (status and offending element on failure: MeshEmpty, MeshNonFinite,
// MeshIndex, MeshDegenerate, MeshNonManifold, Classification), reorients inverted tets, builds
// topology and features. Without classification, surfaces come from the dihedral-angle threshold
// params.feature_angle_deg, curves are chains of feature edges and corners are nodes whose number
// of incident feature edges is not 2.
TetMesh build_tet_mesh(const MeshInput &input, const Params &params, const Progress &progress);

// The two halves of build_tet_mesh, so that a new classification or feature angle only redoes
// the second: geometry + topology + boundary (everything above "features"), then the features
// (surfaces, curves, corners, normals, tangents, side normals, boundary distance).
TetMesh build_topology(const MeshInput &input, const Progress &progress);
void classify_features(TetMesh &mesh, const MeshInput &input, const Params &params,
                       const Progress &progress);
// (added) build_topology with an explicit OpenMP thread count (0: all cores); the two-argument
// form uses all cores. Results do not depend on the thread count.
TetMesh build_topology(const MeshInput &input, const Progress &progress, int num_threads);

}  // namespace hb
