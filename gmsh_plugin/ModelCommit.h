// Writing the results into the Gmsh model: with hexahedra, the hex mesh in the user's volume
// (VolumeReplace) or, keeping the tetrahedra, in a new discrete volume beside them; then the
// frame, singular line and block views, hidden so that the mesh shows first. The previous run's
// result is removed first (PreviousRun). The only code that changes the model.
#pragma once

#include "GmshConfig.h"

#include "EngineResults.h"
#include "HexBoundary.h"
#include "ModelInput.h"

class GModel;

namespace hbgmsh {

struct CommitOptions {
  bool createViews = true;
  bool keepTets = false;
  int order = 1;  // > 1: the hex mesh is raised to this order afterwards (Gmsh's SetOrderN)
};

// Called only once everything else (engine, projection, boundary, VTK file) has succeeded.
// b: the hexes' boundary (used when the tetrahedra are replaced).
void commit(GModel *m, const MeshData &d, const Results &r, const HexBoundary &b,
            const CommitOptions &o);

}  // namespace hbgmsh
