// Writing the results into the Gmsh model: the frame and singular line views and, with
// hexahedra, a new discrete volume that owns its nodes. The only code that changes the model.
#pragma once

#include "GmshConfig.h"

#include "EngineResults.h"
#include "ModelInput.h"

class GModel;

namespace hbgmsh {

// Called only once everything else (engine, projection, VTK file) has succeeded.
void commit(GModel *m, const MeshData &d, const Results &r, bool createViews, bool keepTets);

}  // namespace hbgmsh
