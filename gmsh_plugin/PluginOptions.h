// The plugin's options (Gmsh's StringXNumber / StringXString tables) and how they become the
// engine's hb_params.
#pragma once

#include "GmshConfig.h"

#include <cstdint>

#include "HexBlocksAbi.h"
#include "Plugin.h"

namespace hbgmsh {

enum NumberOption {
  OPT_STAGE,
  OPT_INIT_METHOD,
  OPT_FEATURE_ANGLE,
  OPT_SMOOTH_ITERATIONS,
  OPT_HEX_SIZE,
  OPT_INTERVALS_PER_TURN,
  OPT_NUM_THREADS,
  OPT_CREATE_VIEWS,
  OPT_KEEP_TETS,
  OPT_VOLUME_TAG,
  OPT_PROJECT_ON_CAD,
  OPT_EXIT_ON_ERROR,
  OPT_BLOCK_METHOD,
  OPT_NUMBER_COUNT
};
enum StringOption { OPT_VTK_FILE, OPT_STRING_COUNT };

// Values persist between runs (Gmsh's plugin idiom: the "def" field is the current value).
extern StringXNumber HexBlocksOptions_Number[OPT_NUMBER_COUNT];
extern StringXString HexBlocksOptions_String[OPT_STRING_COUNT];

// Plugin-side options: integers in a range, checked before anything runs.
int64_t integerOption(NumberOption opt, int64_t lo, int64_t hi);

// Sets the engine's parameters from the options; the engine checks its own ranges, and a value
// it refuses is a PluginError naming the option and the engine's message.
void setEngineParameters(hb_context *ctx, int numThreads);

}  // namespace hbgmsh
