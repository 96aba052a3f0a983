// Eq. 3 of the paper: how steady the field is around a candidate node.
#include <algorithm>

#include "field/field_internal.h"
#include "mesh/spatial_grid.h"

namespace hb {

double steadiness_integral(const TetMesh &mesh, const SpatialGrid &grid, const FrameField &field,
                           const std::vector<char> &assigned, Index v, const Quat &fv, double radius,
                           std::vector<std::pair<double, double>> &scratch) {
  // (r_i, d_i) for the assigned nodes of B(v, radius). The integrand max_{r_i <= r} d_i is a
  // step function of r, so the integral is a sum over the sorted radii.
  scratch.clear();
  grid.for_each_in_ball(mesh.points[v], radius, [&](Index w, double dist2) {
    if (assigned[w]) scratch.emplace_back(std::sqrt(dist2), frame_distance(field[w], fv));
  });
  std::sort(scratch.begin(), scratch.end());
  double integral = 0.0, running_max = 0.0;
  for (size_t i = 0; i < scratch.size(); ++i) {
    running_max = std::max(running_max, scratch[i].second);
    const double next = i + 1 < scratch.size() ? scratch[i + 1].first : radius;
    integral += running_max * (next - scratch[i].first);
  }
  return integral;
}

}  // namespace hb
