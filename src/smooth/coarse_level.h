// One level of the multilevel smoother: a coarser node graph on a subset of the nodes of a
// finer one, and the maps between their frame fields.
//   coarse nodes:  a greedy maximal independent set of the fine edge graph, visited corners
//                  first, then curve, surface and inner nodes, each in ascending index (so the
//                  boundary constraints are kept as densely as independence allows);
//   aggregates:    every fine node belongs to itself when kept, else to its nearest kept
//                  neighbour (Euclidean, ties by index): a kept neighbour always exists;
//   coarse edges:  one per pair of aggregates joined by a fine edge (coarse nodes at most three
//                  fine hops apart), so a connected fine graph gives a connected coarse one.
// The coarse graph is a TetMesh holding only what the smoother reads (points, node_kind,
// node_normal, edges, node_edge_offsets, node_edges): the same objective runs on every level.
#pragma once
#include <vector>

#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct CoarseLevel {
  TetMesh graph;                  // the coarse node graph (see above)
  std::vector<Index> fine_node;   // per coarse node, its fine node
  std::vector<Index> coarse_node; // per fine node, its coarse node, -1 when dropped
};

// Deterministic: the same fine graph always gives the same level. O(edges log edges).
CoarseLevel coarsen(const TetMesh &fine);

// The fine frames of the coarse ones' nodes (injection).
FrameField restrict_field(const CoarseLevel &level, const FrameField &fine);

// The fine field from a coarse one: kept nodes take their coarse frame, fixed nodes (curve,
// corner; surface nodes too when !smooth_surface_nodes) keep `fine_initial` bit for bit, dropped
// nodes take the mean of their kept neighbours (matched through the cube group, weights 1 /
// length), then `sweeps` Jacobi sweeps of the mean over all their neighbours. Surface frames are
// snapped onto their normal (third axis of surface_basis). Deterministic, serial.
FrameField prolong_field(const TetMesh &fine, const CoarseLevel &level, const FrameField &coarse,
                         const FrameField &fine_initial, bool smooth_surface_nodes, int sweeps);

}  // namespace hb
