// Second half of build_tet_mesh(): surfaces, curves, corners, node kinds, normals, tangents,
// boundary distance. Separate from the topology so that a new classification or feature angle
// only redoes this part.
#include "core/parallel.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

void classify_features_impl(TetMesh &m, const MeshInput &in, const Params &params,
                            const ProgressSpan &span) {
  const int threads = resolve_threads(params.num_threads);
  span.report(0.0, "classifying the boundary surfaces");
  bool surfaces_done = false;
  if (in.has_classification()) {
    check_classification_arrays(m, in);
    surfaces_done = cad_surfaces(m, in, params.feature_angle_deg);
  } else if (!in.tri.empty()) {
    // Surface tags without node classification: the surfaces are the tagged ones, the curves
    // and corners follow from where the surfaces meet.
    MeshInput tags_only;
    tags_only.node_dim.assign(m.points.size(), 2);
    tags_only.node_tag.assign(m.points.size(), 0);
    tags_only.tri = in.tri;
    tags_only.tri_tag = in.tri_tag;
    check_classification_arrays(m, tags_only);
    surfaces_done = cad_surfaces(m, tags_only, params.feature_angle_deg);
  }
  if (!surfaces_done) derive_surfaces(m, params.feature_angle_deg);
  span.report(0.25, "finding curves and corners");
  const std::vector<int8_t> dir = build_curves_and_kinds(m, in);
  span.report(0.4, "computing normals and tangents");
  compute_normals_and_tangents(m, dir);
  span.report(0.5, "computing distances to the boundary");
  compute_boundary_distance(m, threads);
  span.report(1.0, "features classified");
}

}  // namespace detail

void classify_features(TetMesh &mesh, const MeshInput &input, const Params &params,
                       const Progress &progress) {
  detail::classify_features_impl(mesh, input, params, {progress, 0.0, 1.0});
}

TetMesh build_tet_mesh(const MeshInput &input, const Params &params, const Progress &progress) {
  // Topology is ~60% of the time on large meshes, features (mostly distances) the rest.
  TetMesh m = detail::build_topology_impl(input, {progress, 0.0, 0.6}, resolve_threads(params.num_threads));
  detail::classify_features_impl(m, input, params, {progress, 0.6, 1.0});
  return m;
}

}  // namespace hb
