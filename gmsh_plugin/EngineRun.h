// Running the engine through the C ABI: a context with the options as parameters, the mesh
// input, then the stages one by one up to the one asked for, with their progress on Gmsh's
// meters; every result is copied out before the context goes.
#pragma once

#include "GmshConfig.h"

#include <functional>

#include "EngineResults.h"
#include "ModelInput.h"

namespace hbgmsh {

// Called with the context still alive once the hexes are copied into the results: the step
// that moves their boundary onto the CAD, which may hand the new positions back to the engine
// (hb_refit_hex_nodes) for the nodes inside to follow.
using HexFinish = std::function<void(hb_context *ctx, Results &r)>;

// stageWanted: 1 field ... 4 blocks. A stage that fails (HB_ERR_NOT_IMPLEMENTED too: what was
// asked for cannot be made), or Ctrl-C while a SigintCancel is alive, is a PluginError.
Results runEngine(const MeshData &d, int stageWanted, int numThreads, const HexFinish &finish = nullptr);

}  // namespace hbgmsh
