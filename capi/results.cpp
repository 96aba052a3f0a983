// Results by key: scalars (hb_get_result_*) and context-owned arrays (hb_get_array_*).
#include <string>

#include "capi/context.h"

namespace {

// Which stage must have completed for a result to exist.
hb_status need(const hb_context *ctx, hb_stage stage) { return ctx->stage >= stage ? HB_OK : HB_ERR_NO_RESULT; }
// The rejected structure exists only after hb_mesh_blocks failed with HB_ERR_BLOCKS.
hb_status rejected(const hb_context *ctx) { return ctx->rejected.present ? HB_OK : HB_ERR_NO_RESULT; }

struct Scalar {
  hb_status status;
  bool is_int;
  double value;
};

Scalar scalar(const hb_context *ctx, hb_result key) {
  const hb::TetMesh *m = ctx->mesh.get();
  const hb::SingularityGraph &g = ctx->graph;
  auto count_lines = [&](int valence) {
    int64_t n = 0;
    for (const auto &l : g.lines)
      if (l.kind == hb::LineKind::Inner && (valence == 0 || l.valence == valence)) ++n;
    return double(n);
  };
  switch (key) {
    case HB_RESULT_ENUM_MIN_:
    case HB_RESULT_ENUM_MAX_:
      break;
    case HB_RESULT_NUM_NODES: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_nodes()) : 0};
    case HB_RESULT_NUM_TETS: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_tets()) : 0};
    case HB_RESULT_NUM_EDGES: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_edges()) : 0};
    case HB_RESULT_NUM_BOUNDARY_TRIANGLES:
      return {need(ctx, HB_STAGE_MESH), true, m ? double(m->boundary_faces.size()) : 0};
    case HB_RESULT_NUM_SURFACES: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_surfaces) : 0};
    case HB_RESULT_NUM_CURVES: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_curves) : 0};
    case HB_RESULT_NUM_CORNERS: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_corners) : 0};
    case HB_RESULT_NUM_REORIENTED_TETS: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_reoriented) : 0};
    case HB_RESULT_NUM_REMOVED_SLIVERS:
      return {need(ctx, HB_STAGE_MESH), true, m ? double(m->removed_tets.size()) : 0};
    case HB_RESULT_NUM_VOLUMES: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_volumes) : 0};
    case HB_RESULT_NUM_COMPONENTS: return {need(ctx, HB_STAGE_MESH), true, m ? double(m->num_components) : 0};
    case HB_RESULT_MEAN_EDGE_LENGTH: return {need(ctx, HB_STAGE_MESH), false, m ? m->mean_edge_length : 0};
    case HB_RESULT_SECONDS_MESH: return {need(ctx, HB_STAGE_MESH), false, ctx->seconds_mesh};
    case HB_RESULT_ENERGY_INIT: return {need(ctx, HB_STAGE_FIELD), false, ctx->energy_init};
    case HB_RESULT_SECONDS_FIELD: return {need(ctx, HB_STAGE_FIELD), false, ctx->seconds_field};
    case HB_RESULT_ENERGY_SMOOTH:
      return {need(ctx, HB_STAGE_SMOOTH), false,
              ctx->smooth.energy_history.empty() ? 0.0 : ctx->smooth.energy_history.back()};
    case HB_RESULT_SMOOTH_ITERATIONS: return {need(ctx, HB_STAGE_SMOOTH), true, double(ctx->smooth.iterations)};
    case HB_RESULT_SECONDS_SMOOTH: return {need(ctx, HB_STAGE_SMOOTH), false, ctx->seconds_smooth};
    case HB_RESULT_NUM_SINGULAR_FACES: return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_singular_faces)};
    case HB_RESULT_NUM_IMPROPER_FACES: return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_improper_faces)};
    case HB_RESULT_NUM_SINGULAR_TETS: return {need(ctx, HB_STAGE_GRAPH), true, double(g.singular_tets.size())};
    case HB_RESULT_NUM_SINGULAR_POINTS: return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_inner_points)};
    case HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS:
      return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_boundary_points)};
    case HB_RESULT_NUM_LINES: return {need(ctx, HB_STAGE_GRAPH), true, count_lines(0)};
    case HB_RESULT_NUM_LINES_VALENCE3: return {need(ctx, HB_STAGE_GRAPH), true, count_lines(3)};
    case HB_RESULT_NUM_LINES_VALENCE5: return {need(ctx, HB_STAGE_GRAPH), true, count_lines(5)};
    case HB_RESULT_NUM_DANGLING_ENDS: return {need(ctx, HB_STAGE_GRAPH), true, double(g.dangling_ends.size())};
    case HB_RESULT_NUM_BOUNDARY_LINES: return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_boundary_lines)};
    case HB_RESULT_SECONDS_GRAPH: return {need(ctx, HB_STAGE_GRAPH), false, ctx->seconds_graph};
    case HB_RESULT_NUM_BLOCKS: return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.num_blocks)};
    case HB_RESULT_NUM_HEXES: return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.hexes.size())};
    case HB_RESULT_HEX_MIN_SCALED_JACOBIAN:
      return {need(ctx, HB_STAGE_BLOCKS), false, ctx->blocks.min_scaled_jacobian};
    case HB_RESULT_HEX_MEAN_SCALED_JACOBIAN:
      return {need(ctx, HB_STAGE_BLOCKS), false, ctx->blocks.mean_scaled_jacobian};
    case HB_RESULT_SECONDS_BLOCKS: return {need(ctx, HB_STAGE_BLOCKS), false, ctx->seconds_blocks};
    case HB_RESULT_NUM_IGNORED_LINES:
      return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.num_ignored_lines)};
    case HB_RESULT_NUM_TURNING_POINTS: return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_turning_points)};
    case HB_RESULT_NUM_IMPROPER_FACES_IN_POINTS:
      return {need(ctx, HB_STAGE_GRAPH), true, double(g.num_improper_faces_in_points)};
    case HB_RESULT_NUM_BLOCK_FACES:
      return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.topology.face_corners.size())};
    case HB_RESULT_NUM_BLOCK_EDGES:
      return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.topology.edge_corners.size())};
    case HB_RESULT_NUM_BLOCK_VERTICES:
      return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.topology.vertices.size())};
    case HB_RESULT_NUM_REJECTED_BLOCKS: return {rejected(ctx), true, double(ctx->rejected.num_blocks)};
    case HB_RESULT_BLOCK_METHOD: return {need(ctx, HB_STAGE_BLOCKS), true, double(ctx->blocks.method)};
  }
  return {HB_ERR_UNKNOWN_KEY, false, 0};
}

enum class Type { Double, Int32, Int64 };

struct ArrayRef {
  hb_status status;
  Type type;
  const void *data;
  int64_t count;
};

template <class T>
ArrayRef ref(hb_status s, Type t, const std::vector<T> &v) {
  return {s, t, v.data(), int64_t(v.size())};
}

ArrayRef array(const hb_context *ctx, hb_array key) {
  const auto &c = ctx->graph_arrays;
  const auto &h = ctx->hex_arrays;
  switch (key) {
    case HB_ARRAY_ENUM_MIN_:
    case HB_ARRAY_ENUM_MAX_:
      break;
    case HB_ARRAY_NODE_KIND: return ref(need(ctx, HB_STAGE_MESH), Type::Int32, ctx->node_kind);
    case HB_ARRAY_NODE_NORMAL: return ref(need(ctx, HB_STAGE_MESH), Type::Double, ctx->node_normal);
    case HB_ARRAY_FRAMES: return ref(need(ctx, HB_STAGE_FIELD), Type::Double, ctx->frames_flat);
    case HB_ARRAY_ENERGY_HISTORY: return ref(need(ctx, HB_STAGE_SMOOTH), Type::Double, ctx->smooth.energy_history);
    case HB_ARRAY_SINGULAR_TETS: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int64, ctx->graph.singular_tets);
    case HB_ARRAY_POINT_XYZ: return ref(need(ctx, HB_STAGE_GRAPH), Type::Double, c.point_xyz);
    case HB_ARRAY_POINT_KIND: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int32, c.point_kind);
    case HB_ARRAY_LINE_OFFSETS: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int64, c.line_offsets);
    case HB_ARRAY_LINE_XYZ: return ref(need(ctx, HB_STAGE_GRAPH), Type::Double, c.line_xyz);
    case HB_ARRAY_LINE_VALENCE: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int32, c.line_valence);
    case HB_ARRAY_LINE_KIND: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int32, c.line_kind);
    case HB_ARRAY_LINE_ENDS: return ref(need(ctx, HB_STAGE_GRAPH), Type::Int64, c.line_ends);
    case HB_ARRAY_IMPROPER_FACE_XYZ: return ref(need(ctx, HB_STAGE_GRAPH), Type::Double, c.improper_xyz);
    case HB_ARRAY_DANGLING_XYZ: return ref(need(ctx, HB_STAGE_GRAPH), Type::Double, c.dangling_xyz);
    case HB_ARRAY_HEX_NODE_XYZ: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Double, ctx->hex_arrays.node_xyz);
    case HB_ARRAY_HEX_NODE_CLASS: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, ctx->hex_arrays.node_class);
    case HB_ARRAY_HEXES: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, ctx->hex_arrays.hexes);
    case HB_ARRAY_HEX_BLOCK: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, ctx->hex_arrays.hex_block);
    case HB_ARRAY_HEX_NODE_ENTITY:
      return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, ctx->hex_arrays.node_entity);
    case HB_ARRAY_BLOCK_CORNERS:
      return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, ctx->hex_arrays.block_corners);
    case HB_ARRAY_BLOCK_FACE_CORNERS: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, h.face_corners);
    case HB_ARRAY_BLOCK_FACE_BLOCKS: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, h.face_blocks);
    case HB_ARRAY_BLOCK_EDGE_CORNERS: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, h.edge_corners);
    case HB_ARRAY_BLOCK_EDGE_OFFSETS: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, h.edge_offsets);
    case HB_ARRAY_BLOCK_EDGE_NODES: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, h.edge_nodes);
    case HB_ARRAY_BLOCK_VERTICES: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int64, h.vertices);
    case HB_ARRAY_HEX_VOLUME: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, h.hex_volume);
    case HB_ARRAY_TET_BLOCK: return ref(need(ctx, HB_STAGE_BLOCKS), Type::Int32, h.tet_block);
    case HB_ARRAY_REMOVED_TETS: return ref(need(ctx, HB_STAGE_MESH), Type::Int64, ctx->removed_tets);
    case HB_ARRAY_REJECTED_HEX_NODE_XYZ: return ref(rejected(ctx), Type::Double, ctx->rejected.node_xyz);
    case HB_ARRAY_REJECTED_HEXES: return ref(rejected(ctx), Type::Int64, ctx->rejected.hexes);
    case HB_ARRAY_REJECTED_HEX_BLOCK: return ref(rejected(ctx), Type::Int32, ctx->rejected.hex_block);
    case HB_ARRAY_REJECTED_BLOCK_CORNERS: return ref(rejected(ctx), Type::Int64, ctx->rejected.block_corners);
  }
  return {HB_ERR_UNKNOWN_KEY, Type::Double, nullptr, 0};
}

const char *type_name(Type t) { return t == Type::Double ? "double" : t == Type::Int32 ? "int32" : "int64"; }

template <class T>
hb_status get_array(const hb_context *ctx, hb_array key, const T **data, int64_t *count, Type want) {
  if (!ctx || !data || !count) return HB_ERR_NULL_ARGUMENT;
  *data = nullptr;
  *count = 0;
  const ArrayRef r = array(ctx, key);
  if (r.status == HB_ERR_UNKNOWN_KEY) return r.status;
  if (r.type != want) {
    ctx->last_error = std::string("array key ") + std::to_string(int(key)) + " holds " + type_name(r.type) +
                      " values: use hb_get_array_" + type_name(r.type);
    return HB_ERR_WRONG_TYPE;
  }
  if (r.status != HB_OK) return r.status;
  *data = static_cast<const T *>(r.data);
  *count = r.count;
  return HB_OK;
}

}  // namespace

extern "C" {

HB_API hb_status hb_get_result_int(const hb_context *ctx, hb_result key, int64_t *value) {
  if (!ctx || !value) return HB_ERR_NULL_ARGUMENT;
  const Scalar s = scalar(ctx, key);
  if (s.status == HB_ERR_UNKNOWN_KEY) return s.status;
  if (!s.is_int) return HB_ERR_WRONG_TYPE;
  if (s.status != HB_OK) return s.status;
  *value = int64_t(s.value);
  return HB_OK;
}

HB_API hb_status hb_get_result_double(const hb_context *ctx, hb_result key, double *value) {
  if (!ctx || !value) return HB_ERR_NULL_ARGUMENT;
  const Scalar s = scalar(ctx, key);
  if (s.status == HB_ERR_UNKNOWN_KEY) return s.status;
  if (s.is_int) return HB_ERR_WRONG_TYPE;
  if (s.status != HB_OK) return s.status;
  *value = s.value;
  return HB_OK;
}

HB_API hb_status hb_get_array_double(const hb_context *ctx, hb_array key, const double **data, int64_t *count) {
  return get_array(ctx, key, data, count, Type::Double);
}
HB_API hb_status hb_get_array_int32(const hb_context *ctx, hb_array key, const int32_t **data, int64_t *count) {
  return get_array(ctx, key, data, count, Type::Int32);
}
HB_API hb_status hb_get_array_int64(const hb_context *ctx, hb_array key, const int64_t **data, int64_t *count) {
  return get_array(ctx, key, data, count, Type::Int64);
}

}  // extern "C"
