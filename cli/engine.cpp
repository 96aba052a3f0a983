#include "engine.h"

#include <stdexcept>

namespace hbcli {

Engine::Engine() {
  const hb_status s = hb_create(&ctx_);
  if (s != HB_OK || !ctx_) throw std::runtime_error(std::string("cannot create a HexBlocks context: ") + hb_status_string(s));
}

std::string Engine::describe(hb_status s) const {
  std::string msg = hb_status_string(s);
  const std::string detail = last_error();
  if (!detail.empty() && detail != msg) msg += ": " + detail;
  return msg;
}

std::optional<int64_t> Engine::result_int(hb_result key) const {
  int64_t v = 0;
  if (hb_get_result_int(ctx_, key, &v) != HB_OK) return std::nullopt;
  return v;
}

std::optional<double> Engine::result_double(hb_result key) const {
  double v = 0;
  if (hb_get_result_double(ctx_, key, &v) != HB_OK) return std::nullopt;
  return v;
}

Engine::Array<double> Engine::array_double(hb_array key) const {
  Array<double> a;
  if (hb_get_array_double(ctx_, key, &a.data, &a.count) != HB_OK) a = {};
  return a;
}

Engine::Array<int32_t> Engine::array_int32(hb_array key) const {
  Array<int32_t> a;
  if (hb_get_array_int32(ctx_, key, &a.data, &a.count) != HB_OK) a = {};
  return a;
}

Engine::Array<int64_t> Engine::array_int64(hb_array key) const {
  Array<int64_t> a;
  if (hb_get_array_int64(ctx_, key, &a.data, &a.count) != HB_OK) a = {};
  return a;
}

hb_stage Engine::stage() const {
  hb_stage s = HB_STAGE_NONE;
  if (hb_get_stage(ctx_, &s) != HB_OK) return HB_STAGE_NONE;
  return s;
}

const char *stage_label(hb_stage s) {
  switch (s) {
    case HB_STAGE_NONE: return "input";
    case HB_STAGE_MESH: return "mesh";
    case HB_STAGE_FIELD: return "field";
    case HB_STAGE_SMOOTH: return "smooth";
    case HB_STAGE_GRAPH: return "graph";
    case HB_STAGE_BLOCKS: return "blocks";
    case HB_STAGE_ENUM_MIN_:
    case HB_STAGE_ENUM_MAX_: break;
  }
  return "?";
}

}  // namespace hbcli
