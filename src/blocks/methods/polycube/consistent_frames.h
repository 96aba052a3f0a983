// Step 1 of the singularity-free block route: one representative per node such that every
// edge's matching (Eq. 1) is the identity, so that the frame axes become three global vector
// fields. Possible exactly when the field has no holonomy: no singular face, and a simply
// connected mesh (otherwise a loop can carry a non-trivial matching).
#pragma once
#include <vector>

#include "field/frame_field.h"
#include "mesh/tet_mesh.h"

namespace hb {

// Rotation matrices (axes as columns) of the aligned representatives; identity for nodes no
// tet uses. Throws Error(NotImplemented) when the mesh has several components or when some
// edge still needs a non-trivial matching after the breadth-first alignment.
std::vector<Mat3> consistent_frames(const TetMesh &mesh, const FrameField &field);

}  // namespace hb
