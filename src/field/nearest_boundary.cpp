// The simple initialization the paper compares against (Fig. 5): every inner node takes the
// frame of its nearest boundary node (among the boundary nodes that have one).
#include <vector>

#include "field/field_internal.h"
#include "mesh/spatial_grid.h"

namespace hb {

void nearest_boundary_fill(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned) {
  std::vector<Vec3> boundary_points;
  std::vector<Index> boundary_nodes;
  for (Index v = 0; v < mesh.num_nodes(); ++v)
    if (mesh.is_boundary_node(v) && assigned[v]) {
      boundary_points.push_back(mesh.points[v]);
      boundary_nodes.push_back(v);
    }
  const SpatialGrid grid(boundary_points, mesh.mean_edge_length);
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    if (assigned[v]) continue;
    field[v] = field[boundary_nodes[grid.nearest(mesh.points[v])]];
    assigned[v] = 1;
  }
}

}  // namespace hb
