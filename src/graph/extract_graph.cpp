// hb_extract_graph: singular faces, tets, points and lines of the smoothed field (Section 4).
#include "graph/boundary_lines.h"
#include "graph/inner_lines.h"

namespace hb {

SingularityGraph extract_graph(const TetMesh &mesh, const FrameField &field, const Params &params,
                               const Progress &progress) {
  SingularityGraph graph;
  progress.report(0.0, "singular faces");
  const FaceSingularities fs = find_singular_faces(mesh, field, params.num_threads);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (fs.type[f] != FaceType::Regular) ++graph.num_singular_faces;
  build_inner_lines(mesh, field, fs, graph, progress);
  smooth_polylines(graph, 10);
  build_boundary_lines(mesh, field, fs, params, graph, progress);
  progress.report(1.0, "singularity graph");
  return graph;
}

}  // namespace hb
