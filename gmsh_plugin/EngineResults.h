// What the plugin keeps of an engine run: every result array copied out of the context (its
// arrays die with it) and checked, so that nothing later depends on the engine.
#pragma once

#include "GmshConfig.h"

#include <cstdint>
#include <string>
#include <vector>

#include "CadProjection.h"
#include "HexBlocksAbi.h"

namespace hbgmsh {

struct Results {
  int stagesDone = 0;                  // plugin numbering: 1 field ... 4 blocks
  std::string framesStage;             // "field" or "smooth"
  std::vector<double> frames;          // 4 per node
  bool haveGraph = false;
  std::vector<int64_t> lineOffsets;
  std::vector<double> lineXyz;
  std::vector<int32_t> lineValence;
  bool haveHexes = false;
  std::vector<double> hexXyz;
  std::vector<int64_t> hexes;
  std::vector<int32_t> hexBlock;
  std::vector<int32_t> hexClass;       // HB_ARRAY_HEX_NODE_CLASS
  std::vector<int32_t> hexEntity;      // HB_ARRAY_HEX_NODE_ENTITY; empty from an older library
  std::vector<int32_t> hexVolume;      // HB_ARRAY_HEX_VOLUME: the volume tag of each hex (the
                                       // tags the plugin gave); empty from an older library
  std::vector<CadNode> hexOnCad;       // per hex node, the CAD entity it was projected onto
};

// Logs the engine's counters, times and energies of the stages that ran (r.stagesDone) and,
// when the blocks stage ran, the block structure (blocks, block faces / edges / vertices) and
// the hexahedra's scaled Jacobian in one line.
void logResults(const hb_context *ctx, int stagesDone);

// Copies the arrays of the stages that ran (r.stagesDone) into r and checks their shapes;
// numNodes: nodes of the tet mesh. An inconsistent array is a PluginError.
void copyResults(const hb_context *ctx, int64_t numNodes, Results &r);

}  // namespace hbgmsh
