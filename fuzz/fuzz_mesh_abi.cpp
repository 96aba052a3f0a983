// libFuzzer target: the C ABI fed with an arbitrary small mesh, classification and parameters.
//
// The input bytes are read as (every field little-endian; missing bytes read as 0):
//   u8  flags   bit0  coordinates are raw float64 (else int8, divided by 16)
//               bit1  node classification follows the tets
//               bit2  boundary triangles follow
//               bit3  feature segments follow
//               bit4  a progress callback cancels at its k-th call (k: last byte read)
//               bit5-7 plan: 0 mesh only, 1 + field, 2 + smooth, 3 + graph + blocks,
//                      4 graph then field/smooth/graph again, 5 graph then hb_set_mesh again and
//                      graph, 6 stages out of order, 7 graph with classification set after field
//   u8  num_nodes, u8 num_tets, u8 num_params
//   num_params x { u8 key (mod 16), u8 type (even: int, odd: double), 8 bytes value (int64 / float64) }
//                an int of key 15 (no parameter) also asks for hb_set_tet_volumes after the
//                classification, tet t in volume (t * 2654435761 + value) % 3
//   3 * num_nodes coordinates (1 or 8 bytes each, see bit0)
//   4 * num_tets node indices, u8 each: 255 is -1, anything else as is (may be >= num_nodes)
//   bit1: num_nodes x { i8 dim, i8 tag }
//   bit2: u8 n, n x { u8 a, u8 b, u8 c, i8 surface tag }
//   bit3: u8 n, n x { u8 a, u8 b, i8 curve tag }
//   bit4: u8 k
// fuzz/make_corpus.py writes seeds in this format (structured box meshes).
//
// Checked on every call (abort = a finding): the status is a defined hb_status, hb_last_error
// is never NULL and is not empty after a failure on a context, HB_ERR_INTERNAL never happens,
// hb_get_stage follows the documented rules (a stage that succeeded is the current stage, a
// stage that failed leaves an earlier one), every result array is readable over its count.
// HB_ERR_OUT_OF_MEMORY is a finding but from hb_mesh_blocks refusing a hex grid it counted
// beforehand ("would need"): a tiny mesh with huge extents and a small hex size asks for that.
// The thread count is forced to 1 and the L-BFGS iteration limit to at most 40 so that one input
// runs in milliseconds.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hexblocks/hexblocks.h"

namespace {

class Reader {
 public:
  Reader(const uint8_t *d, size_t n) : d_(d), n_(n) {}
  uint8_t u8() { return pos_ < n_ ? d_[pos_++] : 0; }
  int8_t i8() { return static_cast<int8_t>(u8()); }
  uint64_t u64() {
    uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= uint64_t(u8()) << (8 * k);
    return v;
  }
  double f64() {
    const uint64_t v = u64();
    double x;
    std::memcpy(&x, &v, sizeof x);
    return x;
  }

 private:
  const uint8_t *d_;
  size_t n_, pos_ = 0;
};

[[noreturn]] void finding(const char *what, const char *call, int status, const char *msg) {
  std::fprintf(stderr, "fuzz_mesh_abi: %s after %s (status %d, message '%s')\n", what, call, status,
               msg ? msg : "(null)");
  std::abort();
}

// Checks one status returned by a call on ctx (ctx may be NULL for hb_create). Getters
// (hb_get_*) leave hb_last_error as it was; every other call explains its failures.
hb_status check(hb_status s, const hb_context *ctx, const char *call) {
  const bool getter = std::strncmp(call, "hb_get_", 7) == 0;
  const int v = static_cast<int>(s);
  const char *msg = hb_last_error(ctx);
  if (v < HB_OK || v > HB_ERR_INTERNAL) finding("undefined hb_status", call, v, msg);
  if (!msg) finding("hb_last_error is NULL", call, v, msg);
  if (!hb_status_string(s)) finding("hb_status_string is NULL", call, v, msg);
  if (s == HB_ERR_INTERNAL) finding("HB_ERR_INTERNAL (a bug by the ABI's own definition)", call, v, msg);
  const bool counted = std::strcmp(call, "hb_mesh_blocks") == 0 && msg && std::strstr(msg, "would need");
  if (s == HB_ERR_OUT_OF_MEMORY && !counted) finding("out of memory on a tiny input", call, v, msg);
  if (s != HB_OK && ctx && !getter && msg[0] == '\0') finding("failure with an empty message", call, v, msg);
  return s;
}

hb_stage stage_of(const hb_context *ctx) {
  hb_stage st = HB_STAGE_NONE;
  check(hb_get_stage(ctx, &st), ctx, "hb_get_stage");
  if (st < HB_STAGE_NONE || st > HB_STAGE_BLOCKS) finding("undefined hb_stage", "hb_get_stage", int(st), "");
  return st;
}

// Runs one stage and checks the stage bookkeeping around it.
hb_status run(hb_context *ctx, hb_status (*fn)(hb_context *), hb_stage stage, const char *name) {
  const hb_stage before = stage_of(ctx);
  const hb_status s = check(fn(ctx), ctx, name);
  const hb_stage after = stage_of(ctx);
  if (s == HB_OK && after != stage) finding("stage not current after success", name, int(after), "");
  if (s != HB_OK && after >= stage) finding("failed stage counted as done", name, int(after), "");
  if (s == HB_ERR_STATE && after != before) finding("HB_ERR_STATE changed the stage", name, int(after), "");
  if (int(before) + 1 < int(stage) && s != HB_ERR_STATE)
    finding("stage ran without its predecessor (no HB_ERR_STATE)", name, int(s), "");
  return s;
}

volatile uint64_t g_sink;  // keeps the reads of result arrays

// Every result key and array key (plus unknown ones): statuses valid, arrays readable.
void read_results(const hb_context *ctx) {
  uint64_t acc = 0;
  for (int key = 0; key <= 34; ++key) {
    int64_t iv = 0;
    double dv = 0;
    check(hb_get_result_int(ctx, hb_result(key), &iv), ctx, "hb_get_result_int");
    check(hb_get_result_double(ctx, hb_result(key), &dv), ctx, "hb_get_result_double");
    acc += uint64_t(iv);
  }
  for (int key = 0; key <= 20; ++key) {
    const double *d = nullptr;
    const int32_t *i32 = nullptr;
    const int64_t *i64 = nullptr;
    int64_t n = -1;
    if (check(hb_get_array_double(ctx, hb_array(key), &d, &n), ctx, "hb_get_array_double") == HB_OK) {
      if (n < 0 || (n > 0 && !d)) finding("bad double array", "hb_get_array_double", key, "");
      for (int64_t k = 0; k < n; ++k) {
        uint64_t b;
        std::memcpy(&b, d + k, sizeof b);
        acc += b;
      }
    }
    n = -1;
    if (check(hb_get_array_int32(ctx, hb_array(key), &i32, &n), ctx, "hb_get_array_int32") == HB_OK) {
      if (n < 0 || (n > 0 && !i32)) finding("bad int32 array", "hb_get_array_int32", key, "");
      for (int64_t k = 0; k < n; ++k) acc += uint64_t(i32[k]);
    }
    n = -1;
    if (check(hb_get_array_int64(ctx, hb_array(key), &i64, &n), ctx, "hb_get_array_int64") == HB_OK) {
      if (n < 0 || (n > 0 && !i64)) finding("bad int64 array", "hb_get_array_int64", key, "");
      for (int64_t k = 0; k < n; ++k) acc += uint64_t(i64[k]);
    }
  }
  g_sink = g_sink + acc;
}

struct Cancel {
  int at = 0;     // cancel at this call (1-based); 0 never
  int calls = 0;
};

int progress(void *user, hb_stage stage, double fraction, const char *message) {
  Cancel *c = static_cast<Cancel *>(user);
  if (stage < HB_STAGE_NONE || stage > HB_STAGE_BLOCKS) finding("progress with an undefined stage", "callback", int(stage), "");
  if (!(fraction >= 0.0 && fraction <= 1.0)) finding("progress fraction outside [0,1]", "callback", int(stage), message);
  ++c->calls;
  return c->at > 0 && c->calls == c->at;
}

// A hex size that asks for between 1e6 and 1e12 hexes over the nodes' bounding box is one the
// mesher accepts (its cap is some 5e7 nodes) and then meshes for tens of seconds in gigabytes:
// such a run tells the fuzzer nothing a small one would not, and trips its timeout. It is raised
// to about 1e6 hexes; sizes beyond 1e12 stay, for the mesher's refusal of counts that wrap.
void bound_hex_count(hb_context *ctx, const std::vector<double> &xyz) {
  double h = 0, lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  if (hb_get_param_double(ctx, HB_PARAM_HEX_SIZE, &h) != HB_OK || !(h > 0) || xyz.empty()) return;
  for (size_t i = 0; i < xyz.size(); ++i) {
    if (!std::isfinite(xyz[i])) return;
    lo[i % 3] = std::min(lo[i % 3], xyz[i]);
    hi[i % 3] = std::max(hi[i % 3], xyz[i]);
  }
  double count = 1, volume = 1;
  for (int k = 0; k < 3; ++k) count *= std::max(1.0, (hi[k] - lo[k]) / h), volume *= std::max(h, hi[k] - lo[k]);
  if (count > 1e6 && count < 1e12) hb_set_param_double(ctx, HB_PARAM_HEX_SIZE, std::cbrt(volume / 1e6));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  Reader in(data, size);
  const uint8_t flags = in.u8();
  const int n = in.u8(), m = in.u8(), np = in.u8();
  const int plan = flags >> 5;

  hb_context *ctx = nullptr;
  if (check(hb_create(&ctx), nullptr, "hb_create") != HB_OK || !ctx) finding("hb_create failed", "hb_create", 0, "");

  uint64_t volume_seed = 0;  // 0: no hb_set_tet_volumes
  for (int k = 0; k < np; ++k) {
    // Keys 0..15: unknown ones (0, 12..15) included, but within the range of values of the C++
    // enum hb_param (its enumerators 1..11 need 4 bits). Outside it, converting to hb_param is
    // undefined behaviour in C++ (UBSan -fsanitize=enum reports the load in capi/params.cpp),
    // although a C caller may pass any int: reported separately, kept out of the fuzzer's way.
    const int key = in.u8() % 16;
    const bool is_double = in.u8() & 1;
    if (is_double)
      check(hb_set_param_double(ctx, hb_param(key), in.f64()), ctx, "hb_set_param_double");
    else {
      const uint64_t value = in.u64();
      if (key == 15) volume_seed = value | 1;
      check(hb_set_param_int(ctx, hb_param(key), int64_t(value)), ctx, "hb_set_param_int");
    }
  }
  // Fast and deterministic: one thread, a short L-BFGS run.
  check(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 1), ctx, "hb_set_param_int");
  int64_t iters = 0;
  check(hb_get_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, &iters), ctx, "hb_get_param_int");
  if (iters > 40) check(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 40), ctx, "hb_set_param_int");
  for (int key = 0; key <= 12; ++key) {
    int64_t iv;
    double dv;
    check(hb_get_param_int(ctx, hb_param(key), &iv), ctx, "hb_get_param_int");
    check(hb_get_param_double(ctx, hb_param(key), &dv), ctx, "hb_get_param_double");
  }

  std::vector<double> xyz(3 * size_t(n));
  for (double &x : xyz) x = (flags & 1) ? in.f64() : in.i8() / 16.0;
  std::vector<int64_t> tets(4 * size_t(m));
  for (int64_t &t : tets) {
    const uint8_t b = in.u8();
    t = b == 255 ? -1 : b;
  }
  bound_hex_count(ctx, xyz);
  std::vector<int32_t> dim, tag;
  if (flags & 2) {
    dim.resize(size_t(n));
    tag.resize(size_t(n));
    for (int k = 0; k < n; ++k) {
      dim[size_t(k)] = in.i8();
      tag[size_t(k)] = in.i8();
    }
  }
  std::vector<int64_t> tri, seg;
  std::vector<int32_t> tri_tag, seg_tag;
  if (flags & 4) {
    const int nt = in.u8();
    for (int k = 0; k < nt; ++k) {
      for (int c = 0; c < 3; ++c) tri.push_back(in.u8());
      tri_tag.push_back(in.i8());
    }
  }
  if (flags & 8) {
    const int ns = in.u8();
    for (int k = 0; k < ns; ++k) {
      for (int c = 0; c < 2; ++c) seg.push_back(in.u8());
      seg_tag.push_back(in.i8());
    }
  }
  Cancel cancel;
  if (flags & 16) {
    cancel.at = in.u8();
    check(hb_set_progress_callback(ctx, progress, &cancel), ctx, "hb_set_progress_callback");
  }

  auto set_mesh = [&]() {
    const hb_status s = check(hb_set_mesh(ctx, n, n ? xyz.data() : nullptr, m, m ? tets.data() : nullptr), ctx,
                              "hb_set_mesh");
    const hb_stage st = stage_of(ctx);
    if ((s == HB_OK) != (st == HB_STAGE_MESH)) finding("hb_set_mesh stage mismatch", "hb_set_mesh", int(s), "");
    if (s == HB_OK) {
      int64_t nn = -1, nt = -1, removed = -1;
      check(hb_get_result_int(ctx, HB_RESULT_NUM_NODES, &nn), ctx, "hb_get_result_int");
      check(hb_get_result_int(ctx, HB_RESULT_NUM_TETS, &nt), ctx, "hb_get_result_int");
      // Zero-volume boundary slivers are removed (counted apart): the rest are the input's.
      check(hb_get_result_int(ctx, HB_RESULT_NUM_REMOVED_SLIVERS, &removed), ctx, "hb_get_result_int");
      if (nn != n || nt + removed != m) finding("mesh sizes differ from the input", "hb_set_mesh", int(nn), "");
    }
    return s;
  };
  auto classify = [&]() {
    if (flags & 2) check(hb_set_node_classification(ctx, dim.data(), tag.data()), ctx, "hb_set_node_classification");
    if (flags & 4)
      check(hb_set_boundary_triangles(ctx, int64_t(tri_tag.size()), tri.data(), tri_tag.data()), ctx,
            "hb_set_boundary_triangles");
    if (flags & 8)
      check(hb_set_feature_segments(ctx, int64_t(seg_tag.size()), seg.data(), seg_tag.data()), ctx,
            "hb_set_feature_segments");
    if (volume_seed) {
      std::vector<int32_t> volume(static_cast<size_t>(m));
      for (int t = 0; t < m; ++t) volume[size_t(t)] = int32_t((uint64_t(t) * 2654435761u + volume_seed) % 3);
      check(hb_set_tet_volumes(ctx, volume.data()), ctx, "hb_set_tet_volumes");
    }
  };
  auto pipeline = [&](int last) {
    if (last >= 1 && run(ctx, hb_init_field, HB_STAGE_FIELD, "hb_init_field") != HB_OK) return;
    read_results(ctx);
    if (last >= 2 && run(ctx, hb_smooth, HB_STAGE_SMOOTH, "hb_smooth") != HB_OK) return;
    read_results(ctx);
    if (last >= 3 && run(ctx, hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph") != HB_OK) return;
    if (last == 3 && plan == 3) run(ctx, hb_mesh_blocks, HB_STAGE_BLOCKS, "hb_mesh_blocks");
  };

  if (plan == 6) {  // out of order: every stage must refuse or run, never crash
    run(ctx, hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph");
    run(ctx, hb_smooth, HB_STAGE_SMOOTH, "hb_smooth");
    classify();
    set_mesh();
    run(ctx, hb_smooth, HB_STAGE_SMOOTH, "hb_smooth");
    run(ctx, hb_init_field, HB_STAGE_FIELD, "hb_init_field");
    run(ctx, hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph");
    run(ctx, hb_smooth, HB_STAGE_SMOOTH, "hb_smooth");
    run(ctx, hb_extract_graph, HB_STAGE_GRAPH, "hb_extract_graph");
  } else if (set_mesh() == HB_OK) {
    read_results(ctx);
    if (plan == 7) {
      pipeline(1);
      classify();  // after the field: discards it (back to the mesh stage), then the whole pipeline again
      run(ctx, hb_smooth, HB_STAGE_SMOOTH, "hb_smooth");
      pipeline(3);
    } else {
      classify();
      pipeline(plan >= 4 ? 3 : plan);
      read_results(ctx);
      if (plan == 4) {
        cancel.at = 0;
        pipeline(3);
      } else if (plan == 5) {
        set_mesh();
        pipeline(3);
      }
    }
  }
  read_results(ctx);
  hb_destroy(ctx);
  return 0;
}
