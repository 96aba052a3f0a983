// hb_context housekeeping: stage invalidation, progress adapter, error recording.
#include "capi/context.h"

#include <array>

static_assert(int(hb::Status::Internal) == HB_ERR_INTERNAL, "engine and ABI status values differ");
static_assert(int(hb::Status::Cancelled) == HB_ERR_CANCELLED, "engine and ABI status values differ");
static_assert(int(hb::Status::MeshNonManifold) == HB_ERR_MESH_NONMANIFOLD, "engine and ABI status values differ");
static_assert(int(hb::InitMethod::AdvancingFrontQuadratic) == HB_INIT_ADVANCING_FRONT_QUADRATIC, "init methods differ");
static_assert(int(hb::SmoothVariables::RelativeEuler) == HB_SMOOTH_RELATIVE_EULER, "smooth variables differ");
static_assert(int(hb::BlockMethod::Sweep) == HB_BLOCKS_SWEEP && int(hb::BlockMethod::Ring) == HB_BLOCKS_RING &&
                  int(hb::BlockMethod::GraphCells) == HB_BLOCKS_GRAPH_CELLS &&
                  int(hb::BlockMethod::Stepped) == HB_BLOCKS_STEPPED && int(hb::BlockMethod::Polycube) == HB_BLOCKS_POLYCUBE &&
                  int(hb::BlockMethod::BoundaryPolycube) == HB_BLOCKS_BOUNDARY_POLYCUBE &&
                  int(hb::BlockMethod::TetSplit) == HB_BLOCKS_TET_SPLIT,
              "block methods differ");
static_assert(int(hb::HexNodeClass::BlockInterior) == HB_HEX_NODE_BLOCK_INTERIOR &&
                  int(hb::HexNodeClass::BlockFace) == HB_HEX_NODE_BLOCK_FACE &&
                  int(hb::HexNodeClass::Surface) == HB_HEX_NODE_SURFACE &&
                  int(hb::HexNodeClass::Curve) == HB_HEX_NODE_CURVE && int(hb::HexNodeClass::Corner) == HB_HEX_NODE_CORNER,
              "hex node classes differ");

void hb_context::invalidate_from(hb_stage from) {
  if (from <= HB_STAGE_MESH) {
    mesh.reset();
    node_kind.clear();
    node_normal.clear();
    removed_tets.clear();
    seconds_mesh = 0.0;
  }
  if (from <= HB_STAGE_FIELD) {
    field_init.clear();
    energy_init = seconds_field = 0.0;
  }
  if (from <= HB_STAGE_SMOOTH) {
    smooth = hb::SmoothResult();
    seconds_smooth = 0.0;
  }
  if (from <= HB_STAGE_GRAPH) {
    graph.clear();
    graph_arrays = GraphArrays();
    seconds_graph = 0.0;
  }
  if (from <= HB_STAGE_BLOCKS) {
    blocks = hb::BlockMeshResult();
    hex_arrays = HexArrays();
    rejected = RejectedArrays();
    seconds_blocks = 0.0;
  }
  frames_flat.clear();
  if (stage >= from) stage = hb_stage(int(from) - 1);
  // The flattened frames follow the latest field stage still standing.
  const hb::FrameField *latest = stage >= HB_STAGE_SMOOTH ? &smooth.frames
                                 : stage >= HB_STAGE_FIELD ? &field_init : nullptr;
  if (latest) {
    frames_flat.reserve(latest->size() * 4);
    for (const auto &q : *latest) {
      frames_flat.push_back(q.w());
      frames_flat.push_back(q.x());
      frames_flat.push_back(q.y());
      frames_flat.push_back(q.z());
    }
  }
}

void hb_context::flatten_graph() {
  GraphArrays &a = graph_arrays;
  a = GraphArrays();
  auto push3 = [](std::vector<double> &v, const hb::Vec3 &p) { v.insert(v.end(), {p.x(), p.y(), p.z()}); };
  for (const auto &p : graph.points) {
    push3(a.point_xyz, p.position);
    a.point_kind.push_back(int32_t(p.kind));
  }
  a.line_offsets.push_back(0);
  for (const auto &l : graph.lines) {
    for (const auto &p : l.polyline) push3(a.line_xyz, p);
    a.line_offsets.push_back(int64_t(a.line_xyz.size() / 3));
    a.line_valence.push_back(l.valence);
    a.line_kind.push_back(int32_t(l.kind));
    a.line_ends.push_back(l.end[0]);
    a.line_ends.push_back(l.end[1]);
  }
  for (const auto &p : graph.improper_face_centroids) push3(a.improper_xyz, p);
  for (const auto &p : graph.dangling_ends) push3(a.dangling_xyz, p);
}

namespace {

// The hex mesh in the ABI's layout: node xyz, int64 hexes and block corners, hex blocks.
void flatten_hexes(const hb::BlockMeshResult &r, std::vector<double> &node_xyz, std::vector<int64_t> &hexes,
                   std::vector<int32_t> &hex_block, std::vector<int64_t> &block_corners) {
  node_xyz.reserve(r.nodes.size() * 3);
  for (const auto &p : r.nodes) node_xyz.insert(node_xyz.end(), {p.x(), p.y(), p.z()});
  hexes.reserve(r.hexes.size() * 8);
  for (const auto &h : r.hexes)
    for (hb::Index v : h) hexes.push_back(int64_t(v));
  hex_block = r.hex_block;
  for (const auto &b : r.block_corners)
    for (hb::Index v : b) block_corners.push_back(int64_t(v));
}

template <size_t N>
void flatten_ids(const std::vector<std::array<hb::Index, N>> &in, std::vector<int64_t> &out) {
  out.reserve(in.size() * N);
  for (const auto &a : in)
    for (hb::Index v : a) out.push_back(int64_t(v));
}

}  // namespace

void hb_context::keep_rejected(const hb::BlockMeshResult &r) {
  rejected = RejectedArrays();
  flatten_hexes(r, rejected.node_xyz, rejected.hexes, rejected.hex_block, rejected.block_corners);
  rejected.num_blocks = r.num_blocks;
  rejected.present = true;
}

void hb_context::flatten_blocks() {
  HexArrays &a = hex_arrays;
  a = HexArrays();
  flatten_hexes(blocks, a.node_xyz, a.hexes, a.hex_block, a.block_corners);
  for (hb::HexNodeClass c : blocks.node_class) a.node_class.push_back(int32_t(c));
  const hb::BlockTopology &t = blocks.topology;
  flatten_ids(t.face_corners, a.face_corners);
  for (const auto &fb : t.face_blocks) a.face_blocks.insert(a.face_blocks.end(), fb.begin(), fb.end());
  flatten_ids(t.edge_corners, a.edge_corners);
  a.edge_offsets = t.edge_offsets;
  a.edge_nodes.assign(t.edge_nodes.begin(), t.edge_nodes.end());
  a.vertices.assign(t.vertices.begin(), t.vertices.end());
  a.tet_block = blocks.tet_block;
  a.hex_volume = blocks.hex_volume;
  a.hex_volume.resize(blocks.hexes.size(), 0);

  // The entity each boundary node lies on, from the tet mesh's classified boundary.
  std::vector<hb::EntityDim> dims(blocks.node_class.size(), hb::EntityDim::None);
  for (size_t i = 0; i < dims.size(); ++i)
    switch (blocks.node_class[i]) {
      case hb::HexNodeClass::Surface: dims[i] = hb::EntityDim::Surface; break;
      case hb::HexNodeClass::Curve: dims[i] = hb::EntityDim::Curve; break;
      case hb::HexNodeClass::Corner: dims[i] = hb::EntityDim::Corner; break;
      case hb::HexNodeClass::BlockInterior:
      case hb::HexNodeClass::BlockFace: break;
    }
  a.node_entity = hb::nearest_entity_tags(*mesh, input, blocks.nodes, dims, params.num_threads);
}

hb::Progress hb_context::progress(hb_stage s) const {
  if (!progress_fn) return hb::Progress();
  hb_progress_fn fn = progress_fn;
  void *user = progress_user;
  return hb::Progress(
      [fn, user](int st, double fraction, const char *message) {
        return fn(user, hb_stage(st), fraction, message) == 0;
      },
      int(s));
}

namespace hbc {

hb_status set_error(hb_context *ctx, hb_status status, const std::string &message) {
  if (ctx) {
    try {
      ctx->last_error = message;
    } catch (...) {
      ctx->last_error.clear();
    }
  }
  return status;
}

}  // namespace hbc
