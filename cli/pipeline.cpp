#include "pipeline.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <functional>

#include "classification.h"

namespace hbcli {

double peak_rss_mb() {
  struct rusage ru {};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return double(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void apply_parameters(Engine &e, const Options &o, std::vector<std::string> &warnings) {
  auto check = [&](hb_status s, const std::string &opt, const std::string &value) {
    if (s == HB_OK) return;
    if (s == HB_ERR_NOT_IMPLEMENTED || s == HB_ERR_UNKNOWN_KEY) {
      warnings.push_back("option " + opt + " is not supported by this library version; ignored");
      return;
    }
    throw UsageError("option " + opt + " " + value + ": " + e.describe(s));
  };
  auto set_i = [&](hb_param k, const std::optional<long long> &v, const char *opt) {
    if (v) check(hb_set_param_int(e.get(), k, *v), opt, std::to_string(*v));
  };
  auto set_d = [&](hb_param k, const std::optional<double> &v, const char *opt) {
    if (v) check(hb_set_param_double(e.get(), k, *v), opt, number(*v));
  };
  auto widen = [](const std::optional<int> &v) { return v ? std::optional<long long>(*v) : std::nullopt; };
  set_i(HB_PARAM_NUM_THREADS, o.threads, "--threads");
  set_d(HB_PARAM_FEATURE_ANGLE, o.feature_angle, "--feature-angle");
  set_i(HB_PARAM_INIT_METHOD, widen(o.init_method), "--init");
  set_i(HB_PARAM_SMOOTH_MAX_ITERATIONS, o.iterations, "--iterations");
  set_d(HB_PARAM_SMOOTH_TOLERANCE, o.tolerance, "--tolerance");
  set_d(HB_PARAM_HEX_SIZE, o.hex_size, "--hex-size");
  set_i(HB_PARAM_SMOOTH_VARIABLES, widen(o.smooth_vars), "--smooth-vars");
  set_d(HB_PARAM_FRONT_RADIUS, o.front_radius, "--front-radius");
  set_d(HB_PARAM_RECONNECT_DISTANCE, o.reconnect_distance, "--reconnect-distance");
  set_i(HB_PARAM_SURFACES_FIRST, widen(o.surfaces_first), "--surfaces-first");
  set_i(HB_PARAM_SMOOTH_SURFACE_NODES, widen(o.smooth_surface_nodes), "--smooth-surface-nodes");
  set_i(HB_PARAM_INTERVALS_PER_TURN, o.intervals_per_turn, "--intervals-per-turn");
  set_i(HB_PARAM_BLOCK_METHOD, o.block_method, "--block-method");
}

namespace {

// The tets, and with several input volumes the volume of each (the blocks then stay inside them).
hb_status set_mesh(Engine &e, const TetInput &m) {
  const hb_status s = hb_set_mesh(e.get(), m.num_nodes(), m.xyz.data(), m.num_tets(), m.tets.data());
  if (s != HB_OK || m.num_input_volumes < 2 || m.tet_volume.size() != size_t(m.num_tets())) return s;
  return hb_set_tet_volumes(e.get(), m.tet_volume.data());
}

// The classification, if any; on refusal the mesh is set again without it.
bool set_classification(Engine &e, TetInput &m, RunLog &log) {
  if (!m.classified()) return false;
  hb_status s = hb_set_node_classification(e.get(), m.node_dim.data(), m.node_tag.data());
  if (s == HB_OK) s = hb_set_boundary_triangles(e.get(), int64_t(m.tri_surface.size()), m.tris.data(), m.tri_surface.data());
  if (s == HB_OK && !m.seg_curve.empty())
    s = hb_set_feature_segments(e.get(), int64_t(m.seg_curve.size()), m.segs.data(), m.seg_curve.data());
  if (s == HB_OK) return true;
  if (s == HB_ERR_NOT_IMPLEMENTED)
    log.warnings.push_back("the library does not take a CAD classification yet; features from the dihedral angle");
  else
    log.warnings.push_back("the library refused the CAD classification (" + e.describe(s) +
                           "); features from the dihedral angle");
  drop_classification(m);
  const hb_status again = set_mesh(e, m);
  if (again != HB_OK) throw std::runtime_error("the engine rejected the mesh: " + e.describe(again));
  return false;
}

std::optional<double> engine_seconds(Engine &e, hb_stage s) {
  switch (s) {
    case HB_STAGE_MESH: return e.result_double(HB_RESULT_SECONDS_MESH);
    case HB_STAGE_FIELD: return e.result_double(HB_RESULT_SECONDS_FIELD);
    case HB_STAGE_SMOOTH: return e.result_double(HB_RESULT_SECONDS_SMOOTH);
    case HB_STAGE_GRAPH: return e.result_double(HB_RESULT_SECONDS_GRAPH);
    case HB_STAGE_BLOCKS: return e.result_double(HB_RESULT_SECONDS_BLOCKS);
    default: return std::nullopt;
  }
}

}  // namespace

RunLog run_pipeline(Engine &e, TetInput &m, const Options &o, ProgressBar &bar) {
  RunLog log;
  log.peak_rss_mb_input = peak_rss_mb();
  bar.attach(e.get());

  // Runs one stage; false when the pipeline stops here.
  auto run = [&](hb_stage stage, const std::function<hb_status()> &call) {
    const auto t0 = std::chrono::steady_clock::now();
    const hb_status s = call();
    bar.finish();
    StageRecord r;
    r.stage = stage;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = s == HB_OK ? "ok" : hb_status_string(s);
    r.peak_rss_mb = peak_rss_mb();
    if (s == HB_OK) r.seconds_engine = engine_seconds(e, stage);
    log.stages.push_back(r);
    if (s == HB_OK) {
      log.last_done = stage;
      return true;
    }
    log.stop_stage = stage;
    const std::string after = stage_label(log.last_done);
    if (s == HB_ERR_NOT_IMPLEMENTED) {
      log.stop = StopReason::NotImplemented;
      // The engine says why (which kind of domain or field it cannot handle yet, and where).
      const char *why = hb_last_error(e.get());
      // A method the user forced that does not fit is theirs to drop; otherwise the tets are.
      const bool forced = stage == HB_STAGE_BLOCKS && o.block_method && *o.block_method != 0;
      log.message = std::string("no hex mesh: the ") + stage_label(stage) +
                    " stage cannot handle this model yet (stopped after " + after + "); " +
                    (forced ? "the forced --block-method does not fit it: try --block-method auto"
                            : "try a finer --size or another --feature-angle") +
                    (why && *why ? "; --verbose shows the library's reason" : "");
      log.detail = why ? why : "";
    } else if (s == HB_ERR_CANCELLED || ProgressBar::interrupted()) {
      log.stop = StopReason::Cancelled;
      log.message = std::string("stage ") + stage_label(stage) + " cancelled; stopping after " + after;
    } else {
      log.stop = StopReason::Failed;
      log.message = stage == HB_STAGE_MESH ? "the engine rejected the mesh: " + e.describe(s)
                                           : std::string("stage ") + stage_label(stage) + " failed: " + e.describe(s);
    }
    return false;
  };

  if (!run(HB_STAGE_MESH, [&] { return set_mesh(e, m); })) return log;
  if (const auto slivers = e.result_int(HB_RESULT_NUM_REMOVED_SLIVERS); slivers && *slivers > 0)
    log.warnings.push_back(std::to_string(*slivers) +
                           " zero-volume tets between boundary faces (flat slivers from the mesher) were removed");
  log.classification_used = set_classification(e, m, log);

  const hb_stage last = hb_stage(int(o.stage));
  const std::pair<hb_stage, hb_status (*)(hb_context *)> stages[] = {
      {HB_STAGE_FIELD, hb_init_field}, {HB_STAGE_SMOOTH, hb_smooth},
      {HB_STAGE_GRAPH, hb_extract_graph}, {HB_STAGE_BLOCKS, hb_mesh_blocks}};
  for (const auto &st : stages) {
    if (st.first > last) break;
    hb_status first_status = HB_OK;
    auto call = [&] { return first_status = st.second(e.get()); };
    if (run(st.first, call)) continue;
    // The field stage checks the classification in depth; if it refuses it, go on without.
    if (st.first == HB_STAGE_FIELD && first_status == HB_ERR_CLASSIFICATION && log.classification_used) {
      log.warnings.push_back("the library refused the CAD classification (" + e.describe(first_status) +
                             "); features from the dihedral angle");
      drop_classification(m);
      log.classification_used = false;
      log.stages.back().status = "classification refused, retried";
      log.stop = StopReason::Completed;
      log.message.clear();
      if (!run(HB_STAGE_MESH, [&] { return set_mesh(e, m); })) break;
      if (run(st.first, call)) continue;
    }
    break;
  }
  return log;
}

}  // namespace hbcli
