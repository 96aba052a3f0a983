// hb_refit_hex_nodes: the hex mesh refitted to the boundary positions a caller gives (its CAD).
#include <cmath>
#include <string>
#include <vector>

#include "blocks/hexing/refit_inner_nodes.h"
#include "capi/context.h"

extern "C" {

HB_API hb_status hb_refit_hex_nodes(hb_context *ctx, const double *xyz) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (ctx->stage < HB_STAGE_BLOCKS)
    return hbc::set_error(ctx, HB_ERR_STATE,
                          std::string("hb_refit_hex_nodes needs the 'blocks' stage first (last completed: '") +
                              hb_stage_name(ctx->stage) + "')");
  if (!xyz) return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_refit_hex_nodes: xyz is NULL");
  return hbc::guarded(ctx, [&] {
    std::vector<hb::Vec3> x(ctx->blocks.nodes.size());
    for (size_t i = 0; i < x.size(); ++i) {
      x[i] = hb::Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      if (!x[i].allFinite())
        hb::fail(hb::Status::InvalidArgument, "hb_refit_hex_nodes: hex node " + std::to_string(i) +
                                                  " has a NaN or infinite coordinate (nothing changed)");
    }
    if (!hb::refit_inner_nodes(ctx->blocks, x, ctx->progress(HB_STAGE_BLOCKS)))
      hb::fail(hb::Status::Blocks, "hb_refit_hex_nodes: a hex stays inverted at the positions given, the nodes "
                                   "inside untangled (nothing changed)");
    // In place: a pointer the caller holds to the array stays valid and sees the new positions.
    std::vector<double> &flat = ctx->hex_arrays.node_xyz;
    for (size_t i = 0; i < x.size() && 3 * i + 2 < flat.size(); ++i)
      for (int k = 0; k < 3; ++k) flat[3 * i + size_t(k)] = ctx->blocks.nodes[i][k];
  });
}

}  // extern "C"
