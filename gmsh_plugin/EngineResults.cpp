// See EngineResults.h.
#include "EngineResults.h"

#include <algorithm>
#include <cmath>

#include "GmshMessage.h"
#include "PluginError.h"

namespace hbgmsh {

namespace {

template <class T>
using ArrayGetter = hb_status (*)(const hb_context *, hb_array, const T **, int64_t *);

template <class T>
std::vector<T> copyArray(const hb_context *ctx, ArrayGetter<T> get, hb_array key, const char *name)
{
  const T *data = nullptr;
  int64_t count = 0;
  check(ctx, get(ctx, key, &data, &count), name);
  if(count < 0 || (count > 0 && !data))
    throw PluginError(format("%s returned an invalid array (count %lld)", name, (long long)count));
  return std::vector<T>(data, data + count);
}

// One log line: a result logged once `stage` stages have run (0: the mesh input alone), read as
// an integer or a double.
struct ResultLine {
  int stage;
  bool integer;
  hb_result key;
  const char *label;
};
const ResultLine kResultLines[] = {
  {0, true, HB_RESULT_NUM_SURFACES, "surfaces"},
  {0, true, HB_RESULT_NUM_CURVES, "curves"},
  {0, true, HB_RESULT_NUM_CORNERS, "corners"},
  {0, true, HB_RESULT_NUM_REORIENTED_TETS, "reoriented tetrahedra"},
  {1, false, HB_RESULT_ENERGY_INIT, "energy after initialisation"},
  {1, false, HB_RESULT_SECONDS_FIELD, "seconds (field)"},
  {2, false, HB_RESULT_ENERGY_SMOOTH, "energy after smoothing"},
  {2, true, HB_RESULT_SMOOTH_ITERATIONS, "smoothing iterations"},
  {2, false, HB_RESULT_SECONDS_SMOOTH, "seconds (smooth)"},
  {3, true, HB_RESULT_NUM_LINES, "inner singular lines"},
  {3, true, HB_RESULT_NUM_LINES_VALENCE3, "valence-3 lines"},
  {3, true, HB_RESULT_NUM_LINES_VALENCE5, "valence-5 lines"},
  {3, true, HB_RESULT_NUM_IMPROPER_FACES, "improper singular faces"},
  {3, true, HB_RESULT_NUM_DANGLING_ENDS, "dangling line ends"},
  {4, true, HB_RESULT_NUM_BLOCKS, "blocks"},
  {4, true, HB_RESULT_NUM_HEXES, "hexahedra"},
  {4, false, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, "min scaled Jacobian"},
  {4, false, HB_RESULT_HEX_MEAN_SCALED_JACOBIAN, "mean scaled Jacobian"},
};

// After a successful blocks stage, the block structure in one line: what a user compares with
// the model (how many blocks, how they share faces, edges and corners) and the hexahedra's
// quality. Left out when the library lacks one of the counts (an older one).
void logBlockStructure(const hb_context *ctx)
{
  int64_t blocks = 0, faces = 0, edges = 0, vertices = 0, hexes = 0;
  double minSJ = 0., meanSJ = 0.;
  if(hb_get_result_int(ctx, HB_RESULT_NUM_BLOCKS, &blocks) != HB_OK ||
     hb_get_result_int(ctx, HB_RESULT_NUM_BLOCK_FACES, &faces) != HB_OK ||
     hb_get_result_int(ctx, HB_RESULT_NUM_BLOCK_EDGES, &edges) != HB_OK ||
     hb_get_result_int(ctx, HB_RESULT_NUM_BLOCK_VERTICES, &vertices) != HB_OK ||
     hb_get_result_int(ctx, HB_RESULT_NUM_HEXES, &hexes) != HB_OK ||
     hb_get_result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN, &minSJ) != HB_OK ||
     hb_get_result_double(ctx, HB_RESULT_HEX_MEAN_SCALED_JACOBIAN, &meanSJ) != HB_OK)
    return;
  int64_t method = 0;
  const char *how = hb_get_result_int(ctx, HB_RESULT_BLOCK_METHOD, &method) == HB_OK ?
                      hb_block_method_name(int(method)) : "unknown";
  Msg::Info("HexBlocks: block structure (%s): %lld blocks, %lld block faces, %lld block edges, "
            "%lld block vertices; %lld hexahedra, scaled Jacobian min %.4f mean %.4f",
            how, (long long)blocks, (long long)faces, (long long)edges, (long long)vertices,
            (long long)hexes, minSJ, meanSJ);
  if(method == HB_BLOCKS_BOUNDARY_POLYCUBE)
    Msg::Warning("HexBlocks: no method turned the frame field's singularity graph into blocks; "
                 "the blocks are the boundary polycube fallback's, which do not follow the field's "
                 "inner singular lines");
}

}  // namespace

void logResults(const hb_context *ctx, int stagesDone)
{
  // A result the context does not have (an older library) is left out.
  for(const ResultLine &l : kResultLines) {
    if(stagesDone < l.stage) continue;
    int64_t i = 0;
    double x = 0.;
    if(l.integer && hb_get_result_int(ctx, l.key, &i) == HB_OK)
      Msg::Info("HexBlocks:   %s: %lld", l.label, (long long)i);
    else if(!l.integer && hb_get_result_double(ctx, l.key, &x) == HB_OK)
      Msg::Info("HexBlocks:   %s: %g", l.label, x);
  }
  if(stagesDone >= 4) logBlockStructure(ctx);
}

void copyResults(const hb_context *ctx, int64_t numNodes, Results &r)
{
  if(r.stagesDone >= 1) {
    r.frames = copyArray<double>(ctx, hb_get_array_double, HB_ARRAY_FRAMES, "frames");
    if((int64_t)r.frames.size() != 4 * numNodes)
      throw PluginError(format("the engine returned %zu frame values for %lld nodes",
                               r.frames.size(), (long long)numNodes));
    r.framesStage = r.stagesDone >= 2 ? "smooth" : "field";
  }
  if(r.stagesDone >= 3) {
    r.lineOffsets =
      copyArray<int64_t>(ctx, hb_get_array_int64, HB_ARRAY_LINE_OFFSETS, "line offsets");
    r.lineXyz = copyArray<double>(ctx, hb_get_array_double, HB_ARRAY_LINE_XYZ, "line xyz");
    r.lineValence =
      copyArray<int32_t>(ctx, hb_get_array_int32, HB_ARRAY_LINE_VALENCE, "line valence");
    const std::size_t L = r.lineOffsets.empty() ? 0 : r.lineOffsets.size() - 1;
    bool ok = !r.lineOffsets.empty() && r.lineOffsets[0] == 0 && r.lineValence.size() == L &&
              r.lineXyz.size() == 3 * (std::size_t)std::max<int64_t>(0, r.lineOffsets.back());
    for(std::size_t l = 0; ok && l < L; l++) ok = r.lineOffsets[l] <= r.lineOffsets[l + 1];
    if(!ok) throw PluginError("the engine returned inconsistent singular line arrays");
    r.haveGraph = true;
  }
  if(r.stagesDone >= 4) {
    r.hexXyz = copyArray<double>(ctx, hb_get_array_double, HB_ARRAY_HEX_NODE_XYZ, "hex nodes");
    r.hexes = copyArray<int64_t>(ctx, hb_get_array_int64, HB_ARRAY_HEXES, "hexahedra");
    r.hexBlock = copyArray<int32_t>(ctx, hb_get_array_int32, HB_ARRAY_HEX_BLOCK, "hex blocks");
    r.hexClass =
      copyArray<int32_t>(ctx, hb_get_array_int32, HB_ARRAY_HEX_NODE_CLASS, "hex node classes");
    // A library without the key (an older 0.1.0) gives no entities: no projection then.
    const int32_t *entity = nullptr;
    int64_t count = 0;
    const hb_status es = hb_get_array_int32(ctx, HB_ARRAY_HEX_NODE_ENTITY, &entity, &count);
    if(es == HB_OK && count > 0 && entity) r.hexEntity.assign(entity, entity + count);
    else if(es != HB_ERR_UNKNOWN_KEY) check(ctx, es, "hex node entities");
    const int32_t *volume = nullptr;
    const hb_status vs = hb_get_array_int32(ctx, HB_ARRAY_HEX_VOLUME, &volume, &count);
    if(vs == HB_OK && count > 0 && volume) r.hexVolume.assign(volume, volume + count);
    else if(vs != HB_ERR_UNKNOWN_KEY) check(ctx, vs, "hex volumes");
    const int64_t m = (int64_t)(r.hexXyz.size() / 3), h = (int64_t)(r.hexes.size() / 8);
    bool ok = r.hexXyz.size() % 3 == 0 && r.hexes.size() % 8 == 0 &&
              (int64_t)r.hexBlock.size() == h && h > 0 && (int64_t)r.hexClass.size() == m &&
              (r.hexEntity.empty() || (int64_t)r.hexEntity.size() == m) &&
              (r.hexVolume.empty() || (int64_t)r.hexVolume.size() == h);
    for(int64_t v : r.hexes) ok = ok && v >= 0 && v < m;
    for(double x : r.hexXyz) ok = ok && std::isfinite(x);
    if(!ok) throw PluginError("the engine returned inconsistent hexahedron arrays");
    r.haveHexes = true;
  }
}

}  // namespace hbgmsh
