// hb_init_field: feature frames, then the surfaces and the volume by the chosen method.
#include <string>
#include <vector>

#include "field/field_internal.h"

namespace hb {

FrameField init_field(const TetMesh &mesh, const Params &params, const Progress &progress) {
  const Index n = mesh.num_nodes();
  FrameField field(n, Quat::Identity());
  std::vector<char> assigned(n, 0);
  progress.report(0.0, "feature frames");
  assign_feature_frames(mesh, field, assigned);
  seed_featureless_components(mesh, field, assigned);
  const bool fill_volume = params.init_method != InitMethod::NearestBoundary;
  // The nearest-boundary method still needs the surfaces' rotation about their normal: the
  // front fills the surfaces, then every inner node copies its nearest boundary frame.
  advancing_front(mesh, params, progress, field, assigned,
                  params.init_method == InitMethod::AdvancingFrontQuadratic, fill_volume);
  if (!fill_volume) nearest_boundary_fill(mesh, field, assigned);
  progress.report(1.0, "advancing front");
  for (Index v = 0; v < n; ++v)
    if (!assigned[v]) fail(Status::Internal, "node " + std::to_string(v) + " got no frame");
  return field;
}

}  // namespace hb
