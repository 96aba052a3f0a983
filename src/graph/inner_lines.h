// Section 4.1, second step: singular tets, singular points and the inner singular lines.
#pragma once
#include "graph/face_singularity.h"
#include "graph/singularity_graph.h"

namespace hb {

// Tets by their number of singular faces: 2, a line passes through; 3 or 4, a singular point
// (face-adjacent such tets form one point, grown across improper faces); 1, a line ends inside
// the volume. Counts the improper faces outside the points (graph.num_improper_faces) and
// inside them. A chain whose faces change valence is split at the turn (num_turning_points). Lines are chained
// face to face through the 2-face tets, from a point or the boundary to a point or the
// boundary, or closed; their polyline runs through the face crossing points.
void build_inner_lines(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs,
                       SingularityGraph &graph, const Progress &progress);

// Laplacian smoothing of each polyline with its end points fixed (the paper's post-process).
void smooth_polylines(SingularityGraph &graph, int iterations);

}  // namespace hb
