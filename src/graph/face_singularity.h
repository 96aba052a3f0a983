// Section 4.1, first step: which faces of the tet mesh a singular line crosses.
// A face is singular when the matchings of Eq. 1 composed around its three edges (its
// holonomy, an element of G) are not the identity. A quarter turn is a proper singularity:
// valence 3 or 5 by the turn's sense about the face normal (Proposition 2); a half turn or a
// 120 degree turn is improper (no hex mesh can follow it).
#pragma once
#include <cstdint>
#include <vector>

#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

enum class FaceType : int8_t { Regular = 0, Valence3 = 3, Valence5 = 5, Improper = -1 };

struct FaceSingularities {
  std::vector<FaceType> type;  // per mesh face
  std::vector<int> holonomy;   // per mesh face, index in cube_group()
  std::vector<Index> edge_match;  // per edge (i<j): g with q_j g closest to q_i
};

FaceSingularities find_singular_faces(const TetMesh &mesh, const FrameField &field, int num_threads);

// |cos| of the angle between a proper singular face's quarter-turn axis (in world coordinates)
// and the face's normal; 0 for regular and improper faces. The face's valence is the side of
// the face the axis points to: near 0 the line runs (nearly) in the face's plane and the face
// does not decide it (a line's valence flips where its tangent turns across the axis).
double face_axis_alignment(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs, Index f);

// Where the singular line crosses singular face f: the zero of the linearly interpolated
// cross field (the frames projected onto the plane orthogonal to the line, the paper's
// approach), the centroid when that is ill-conditioned.
Vec3 face_crossing_point(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs, Index f);

}  // namespace hb
