/*
 * What the C99 ABI tests share about running stages (header-only, every function static):
 * the stage calls as a table, and a progress callback that counts, checks and cancels.
 *
 *   hbt_progress p;
 *   assert_int_equal(hbt_watch(ctx, &p, 3), HB_OK);   -- cancel at the 3rd progress call
 *   assert_int_equal(hbt_run_stage(ctx, HB_STAGE_SMOOTH), HB_ERR_CANCELLED);
 */
#ifndef HB_TESTS_C_SUPPORT_STAGE_CALLS_H
#define HB_TESTS_C_SUPPORT_STAGE_CALLS_H

#include <string.h>

#include "grid_mesh.h" /* HBT_FN; beside this file */
#include "hexblocks/hexblocks.h"

typedef hb_status (*hbt_stage_fn)(hb_context *);

/* The stages after hb_set_mesh, in pipeline order. */
typedef struct hbt_stage_call {
  hb_stage stage;
  const char *name;
  hbt_stage_fn run;
} hbt_stage_call;

static const hbt_stage_call hbt_stage_calls[] = {
    {HB_STAGE_FIELD, "hb_init_field", hb_init_field},
    {HB_STAGE_SMOOTH, "hb_smooth", hb_smooth},
    {HB_STAGE_GRAPH, "hb_extract_graph", hb_extract_graph},
    {HB_STAGE_BLOCKS, "hb_mesh_blocks", hb_mesh_blocks},
};

/* The entry of `stage` (NULL for HB_STAGE_MESH and unknown values). */
HBT_FN const hbt_stage_call *hbt_stage_call_of(hb_stage stage) {
  size_t i;
  for (i = 0; i < sizeof hbt_stage_calls / sizeof hbt_stage_calls[0]; ++i)
    if (hbt_stage_calls[i].stage == stage) return &hbt_stage_calls[i];
  return NULL;
}

/* Runs the call of `stage`; HB_ERR_INVALID_ARGUMENT for a stage without one. */
HBT_FN hb_status hbt_run_stage(hb_context *ctx, hb_stage stage) {
  const hbt_stage_call *c = hbt_stage_call_of(stage);
  return c ? c->run(ctx) : HB_ERR_INVALID_ARGUMENT;
}

/* Progress: counts the calls and the fractions outside [0, 1]; cancels at the cancel_at-th
 * call (1-based; 0 never): on that call only, or, with cancel_after, on every later one too;
 * with check_stage, counts the calls whose stage is not `expect`. */
typedef struct hbt_progress {
  int calls;
  int cancel_at;
  int cancel_after;
  int check_stage;
  hb_stage expect;
  hb_stage last_stage;
  int bad_stage;
  int bad_fraction;
  double last_fraction;
} hbt_progress;

HBT_FN int hbt_on_progress(void *user, hb_stage stage, double fraction, const char *message) {
  hbt_progress *p = (hbt_progress *)user;
  (void)message;
  ++p->calls;
  p->last_stage = stage;
  p->last_fraction = fraction;
  if (p->check_stage && stage != p->expect) ++p->bad_stage;
  if (!(fraction >= 0.0 && fraction <= 1.0)) ++p->bad_fraction;
  if (p->cancel_at <= 0) return 0;
  return p->cancel_after ? p->calls >= p->cancel_at : p->calls == p->cancel_at;
}

/* Clears *p, sets cancel_at and installs the callback on ctx; returns hb_set_progress_callback's
 * status. */
HBT_FN hb_status hbt_watch(hb_context *ctx, hbt_progress *p, int cancel_at) {
  memset(p, 0, sizeof *p);
  p->cancel_at = cancel_at;
  return hb_set_progress_callback(ctx, hbt_on_progress, p);
}

#endif
