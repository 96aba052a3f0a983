// See EngineRun.h.
#include "EngineRun.h"

#include <memory>

#include "GmshMessage.h"
#include "PluginError.h"
#include "PluginOptions.h"
#include "ProgressAndCancel.h"

namespace hbgmsh {

namespace {

struct ContextDeleter {
  void operator()(hb_context *ctx) const { hb_destroy(ctx); }
};
using ContextPtr = std::unique_ptr<hb_context, ContextDeleter>;

// Runs one stage; a stage the engine cannot do for this model is a failure with advice, since
// the result asked for (the hex mesh, by default) cannot be made.
void runStage(hb_context *ctx, hb_status (*stage)(hb_context *), hb_stage id, const char *call,
              ProgressState &ps, bool lastWanted)
{
  Msg::Info("HexBlocks: %s stage...", hb_stage_name(id));
  ps.lastPercent = -1;
  Msg::StartProgressMeter(100);
  const hb_status status = stage(ctx);
  Msg::StopProgressMeter();
  if(status == HB_ERR_CANCELLED && sigintSeen())
    throw PluginError(format("cancelled by Ctrl-C (SIGINT) during the %s stage", hb_stage_name(id)));
  if(status == HB_ERR_NOT_IMPLEMENTED) {
    const char *detail = hb_last_error(ctx);
    // A method the user forced that does not fit is theirs to drop; otherwise the tets are.
    int64_t method = 0;
    const bool forced = id == HB_STAGE_BLOCKS &&
                        hb_get_param_int(ctx, HB_PARAM_BLOCK_METHOD, &method) == HB_OK && method != 0;
    throw PluginError(format(
      "no %s: the %s stage is not implemented for this model in this version of HexBlocks; %s "
      "(the engine says: %s)",
      lastWanted && id == HB_STAGE_BLOCKS ? "hexahedral mesh" : "result", hb_stage_name(id),
      forced ? "the forced BlockMethod does not fit it: try BlockMethod = 0 (auto)" :
               "try a finer tet mesh (Mesh.MeshSizeMax), another FeatureAngle, or a lower Stage "
               "to look at the frame field and its singular lines",
      (detail && *detail) ? detail : "no details"));
  }
  check(ctx, status, call);
}

}  // namespace

Results runEngine(const MeshData &d, int stageWanted, int numThreads, const HexFinish &finish)
{
  Results r;
  hb_context *raw = nullptr;
  check(nullptr, hb_create(&raw), "hb_create");
  ContextPtr ctx(raw);
  ProgressState ps;
  setProgressCallback(ctx.get(), ps);
  setEngineParameters(ctx.get(), numThreads);

  const int64_t n = (int64_t)(d.xyz.size() / 3), nt = (int64_t)(d.tets.size() / 4);
  check(ctx.get(), hb_set_mesh(ctx.get(), n, d.xyz.data(), nt, d.tets.data()), "hb_set_mesh");
  if(d.classified) {
    check(ctx.get(), hb_set_node_classification(ctx.get(), d.dim.data(), d.tag.data()),
          "hb_set_node_classification");
    check(ctx.get(),
          hb_set_boundary_triangles(ctx.get(), (int64_t)d.triTag.size(), d.tri.data(),
                                    d.triTag.data()),
          "hb_set_boundary_triangles");
    if(!d.segTag.empty())
      check(ctx.get(),
            hb_set_feature_segments(ctx.get(), (int64_t)d.segTag.size(), d.seg.data(),
                                    d.segTag.data()),
            "hb_set_feature_segments");
  }
  if(d.regions.size() > 1)
    check(ctx.get(), hb_set_tet_volumes(ctx.get(), d.tetRegion.data()), "hb_set_tet_volumes");
  Msg::Info("HexBlocks: %lld nodes, %lld tetrahedra in %zu volume%s, %zu boundary triangles%s",
            (long long)n, (long long)nt, d.regions.size(), d.regions.size() > 1 ? "s" : "",
            d.numBoundaryFaces, d.classified ? " (CAD-classified)" : "");
  // Flat slivers between boundary faces (common in Gmsh's meshes) are dropped by hb_set_mesh: the
  // engine then works on fewer tets than the model has, which the user is told, as the CLI does.
  int64_t slivers = 0;
  if(hb_get_result_int(ctx.get(), HB_RESULT_NUM_REMOVED_SLIVERS, &slivers) == HB_OK && slivers > 0)
    Msg::Warning("HexBlocks: %lld zero-volume tets between boundary faces (flat slivers from the "
                 "mesher) were removed", (long long)slivers);

  struct StageCall {
    hb_status (*fn)(hb_context *);
    hb_stage id;
    const char *call;
  };
  const StageCall stages[4] = {{hb_init_field, HB_STAGE_FIELD, "hb_init_field"},
                               {hb_smooth, HB_STAGE_SMOOTH, "hb_smooth"},
                               {hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph"},
                               {hb_mesh_blocks, HB_STAGE_BLOCKS, "hb_mesh_blocks"}};
  for(int s = 0; s < stageWanted; s++) {
    runStage(ctx.get(), stages[s].fn, stages[s].id, stages[s].call, ps, s + 1 == stageWanted);
    r.stagesDone = s + 1;
  }

  // Read before the context goes: its arrays die with it.
  logResults(ctx.get(), r.stagesDone);
  copyResults(ctx.get(), n, r);
  if(r.haveHexes && finish) finish(ctx.get(), r);
  return r;
}

}  // namespace hbgmsh
