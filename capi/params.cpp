// Parameters by key (after zstd's ZSTD_CCtx_setParameter): one table says each key's name,
// type and range, so adding a key is one row here and one field in hb::Params.
#include <cmath>
#include <cstdio>
#include <string>

#include "capi/context.h"

namespace {

struct ParamSpec {
  hb_param key;
  const char *name;
  bool is_int;
  double lo, hi;
  bool lo_open, hi_open;  // strict bounds
};

const ParamSpec kParams[] = {
    {HB_PARAM_NUM_THREADS, "num_threads", true, 0, 1024, false, false},
    {HB_PARAM_FEATURE_ANGLE, "feature_angle", false, 0, 180, true, true},
    {HB_PARAM_INIT_METHOD, "init_method", true, 0, 2, false, false},
    {HB_PARAM_SMOOTH_MAX_ITERATIONS, "smooth_max_iterations", true, 0, 1000000, false, false},
    {HB_PARAM_SMOOTH_TOLERANCE, "smooth_tolerance", false, 0, 1, true, true},
    {HB_PARAM_HEX_SIZE, "hex_size", false, 0, 1e300, false, false},
    {HB_PARAM_SMOOTH_VARIABLES, "smooth_variables", true, 0, 1, false, false},
    {HB_PARAM_FRONT_RADIUS, "front_radius", false, 0.5, 1000, false, false},
    {HB_PARAM_RECONNECT_DISTANCE, "reconnect_distance", false, 0, 10, true, false},
    {HB_PARAM_SURFACES_FIRST, "surfaces_first", true, 0, 1, false, false},
    {HB_PARAM_SMOOTH_SURFACE_NODES, "smooth_surface_nodes", true, 0, 1, false, false},
    {HB_PARAM_INTERVALS_PER_TURN, "intervals_per_turn", true, 0, 1000, false, false},
    {HB_PARAM_BLOCK_METHOD, "block_method", true, 0, HB_BLOCKS_TET_SPLIT, false, false},
};

const ParamSpec *find(hb_param key) {
  for (const auto &p : kParams)
    if (p.key == key) return &p;
  return nullptr;
}

// The one place that knows where each key lives in hb::Params.
double read(const hb::Params &p, hb_param key) {
  switch (key) {
    case HB_PARAM_ENUM_MIN_:
    case HB_PARAM_ENUM_MAX_:
      break;
    case HB_PARAM_NUM_THREADS: return p.num_threads;
    case HB_PARAM_FEATURE_ANGLE: return p.feature_angle_deg;
    case HB_PARAM_INIT_METHOD: return double(p.init_method);
    case HB_PARAM_SMOOTH_MAX_ITERATIONS: return p.smooth_max_iterations;
    case HB_PARAM_SMOOTH_TOLERANCE: return p.smooth_tolerance;
    case HB_PARAM_HEX_SIZE: return p.hex_size;
    case HB_PARAM_SMOOTH_VARIABLES: return double(p.smooth_variables);
    case HB_PARAM_FRONT_RADIUS: return p.front_radius;
    case HB_PARAM_RECONNECT_DISTANCE: return p.reconnect_distance;
    case HB_PARAM_SURFACES_FIRST: return p.surfaces_first ? 1 : 0;
    case HB_PARAM_SMOOTH_SURFACE_NODES: return p.smooth_surface_nodes ? 1 : 0;
    case HB_PARAM_INTERVALS_PER_TURN: return p.intervals_per_turn;
    case HB_PARAM_BLOCK_METHOD: return p.block_method;
  }
  return 0;
}

void write(hb::Params &p, hb_param key, double v) {
  switch (key) {
    case HB_PARAM_ENUM_MIN_:
    case HB_PARAM_ENUM_MAX_:
      break;
    case HB_PARAM_NUM_THREADS: p.num_threads = int(v); break;
    case HB_PARAM_FEATURE_ANGLE: p.feature_angle_deg = v; break;
    case HB_PARAM_INIT_METHOD: p.init_method = hb::InitMethod(int(v)); break;
    case HB_PARAM_SMOOTH_MAX_ITERATIONS: p.smooth_max_iterations = int(v); break;
    case HB_PARAM_SMOOTH_TOLERANCE: p.smooth_tolerance = v; break;
    case HB_PARAM_HEX_SIZE: p.hex_size = v; break;
    case HB_PARAM_SMOOTH_VARIABLES: p.smooth_variables = hb::SmoothVariables(int(v)); break;
    case HB_PARAM_FRONT_RADIUS: p.front_radius = v; break;
    case HB_PARAM_RECONNECT_DISTANCE: p.reconnect_distance = v; break;
    case HB_PARAM_SURFACES_FIRST: p.surfaces_first = v != 0; break;
    case HB_PARAM_SMOOTH_SURFACE_NODES: p.smooth_surface_nodes = v != 0; break;
    case HB_PARAM_INTERVALS_PER_TURN: p.intervals_per_turn = int(v); break;
    case HB_PARAM_BLOCK_METHOD: p.block_method = int(v); break;
  }
}

std::string range_text(const ParamSpec &s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%c%g, %g%c", s.lo_open ? '(' : '[', s.lo, s.hi, s.hi_open ? ')' : ']');
  return buf;
}

hb_status check_and_set(hb_context *ctx, hb_param key, double v, bool as_int) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  const ParamSpec *spec = find(key);
  if (!spec) return hbc::set_error(ctx, HB_ERR_UNKNOWN_KEY, "unknown parameter key " + std::to_string(int(key)));
  if (spec->is_int != as_int)
    return hbc::set_error(ctx, HB_ERR_WRONG_TYPE, std::string("parameter '") + spec->name + "' is " +
                                                      (spec->is_int ? "an integer: use hb_set_param_int"
                                                                    : "a double: use hb_set_param_double"));
  const bool ok = std::isfinite(v) && (spec->lo_open ? v > spec->lo : v >= spec->lo) &&
                  (spec->hi_open ? v < spec->hi : v <= spec->hi);
  if (!ok) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return hbc::set_error(ctx, HB_ERR_OUT_OF_RANGE, std::string("parameter '") + spec->name + "' = " + buf +
                                                        " is outside " + range_text(*spec));
  }
  write(ctx->params, key, v);
  // A new feature angle changes the derived surfaces and curves: they are redone at the next
  // hb_init_field (only when there is no CAD classification to follow).
  if (key == HB_PARAM_FEATURE_ANGLE && ctx->mesh) ctx->features_stale = true;
  ctx->last_error.clear();
  return HB_OK;
}

template <class T>
hb_status get(const hb_context *ctx, hb_param key, T *value, bool as_int) {
  if (!ctx || !value) return HB_ERR_NULL_ARGUMENT;
  const ParamSpec *spec = find(key);
  if (!spec) return HB_ERR_UNKNOWN_KEY;
  if (spec->is_int != as_int) return HB_ERR_WRONG_TYPE;
  *value = T(read(ctx->params, key));
  return HB_OK;
}

}  // namespace

extern "C" {

HB_API hb_status hb_set_param_int(hb_context *ctx, hb_param key, int64_t value) {
  return check_and_set(ctx, key, double(value), true);
}
HB_API hb_status hb_set_param_double(hb_context *ctx, hb_param key, double value) {
  return check_and_set(ctx, key, value, false);
}
HB_API hb_status hb_get_param_int(const hb_context *ctx, hb_param key, int64_t *value) {
  return get(ctx, key, value, true);
}
HB_API hb_status hb_get_param_double(const hb_context *ctx, hb_param key, double *value) {
  return get(ctx, key, value, false);
}
HB_API const char *hb_param_name(hb_param key) {
  const ParamSpec *spec = find(key);
  return spec ? spec->name : nullptr;
}

}  // extern "C"
