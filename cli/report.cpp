#include "report.h"

#include <cstdio>
#include <map>

#include "json_writer.h"

namespace hbcli {
namespace {

const char *stop_name(StopReason s) {
  switch (s) {
    case StopReason::Completed: return "completed";
    case StopReason::NotImplemented: return "not_implemented";
    case StopReason::Failed: return "failed";
    case StopReason::Cancelled: return "cancelled";
  }
  return "?";
}

// Histogram of an int32 array as {"value": count}.
void histogram(JsonWriter &j, const Engine::Array<int32_t> &a) {
  std::map<int32_t, int64_t> h;
  for (int64_t i = 0; i < a.count; ++i) ++h[a.data[i]];
  j.begin_object();
  for (const auto &kv : h) j.field(std::to_string(kv.first), kv.second);
  j.end_object();
}

}  // namespace

std::string report_json(const Engine &e, const Options &o, const RunSummary &r) {
  const TetInput &m = *r.input;
  const RunLog &log = *r.log;
  JsonWriter j;
  j.begin_object();
  j.field("tool", "hexblocks");
  j.field("library_version", hb_version());
  j.field("input_file", r.input_path);
  j.field("num_nodes", m.num_nodes());
  j.field("num_tets", m.num_tets());

  j.key("input").begin_object();
  j.field("kind", m.kind).field("mesher", m.mesher);
  j.field("num_nodes", m.num_nodes()).field("num_tets", m.num_tets());
  j.field("num_input_volumes", m.num_input_volumes);
  if (m.kind == "surface") j.field("num_surface_triangles", m.num_surface_triangles);
  j.key("mesh_size");
  if (m.mesh_size > 0) j.value(m.mesh_size); else j.null();
  if (!m.meshing.empty()) j.field("meshing", m.meshing);
  j.field("classification", log.classification_used);
  j.field("seconds", m.seconds);
  j.field("peak_rss_mb", log.peak_rss_mb_input);
  j.end_object();

  j.key("mesh").begin_object();
  const std::pair<const char *, hb_result> mesh_ints[] = {
      {"num_edges", HB_RESULT_NUM_EDGES},         {"num_boundary_triangles", HB_RESULT_NUM_BOUNDARY_TRIANGLES},
      {"num_surfaces", HB_RESULT_NUM_SURFACES},   {"num_curves", HB_RESULT_NUM_CURVES},
      {"num_corners", HB_RESULT_NUM_CORNERS},     {"num_reoriented_tets", HB_RESULT_NUM_REORIENTED_TETS},
      {"num_components", HB_RESULT_NUM_COMPONENTS}};
  for (const auto &k : mesh_ints) j.field(k.first, e.result_int(k.second));
  j.field("mean_edge_length", e.result_double(HB_RESULT_MEAN_EDGE_LENGTH));
  j.end_object();

  j.key("parameters").begin_object();
  // Every key the library knows: they are numbered from 1 without gaps (new ones appended), so
  // the first one without a name ends the list, and keys added later need no change here.
  for (int k = HB_PARAM_NUM_THREADS;; ++k) {
    const char *name = hb_param_name(hb_param(k));
    if (!name) break;
    int64_t iv = 0;
    double dv = 0;
    if (hb_get_param_int(e.get(), hb_param(k), &iv) == HB_OK) j.field(name, iv);
    else if (hb_get_param_double(e.get(), hb_param(k), &dv) == HB_OK) j.field(name, dv);
  }
  j.end_object();

  j.field("stage_requested", stage_label(hb_stage(int(o.stage))));
  j.field("stage_explicit", o.stage_explicit);
  j.field("stopped_after", stage_label(log.last_done));
  j.field("stop_reason", stop_name(log.stop));
  j.key("stop_message");
  if (log.message.empty()) j.null(); else j.value(log.message);
  j.key("stages").begin_array();
  for (const StageRecord &s : log.stages) {
    j.begin_object();
    j.field("name", stage_label(s.stage)).field("status", s.status);
    j.field("seconds", s.seconds).field("seconds_engine", s.seconds_engine);
    j.field("peak_rss_mb", s.peak_rss_mb);
    j.end_object();
  }
  j.end_array();

  j.key("field").begin_object();
  j.field("energy_init", e.result_double(HB_RESULT_ENERGY_INIT));
  j.field("energy_smooth", e.result_double(HB_RESULT_ENERGY_SMOOTH));
  j.field("smooth_iterations", e.result_int(HB_RESULT_SMOOTH_ITERATIONS));
  j.end_object();

  j.key("singularities").begin_object();
  const std::pair<const char *, hb_result> graph_ints[] = {
      {"singular_faces", HB_RESULT_NUM_SINGULAR_FACES},   {"improper_faces", HB_RESULT_NUM_IMPROPER_FACES},
      {"singular_tets", HB_RESULT_NUM_SINGULAR_TETS},     {"points", HB_RESULT_NUM_SINGULAR_POINTS},
      {"boundary_points", HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS},
      {"lines", HB_RESULT_NUM_LINES},                     {"lines_valence3", HB_RESULT_NUM_LINES_VALENCE3},
      {"lines_valence5", HB_RESULT_NUM_LINES_VALENCE5},   {"dangling_ends", HB_RESULT_NUM_DANGLING_ENDS},
      {"boundary_lines", HB_RESULT_NUM_BOUNDARY_LINES}};
  for (const auto &k : graph_ints) j.field(k.first, e.result_int(k.second));
  const auto val = e.array_int32(HB_ARRAY_LINE_VALENCE);
  const auto pk = e.array_int32(HB_ARRAY_POINT_KIND);
  j.key("lines_by_valence");
  if (val.data) histogram(j, val); else j.null();
  j.key("points_by_kind");
  if (pk.data) histogram(j, pk); else j.null();
  j.end_object();

  j.key("blocks").begin_object();
  j.field("num_blocks", e.result_int(HB_RESULT_NUM_BLOCKS));
  j.field("num_hexes", e.result_int(HB_RESULT_NUM_HEXES));
  if (auto m = e.result_int(HB_RESULT_BLOCK_METHOD)) j.field("method", std::string(hb_block_method_name(int(*m))));
  else j.field("method", e.result_int(HB_RESULT_BLOCK_METHOD));
  // The block complex (faces between two blocks once), and the blocks of a refused structure.
  j.field("num_block_faces", e.result_int(HB_RESULT_NUM_BLOCK_FACES));
  j.field("num_block_edges", e.result_int(HB_RESULT_NUM_BLOCK_EDGES));
  j.field("num_block_vertices", e.result_int(HB_RESULT_NUM_BLOCK_VERTICES));
  j.field("rejected_blocks", e.result_int(HB_RESULT_NUM_REJECTED_BLOCKS));
  if (r.written && !r.written->rejected_vtk.empty()) j.field("rejected_file", r.written->rejected_vtk);
  j.field("library_min_scaled_jacobian", e.result_double(HB_RESULT_HEX_MIN_SCALED_JACOBIAN));
  j.field("library_mean_scaled_jacobian", e.result_double(HB_RESULT_HEX_MEAN_SCALED_JACOBIAN));
  if (r.written && r.written->hex) {
    const HexStats &h = *r.written->hex;
    j.field("hex_nodes", h.num_hex_nodes);
    j.field("min_scaled_jacobian", h.min_sj).field("mean_scaled_jacobian", h.mean_sj);
    j.field("inverted_hexes", h.num_inverted);
    j.field("tet_volume", h.tet_volume).field("hex_volume", h.hex_volume);
    j.field("volume_error", h.volume_error);
    if (h.cad) {
      j.key("cad").begin_object();
      j.field("volume", h.cad->cad_volume).field("boundary_nodes", h.cad->candidates);
      j.field("projected", h.cad->projected).field("refused", h.cad->refused);
      j.field("too_far", h.cad->too_far).field("max_move", h.cad->max_move).field("inner_refit", h.cad->inner_refit);
      j.end_object();
    }
    j.field("valid", h.num_inverted == 0);
  } else {
    j.key("min_scaled_jacobian").null().key("mean_scaled_jacobian").null();
    j.key("volume_error").null().key("valid").null();
  }
  j.end_object();

  j.field("total_seconds", r.total_seconds);
  j.field("peak_rss_mb", peak_rss_mb());
  j.key("outputs").begin_array();
  if (r.written)
    for (const auto &f : r.written->files) j.value(f);
  for (const auto &f : r.extra_files) j.value(f);
  j.end_array();
  j.key("warnings").begin_array();
  for (const auto &w : m.warnings) j.value(w);
  for (const auto &w : log.warnings) j.value(w);
  j.end_array();
  j.field("exit_code", r.exit_code);
  j.end_object();
  return j.str();
}

std::string summary_text(const Engine &e, const RunSummary &r) {
  const TetInput &m = *r.input;
  const RunLog &log = *r.log;
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf, "input   %s: %lld nodes, %lld tets (%s%s%s)\n", r.input_path.c_str(),
                (long long)m.num_nodes(), (long long)m.num_tets(), m.kind.c_str(),
                m.mesher != "none" ? ", meshed by " : "", m.mesher != "none" ? m.mesher.c_str() : "");
  s += buf;
  if (!m.meshing.empty()) s += "meshing " + m.meshing + "\n";
  for (const StageRecord &st : log.stages) {
    std::snprintf(buf, sizeof buf, "%-7s %-31s %8.3f s  %7.1f MB\n", stage_label(st.stage), st.status.c_str(),
                  st.seconds_engine ? *st.seconds_engine : st.seconds, st.peak_rss_mb);
    s += buf;
  }
  const auto ei = e.result_double(HB_RESULT_ENERGY_INIT), es = e.result_double(HB_RESULT_ENERGY_SMOOTH);
  if (ei || es) {
    auto num = [](const std::optional<double> &v) {
      char b[32] = "-";
      if (v) std::snprintf(b, sizeof b, "%.6g", *v);
      return std::string(b);
    };
    std::snprintf(buf, sizeof buf, "energy  %s -> %s", num(ei).c_str(), num(es).c_str());
    s += buf;
    if (auto it = e.result_int(HB_RESULT_SMOOTH_ITERATIONS)) s += " (" + std::to_string(*it) + " iterations)";
    s += "\n";
  }
  if (auto lines = e.result_int(HB_RESULT_NUM_LINES)) {
    const auto v3 = e.result_int(HB_RESULT_NUM_LINES_VALENCE3), v5 = e.result_int(HB_RESULT_NUM_LINES_VALENCE5);
    const auto pts = e.result_int(HB_RESULT_NUM_SINGULAR_POINTS), imp = e.result_int(HB_RESULT_NUM_IMPROPER_FACES);
    std::snprintf(buf, sizeof buf, "graph   %lld singular lines (%lld valence 3, %lld valence 5), %lld points, %lld improper faces\n",
                  (long long)*lines, (long long)v3.value_or(0), (long long)v5.value_or(0), (long long)pts.value_or(0),
                  (long long)imp.value_or(0));
    s += buf;
  }
  if (r.written && r.written->hex) {
    const HexStats &h = *r.written->hex;
    const bool cad = h.cad && h.cad->cad_volume > 0;
    std::snprintf(buf, sizeof buf, "hexes   %lld hexes in %lld blocks, scaled Jacobian min %.3f mean %.3f, volume error %.2e%s%s\n",
                  (long long)h.num_hexes, (long long)h.num_blocks, h.min_sj, h.mean_sj, h.volume_error,
                  cad ? " against the CAD" : "", h.num_inverted ? " (INVERTED hexes)" : "");
    s += buf;
    if (h.cad) {
      std::snprintf(buf, sizeof buf, "cad     %lld of %lld boundary nodes moved onto the CAD (at most %.3g), %lld left (%lld too far)\n",
                    (long long)h.cad->projected, (long long)h.cad->candidates, h.cad->max_move, (long long)h.cad->refused,
                    (long long)h.cad->too_far);
      s += buf;
    }
  }
  if (auto m = e.result_int(HB_RESULT_BLOCK_METHOD)) {
    s += "method  " + std::string(hb_block_method_name(int(*m)));
    if (*m == HB_BLOCKS_BOUNDARY_POLYCUBE) s += " (the fallback: its blocks follow the boundary, not the field's singular lines)";
    s += "\n";
  }
  if (!log.message.empty()) s += "note    " + log.message + "\n";
  std::vector<std::string> files;
  if (r.written) files = r.written->files;
  files.insert(files.end(), r.extra_files.begin(), r.extra_files.end());
  if (files.empty()) s += "wrote   nothing (no hex mesh yet; use --vtk or --json to see the earlier stages)\n";
  for (size_t i = 0; i < files.size(); ++i) s += (i ? "        " : "wrote   ") + files[i] + "\n";
  return s;
}

}  // namespace hbcli
