// Consistency of a CAD classification with its tet mesh, before it reaches the engine.
#pragma once
#include "input_mesh.h"

namespace hbcli {

// Keeps the triangles that are boundary faces of the tets (drops interfaces between input
// volumes). If the boundary is then not covered exactly once, drops the whole
// classification and adds a warning: the engine then derives features from the angles.
void reconcile_classification(TetInput &m);

// Drops the classification (node dims/tags, triangles, segments).
void drop_classification(TetInput &m);

}  // namespace hbcli
