// Sections 4.2 and 4.3: boundary singular lines. From every boundary singular point, along
// each of its 3 or 5 separatrix directions, the surface cross field is integrated by RK4
// triangle by triangle. A line stops when it comes within the reconnection distance of another
// boundary singular point or a CAD corner (lines found from both ends are then blended into
// one, so the result does not depend on the order), crosses feature curves onto the next
// surface, and stops where it would run along a curve.
#pragma once
#include "graph/face_singularity.h"
#include "graph/singularity_graph.h"

namespace hb {

// The hex size the graph and blocks work with: params.hex_size, or the mean tet edge length
// (hexes about as fine as the tets the user chose).
double effective_hex_size(const TetMesh &mesh, const Params &params);

void build_boundary_lines(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs,
                          const Params &params, SingularityGraph &graph, const Progress &progress);

}  // namespace hb
