// Creating and destroying contexts, the progress callback, the stage query.
#include <new>

#include "capi/context.h"

extern "C" {

HB_API hb_status hb_create(hb_context **out) {
  if (!out) return HB_ERR_NULL_ARGUMENT;
  *out = nullptr;
  try {
    *out = new hb_context();
  } catch (...) {
    return HB_ERR_OUT_OF_MEMORY;
  }
  return HB_OK;
}

HB_API void hb_destroy(hb_context *ctx) { delete ctx; }

HB_API hb_status hb_set_progress_callback(hb_context *ctx, hb_progress_fn fn, void *user) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  ctx->progress_fn = fn;
  ctx->progress_user = user;
  ctx->last_error.clear();
  return HB_OK;
}

HB_API hb_status hb_get_stage(const hb_context *ctx, hb_stage *out) {
  if (!ctx || !out) return HB_ERR_NULL_ARGUMENT;
  *out = ctx->stage;
  return HB_OK;
}

}  // extern "C"
