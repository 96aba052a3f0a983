// hb_set_mesh and the optional CAD classification.
#include <algorithm>
#include <cstdint>
#include <string>

#include "capi/context.h"
#include "capi/input_range.h"
#include "core/timer.h"

namespace {

void refresh_node_arrays(hb_context *ctx) {
  const hb::TetMesh &m = *ctx->mesh;
  ctx->node_kind.assign(m.node_kind.size(), 0);
  ctx->node_normal.assign(3 * m.node_kind.size(), 0.0);
  ctx->removed_tets.assign(m.removed_tets.begin(), m.removed_tets.end());
  for (size_t i = 0; i < m.node_kind.size(); ++i) {
    ctx->node_kind[i] = int32_t(m.node_kind[i]);
    if (i < m.node_normal.size())
      for (int k = 0; k < 3; ++k) ctx->node_normal[3 * i + k] = m.node_normal[i][k];
  }
}

void require_mesh(const hb_context *ctx, const char *what) {
  if (!ctx->mesh) hb::fail(hb::Status::State, std::string(what) + " needs a mesh: call hb_set_mesh first");
}

// A count of entries of `width` values each (4 per tet, 3 per node): the values must be
// countable in int64 (width * n would otherwise wrap: 2^62 + 3 tets read as 3), and the entries
// numbered by the engine's int32 indices.
void check_count(int64_t n, int64_t width, const char *name) {
  if (n < 0) hb::fail(hb::Status::InvalidArgument, std::string(name) + " is negative");
  if (n > INT64_MAX / width)
    hb::fail(hb::Status::InvalidArgument, std::string(name) + " = " + std::to_string(n) + ": " +
                                              std::to_string(width) + " * " + name + " does not fit in int64");
  if (n > INT32_MAX)
    hb::fail(hb::Status::InvalidArgument,
             std::string(name) + " = " + std::to_string(n) + ": more than 2^31-1, the most the engine numbers");
}

void check_nodes(const hb_context *ctx, const int64_t *idx, int64_t count, const char *what) {
  const int64_t nn = ctx->input.num_nodes();
  for (int64_t k = 0; k < count; ++k)
    if (idx[k] < 0 || idx[k] >= nn)
      hb::fail(hb::Status::MeshIndex, std::string(what) + " " + std::to_string(k / (what[0] == 's' ? 2 : 3)) +
                                          " refers to node " + std::to_string(idx[k]) + ", outside [0, " +
                                          std::to_string(nn) + ")");
}

}  // namespace

namespace hbc {
void rebuild_features_if_stale(hb_context *ctx) {
  if (!ctx->features_stale) return;
  // Reported as part of the field stage, which is the call the user made.
  hb::classify_features(*ctx->mesh, ctx->input, ctx->params, ctx->progress(HB_STAGE_FIELD));
  ctx->features_stale = false;
  refresh_node_arrays(ctx);
}
}  // namespace hbc

extern "C" {

HB_API hb_status hb_set_mesh(hb_context *ctx, int64_t num_nodes, const double *xyz, int64_t num_tets,
                             const int64_t *tets) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if ((num_nodes > 0 && !xyz) || (num_tets > 0 && !tets))
    return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_set_mesh: xyz or tets is NULL");
  return hbc::guarded(ctx, [&] {
    check_count(num_nodes, 3, "num_nodes");
    check_count(num_tets, 4, "num_tets");
    ctx->invalidate_from(HB_STAGE_MESH);
    ctx->input = hb::MeshInput();
    ctx->input.xyz.assign(xyz, xyz + 3 * num_nodes);
    ctx->input.tets.assign(tets, tets + 4 * num_tets);
    hb::Timer timer;
    try {
      hbc::check_coordinate_range(ctx->input.xyz);
      ctx->mesh = std::make_unique<hb::TetMesh>(
          hb::build_tet_mesh(ctx->input, ctx->params, ctx->progress(HB_STAGE_MESH)));
    } catch (...) {
      ctx->input = hb::MeshInput();
      throw;
    }
    ctx->features_stale = false;
    ctx->seconds_mesh = timer.seconds();
    refresh_node_arrays(ctx);
    ctx->stage = HB_STAGE_MESH;
  });
}

HB_API hb_status hb_set_node_classification(hb_context *ctx, const int32_t *dim, const int32_t *tag) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (!dim || !tag) return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_set_node_classification: dim or tag is NULL");
  return hbc::guarded(ctx, [&] {
    require_mesh(ctx, "hb_set_node_classification");
    const int64_t n = ctx->input.num_nodes();
    for (int64_t i = 0; i < n; ++i)
      if (dim[i] < 0 || dim[i] > 3)
        hb::fail(hb::Status::Classification,
                 "node " + std::to_string(i) + " has classification dimension " + std::to_string(dim[i]) +
                     ", outside 0..3");
    ctx->input.node_dim.assign(dim, dim + n);
    ctx->input.node_tag.assign(tag, tag + n);
    ctx->features_stale = true;
    ctx->invalidate_from(HB_STAGE_FIELD);
  });
}

HB_API hb_status hb_set_boundary_triangles(hb_context *ctx, int64_t num_triangles, const int64_t *tri,
                                           const int32_t *surface_tag) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (num_triangles > 0 && (!tri || !surface_tag))
    return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_set_boundary_triangles: tri or surface_tag is NULL");
  return hbc::guarded(ctx, [&] {
    require_mesh(ctx, "hb_set_boundary_triangles");
    check_count(num_triangles, 3, "num_triangles");
    check_nodes(ctx, tri, 3 * num_triangles, "triangle");
    ctx->input.tri.assign(tri, tri + 3 * num_triangles);
    ctx->input.tri_tag.assign(surface_tag, surface_tag + num_triangles);
    ctx->features_stale = true;
    ctx->invalidate_from(HB_STAGE_FIELD);
  });
}

HB_API hb_status hb_set_feature_segments(hb_context *ctx, int64_t num_segments, const int64_t *seg,
                                         const int32_t *curve_tag) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (num_segments > 0 && (!seg || !curve_tag))
    return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_set_feature_segments: seg or curve_tag is NULL");
  return hbc::guarded(ctx, [&] {
    require_mesh(ctx, "hb_set_feature_segments");
    check_count(num_segments, 2, "num_segments");
    check_nodes(ctx, seg, 2 * num_segments, "segment");
    ctx->input.seg.assign(seg, seg + 2 * num_segments);
    ctx->input.seg_tag.assign(curve_tag, curve_tag + num_segments);
    ctx->features_stale = true;
    ctx->invalidate_from(HB_STAGE_FIELD);
  });
}

HB_API hb_status hb_set_tet_volumes(hb_context *ctx, const int32_t *volume_tag) {
  if (!ctx) return HB_ERR_NULL_ARGUMENT;
  if (!volume_tag) return hbc::set_error(ctx, HB_ERR_NULL_ARGUMENT, "hb_set_tet_volumes: volume_tag is NULL");
  return hbc::guarded(ctx, [&] {
    require_mesh(ctx, "hb_set_tet_volumes");
    hb::TetMesh &m = *ctx->mesh;
    // The input's order, less the removed slivers (ascending input numbers).
    std::vector<int32_t> kept;
    kept.reserve(m.tets.size());
    const int64_t num_input = int64_t(ctx->input.tets.size() / 4);
    size_t next_removed = 0;
    for (int64_t k = 0; k < num_input; ++k) {
      if (next_removed < m.removed_tets.size() && int64_t(m.removed_tets[next_removed]) == k) {
        ++next_removed;
        continue;
      }
      kept.push_back(volume_tag[k]);
    }
    if (kept.size() != m.tets.size())
      hb::fail(hb::Status::Internal, "hb_set_tet_volumes: the kept tets do not match the mesh");
    std::vector<int32_t> tags = kept;
    std::sort(tags.begin(), tags.end());
    ctx->invalidate_from(HB_STAGE_BLOCKS);
    m.num_volumes = int(std::unique(tags.begin(), tags.end()) - tags.begin());
    m.tet_volume = std::move(kept);
    if (m.num_volumes == 0) m.num_volumes = 1;
  });
}

}  // extern "C"
