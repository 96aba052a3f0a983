// The opaque hb_context behind the ABI: parameters, the mesh, and each stage's results.
// capi/ is the only code that knows both the public header and the engine.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "blocks/block_mesh.h"
#include "core/error.h"
#include "core/params.h"
#include "core/progress.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "hexblocks/hexblocks.h"
#include "mesh/nearest_entity.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"

struct hb_context {
  hb::Params params;
  hb_progress_fn progress_fn = nullptr;
  void *progress_user = nullptr;
  mutable std::string last_error;  // getters on a const context may explain a failure
  hb_stage stage = HB_STAGE_NONE;

  // Input as given, and the validated mesh. features_stale: classification or feature
  // parameters changed since the features were derived.
  hb::MeshInput input;
  std::unique_ptr<hb::TetMesh> mesh;
  bool features_stale = false;
  double feature_angle_used = 0.0;
  double seconds_mesh = 0.0;

  // Stage results, flattened in the ABI's layout.
  std::vector<int32_t> node_kind;
  std::vector<double> node_normal;
  std::vector<int64_t> removed_tets;  // HB_ARRAY_REMOVED_TETS
  hb::FrameField field_init;
  double energy_init = 0.0, seconds_field = 0.0;
  hb::SmoothResult smooth;
  double seconds_smooth = 0.0;
  std::vector<double> frames_flat;  // of the latest field stage
  hb::SingularityGraph graph;
  double seconds_graph = 0.0;
  struct GraphArrays {
    std::vector<double> point_xyz, line_xyz, improper_xyz, dangling_xyz;
    std::vector<int32_t> point_kind, line_valence, line_kind;
    std::vector<int64_t> line_offsets, line_ends;
  } graph_arrays;
  void flatten_graph();
  // hb_mesh_blocks: the engine's result and its arrays in the ABI's layout (int64 hexes).
  hb::BlockMeshResult blocks;
  double seconds_blocks = 0.0;
  struct HexArrays {
    std::vector<double> node_xyz;
    std::vector<int32_t> node_class, hex_block;
    std::vector<int32_t> node_entity;  // CAD tag of the entity of each node's class, or -1
    std::vector<int64_t> hexes;
    std::vector<int64_t> block_corners;  // 8 hex node indices per block
    // The block structure's cell complex (blocks/block_topology.h) and the tets' blocks.
    std::vector<int64_t> face_corners, edge_corners, edge_offsets, edge_nodes, vertices;
    std::vector<int32_t> face_blocks, tet_block;
    std::vector<int32_t> hex_volume;  // per hex, its volume's tag (0 with one volume)
  } hex_arrays;
  void flatten_blocks();  // also finds node_entity (needs mesh and input)
  // The structure hb_mesh_blocks refused with HB_ERR_BLOCKS, until the next run of that stage
  // or an earlier one (present: there is one; its hexes may be empty).
  struct RejectedArrays {
    bool present = false;
    int num_blocks = 0;
    std::vector<double> node_xyz;
    std::vector<int64_t> hexes, block_corners;
    std::vector<int32_t> hex_block;
  } rejected;
  void keep_rejected(const hb::BlockMeshResult &r);

  // Discards every result of `from` and the stages after it.
  void invalidate_from(hb_stage from);
  hb::Progress progress(hb_stage stage) const;
};

namespace hbc {

// Runs f, turning every exception into a status and ctx->last_error. Nothing escapes.
template <class F>
hb_status guarded(hb_context *ctx, F &&f);

hb_status set_error(hb_context *ctx, hb_status status, const std::string &message);

}  // namespace hbc

#include "capi/guarded.inl"
