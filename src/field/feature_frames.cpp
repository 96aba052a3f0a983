// Frames fixed by the CAD features: curves (tangent + the two side normals) and corners.
#include <algorithm>
#include <vector>

#include "field/field_internal.h"

namespace hb {

Index assign_feature_frames(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned) {
  const Index n = mesh.num_nodes();
  Index count = 0;
  for (Index v = 0; v < n; ++v) {
    if (mesh.node_kind[v] != NodeKind::Curve) continue;
    field[v] = curve_frame(mesh.node_tangent[v], mesh.node_side_normals[v][0], mesh.node_side_normals[v][1]);
    assigned[v] = 1;
    ++count;
  }
  // A corner takes the frame best aligned with its incident curves: the mean, through G, of the
  // frames of the curve nodes next to it (each already aligned with its own curve's tangent).
  std::vector<Quat> frames;
  std::vector<double> weights;
  for (Index v = 0; v < n; ++v) {
    if (mesh.node_kind[v] != NodeKind::Corner) continue;
    frames.clear();
    weights.clear();
    for (Index k = mesh.node_edge_offsets[v]; k < mesh.node_edge_offsets[v + 1]; ++k) {
      const Index e = mesh.node_edges[k];
      if (mesh.edge_curve[e] < 0) continue;
      const Index w = mesh.edges[e][0] == v ? mesh.edges[e][1] : mesh.edges[e][0];
      if (mesh.node_kind[w] != NodeKind::Curve) continue;
      frames.push_back(field[w]);
      weights.push_back(1.0);
    }
    if (frames.empty()) {
      // Corner joined only to corners (a curve of one segment): use the incident feature edges.
      for (Index k = mesh.node_edge_offsets[v]; k < mesh.node_edge_offsets[v + 1]; ++k) {
        const Index e = mesh.node_edges[k];
        if (mesh.edge_curve[e] < 0) continue;
        const Index w = mesh.edges[e][0] == v ? mesh.edges[e][1] : mesh.edges[e][0];
        frames.push_back(frame_from_normal((mesh.points[w] - mesh.points[v]).normalized()));
        weights.push_back(1.0);
      }
    }
    field[v] = frames.empty() ? Quat::Identity() : interpolate_frames(frames.data(), weights.data(), int(frames.size()));
    assigned[v] = 1;
    ++count;
  }
  return count;
}

void seed_featureless_components(const TetMesh &mesh, FrameField &field, std::vector<char> &assigned) {
  const Index n = mesh.num_nodes();
  // Components through mesh edges; a component is seeded when none of its nodes is assigned.
  std::vector<Index> comp(n, -1);
  std::vector<Index> stack;
  for (Index s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    comp[s] = s;
    stack.assign(1, s);
    bool has_assigned = false;
    Index seed = -1;
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      has_assigned = has_assigned || assigned[v];
      if (mesh.node_kind[v] != NodeKind::Inner && (seed < 0 || v < seed)) seed = v;
      for (Index k = mesh.node_edge_offsets[v]; k < mesh.node_edge_offsets[v + 1]; ++k) {
        const Index e = mesh.node_edges[k];
        const Index w = mesh.edges[e][0] == v ? mesh.edges[e][1] : mesh.edges[e][0];
        if (comp[w] < 0) {
          comp[w] = s;
          stack.push_back(w);
        }
      }
    }
    if (has_assigned) continue;
    if (seed < 0) seed = s;
    const Vec3 nrm = mesh.node_normal[seed];
    field[seed] = nrm.squaredNorm() > 0.5 ? frame_from_normal(nrm) : Quat::Identity();
    assigned[seed] = 1;
  }
}

Quat neighbour_frame(const TetMesh &mesh, const FrameField &field, const std::vector<char> &assigned, Index v) {
  Quat frames[64];
  double weights[64];
  int m = 0;
  std::vector<Quat> more_frames;
  std::vector<double> more_weights;
  for (Index k = mesh.node_edge_offsets[v]; k < mesh.node_edge_offsets[v + 1]; ++k) {
    const Index e = mesh.node_edges[k];
    const Index w = mesh.edges[e][0] == v ? mesh.edges[e][1] : mesh.edges[e][0];
    if (!assigned[w]) continue;
    const double d = (mesh.points[w] - mesh.points[v]).norm();
    const double weight = 1.0 / std::max(d, 1e-300);
    if (m < 64) {
      frames[m] = field[w];
      weights[m] = weight;
      ++m;
    } else {
      more_frames.push_back(field[w]);
      more_weights.push_back(weight);
    }
  }
  Quat q;
  if (more_frames.empty()) {
    q = interpolate_frames(frames, weights, m);
  } else {
    more_frames.insert(more_frames.begin(), frames, frames + m);
    more_weights.insert(more_weights.begin(), weights, weights + m);
    q = interpolate_frames(more_frames.data(), more_weights.data(), int(more_frames.size()));
  }
  if (mesh.node_kind[v] == NodeKind::Surface) q = snap_axis_to(q, mesh.node_normal[v]);
  return q;
}

}  // namespace hb
