// The four pipeline stages. Each checks the order, discards its own and later results, runs
// the engine, and on any failure leaves the earlier stages' results as they were.
#include <memory>
#include <string>

#include "blocks/structure/blocks_error.h"
#include "capi/context.h"
#include "capi/input_range.h"
#include "core/timer.h"

namespace hbc {
void rebuild_features_if_stale(hb_context *ctx);
}

namespace {

template <class F>
hb_status run_stage(hb_context *ctx, hb_stage stage, const char *name, F &&body) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (ctx->stage < hb_stage(int(stage) - 1))
    return hbc::set_error(ctx, HB_ERR_STATE,
                          std::string(name) + " needs the '" + hb_stage_name(hb_stage(int(stage) - 1)) +
                              "' stage first (last completed: '" + hb_stage_name(ctx->stage) + "')");
  ctx->invalidate_from(stage);
  const hb_status status = hbc::guarded(ctx, [&] {
    body();
    ctx->stage = stage;
  });
  // Refreshes the flattened frames to the latest stage standing (and drops partial results).
  ctx->invalidate_from(hb_stage(int(ctx->stage) + 1));
  return status;
}

}  // namespace

extern "C" {

HB_API hb_status hb_init_field(hb_context *ctx) {
  return run_stage(ctx, HB_STAGE_FIELD, "hb_init_field", [&] {
    hbc::rebuild_features_if_stale(ctx);
    hb::Timer timer;
    ctx->field_init = hb::init_field(*ctx->mesh, ctx->params, ctx->progress(HB_STAGE_FIELD));
    ctx->energy_init = hb::field_energy(*ctx->mesh, ctx->field_init, ctx->params.num_threads);
    ctx->seconds_field = timer.seconds();
  });
}

HB_API hb_status hb_smooth(hb_context *ctx) {
  return run_stage(ctx, HB_STAGE_SMOOTH, "hb_smooth", [&] {
    hb::Timer timer;
    ctx->smooth = hb::smooth_field(*ctx->mesh, ctx->field_init, ctx->params, ctx->progress(HB_STAGE_SMOOTH));
    ctx->seconds_smooth = timer.seconds();
  });
}

HB_API hb_status hb_extract_graph(hb_context *ctx) {
  return run_stage(ctx, HB_STAGE_GRAPH, "hb_extract_graph", [&] {
    hb::Timer timer;
    ctx->graph = hb::extract_graph(*ctx->mesh, ctx->smooth.frames, ctx->params, ctx->progress(HB_STAGE_GRAPH));
    ctx->flatten_graph();
    ctx->seconds_graph = timer.seconds();
  });
}

HB_API hb_status hb_mesh_blocks(hb_context *ctx) {
  // A structure refused with HB_ERR_BLOCKS comes with the error; it is kept once the stage
  // has dropped its partial results (which would drop it too), the stage left where it was.
  std::shared_ptr<const hb::BlockMeshResult> rejected;
  const hb_status status = run_stage(ctx, HB_STAGE_BLOCKS, "hb_mesh_blocks", [&] {
    hb::Timer timer;
    hbc::check_hex_size_fits(*ctx->mesh, ctx->params);
    try {
      ctx->blocks = hb::mesh_blocks(*ctx->mesh, ctx->smooth.frames, ctx->graph, ctx->params,
                                    ctx->progress(HB_STAGE_BLOCKS));
    } catch (const hb::BlocksError &e) {
      rejected = e.rejected();
      throw;
    }
    ctx->flatten_blocks();
    ctx->seconds_blocks = timer.seconds();
  });
  if (status == HB_ERR_BLOCKS && rejected) {
    try {
      ctx->keep_rejected(*rejected);
    } catch (...) {
      ctx->rejected = hb_context::RejectedArrays();  // out of memory: the error stands, nothing to inspect
    }
  }
  return status;
}

}  // extern "C"
