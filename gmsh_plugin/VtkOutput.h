// The optional VTK file (option VTKFile): the hexahedra with their block ids or, below the
// blocks stage, the tetrahedra with the frame axes and the singular lines.
#pragma once

#include "GmshConfig.h"

#include <string>

#include "EngineResults.h"
#include "ModelInput.h"

namespace hbgmsh {

// Throws a PluginError when the file cannot be written (run() then leaves the model unchanged).
void writeVtk(const std::string &path, const MeshData &d, const Results &r);

}  // namespace hbgmsh
