#include "blocks/methods/boundary_polycube/polycube_charts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "blocks/methods/boundary_polycube/boundary_triangles.h"
#include "blocks/methods/boundary_polycube/chart_axes.h"
#include "blocks/methods/boundary_polycube/polycube_graphcut.h"
#include "blocks/methods/boundary_polycube/polycube_repair.h"
#include "blocks/methods/boundary_polycube/polycube_validity.h"
#include "core/error.h"

namespace hb {

namespace {

constexpr int kNoLabel = -1;

using Boundary = BoundaryTriangles;

Vec3 direction(const Mat3 &frame, int label) { return label_direction(frame, label); }

// How well the boundary follows a frame: the area-weighted cubic harmonic sum_k (n . a_k)^4,
// 1 where a face is aligned with an axis and 1/3 at the worst orientation.
double alignment(const Boundary &b, const Mat3 &frame) {
  double s = 0;
  for (size_t t = 0; t < b.normal.size(); ++t) {
    const Vec3 p = frame.transpose() * b.normal[t];
    s += b.area[t] * (std::pow(p.x(), 4) + std::pow(p.y(), 4) + std::pow(p.z(), 4));
  }
  return s;
}

// The global frame: the best-aligned among the identity and up to 256 field frames at boundary
// nodes spread evenly by index (the field is normal-aligned there, so flat CAD faces propose
// their own axes). Deterministic: the first best wins.
Mat3 choose_frame(const TetMesh &mesh, const FrameField &field, const Boundary &b) {
  std::vector<Index> nodes;
  for (const auto &t : mesh.boundary_tris) nodes.insert(nodes.end(), t.begin(), t.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  Mat3 best = Mat3::Identity();
  double best_score = alignment(b, best);
  const size_t stride = std::max<size_t>(1, nodes.size() / 256);
  for (size_t i = 0; i < nodes.size(); i += stride) {
    const Mat3 f = to_matrix(field[size_t(nodes[i])]);
    const double s = alignment(b, f);
    if (s > best_score) best_score = s, best = f;
  }
  return best;
}

// Iterated conditional modes on fidelity (1 - n . d) plus compactness: the share of the
// triangle's perimeter that borders another label, weighted by kCompactness. Labels a triangle
// faces away from are never taken.
void smooth_labels(const Boundary &b, const Mat3 &frame, std::vector<int> &label) {
  constexpr double kCompactness = 0.3;
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool changed = false;
    for (size_t t = 0; t < label.size(); ++t) {
      const double perimeter = b.edge_length[t][0] + b.edge_length[t][1] + b.edge_length[t][2];
      if (!(perimeter > 0)) continue;
      int best = label[t];
      double best_cost = 1e300;
      for (int l = 0; l < 6; ++l) {
        const double nd = b.normal[t].dot(direction(frame, l));
        if (!(nd > 0)) continue;
        double border = 0;
        for (int i = 0; i < 3; ++i) {
          const Index o = b.neighbour[t][size_t(i)];
          if (o >= 0 && label[size_t(o)] != l) border += b.edge_length[t][size_t(i)];
        }
        const double cost = (1 - nd) + kCompactness * border / perimeter;
        if (cost < best_cost - 1e-12) best_cost = cost, best = l;
      }
      if (best != label[t]) label[t] = best, changed = true;
    }
    if (!changed) return;
  }
}

// Charts smaller than min_area take the neighbouring label they share the longest border with
// (among labels the chart faces on average). Returns whether a label changed.
bool absorb_small_charts(const TetMesh &mesh, const Boundary &b, const Mat3 &frame, double min_area,
                         std::vector<int> &label) {
  std::vector<Index> chart;
  const Index n = label_charts(mesh, label, chart);
  std::vector<double> area(size_t(n), 0.0);
  std::vector<std::array<double, 6>> border(size_t(n), std::array<double, 6>{});
  std::vector<std::array<double, 6>> facing(size_t(n), std::array<double, 6>{});
  for (size_t t = 0; t < label.size(); ++t) {
    const size_t c = size_t(chart[t]);
    area[c] += b.area[t];
    for (int l = 0; l < 6; ++l) facing[c][size_t(l)] += b.area[t] * b.normal[t].dot(direction(frame, l));
    for (int i = 0; i < 3; ++i) {
      const Index o = b.neighbour[t][size_t(i)];
      if (o >= 0 && chart[size_t(o)] != chart[t]) border[c][size_t(label[size_t(o)])] += b.edge_length[t][size_t(i)];
    }
  }
  std::vector<int> to(size_t(n), kNoLabel);
  for (size_t c = 0; c < size_t(n); ++c) {
    if (!(area[c] < min_area)) continue;
    double longest = 0;
    for (int l = 0; l < 6; ++l)
      if (border[c][size_t(l)] > longest && facing[c][size_t(l)] > 0) longest = border[c][size_t(l)], to[c] = l;
  }
  bool changed = false;
  for (size_t t = 0; t < label.size(); ++t)
    if (to[size_t(chart[t])] != kNoLabel) label[t] = to[size_t(chart[t])], changed = true;
  return changed;
}

// Where +k and -k meet at a node, the side with less area around that node takes, triangle by
// triangle, its best label of another axis. Returns whether a label changed over the pass (a
// triangle between two such nodes may be moved off one axis and back onto it).
bool separate_opposites(const TetMesh &mesh, const Boundary &b, const Mat3 &frame, std::vector<int> &label) {
  const std::vector<int> before = label;
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    for (int k = 0; k < 3; ++k) {
      double plus = 0, minus = 0;
      for (Index i = mesh.node_btri_offsets[size_t(v)]; i < mesh.node_btri_offsets[size_t(v) + 1]; ++i) {
        const size_t t = size_t(mesh.node_btris[size_t(i)]);
        if (label[t] == 2 * k) plus += b.area[t];
        if (label[t] == 2 * k + 1) minus += b.area[t];
      }
      if (!(plus > 0 && minus > 0)) continue;
      const int loser = plus < minus ? 2 * k : 2 * k + 1;
      for (Index i = mesh.node_btri_offsets[size_t(v)]; i < mesh.node_btri_offsets[size_t(v) + 1]; ++i) {
        const size_t t = size_t(mesh.node_btris[size_t(i)]);
        if (label[t] != loser) continue;
        int best = kNoLabel;
        double best_nd = -2;
        for (int l = 0; l < 6; ++l) {
          const double nd = b.normal[t].dot(direction(frame, l));
          if (l / 2 != k && nd > best_nd) best_nd = nd, best = l;
        }
        label[t] = best;
      }
    }
  }
  return label != before;
}

// A triangle of axis i whose three corners all lie on the charts of another axis k, joined
// through the boundary, would get one u_k at all three corners on top of its own u_i: it
// collapses to a segment. It takes the axis-k label most frequent around its corners.
bool absorb_pinched_triangles(const TetMesh &mesh, std::vector<int> &label) {
  std::vector<int> tri_axis(label.size());
  for (size_t b = 0; b < label.size(); ++b) tri_axis[b] = label[b] / 2;
  ChartAxes axes = chart_axes(mesh, tri_axis);
  bool changed = false;
  for (size_t b = 0; b < label.size(); ++b) {
    const auto &t = mesh.boundary_tris[b];
    for (int k = 0; k < 3; ++k) {
      if (k == label[b] / 2) continue;
      bool pinched = true;
      for (Index v : t) pinched = pinched && axes.joined(k, v, t[0]);
      if (!pinched) continue;
      std::array<int, 2> votes{{0, 0}};
      for (Index v : t)
        for (Index i = mesh.node_btri_offsets[size_t(v)]; i < mesh.node_btri_offsets[size_t(v) + 1]; ++i) {
          const int l = label[size_t(mesh.node_btris[size_t(i)])];
          if (l / 2 == k) ++votes[size_t(l % 2)];
        }
      label[b] = 2 * k + (votes[1] > votes[0] ? 1 : 0);
      changed = true;
      break;
    }
  }
  return changed;
}

}  // namespace

PolycubeCharts label_polycube_charts(const TetMesh &mesh, const FrameField &field, double hex_size,
                                     ChartLabelling how) {
  if (mesh.boundary_tris.empty()) fail(Status::InvalidArgument, "mesh_blocks: the mesh has no boundary");
  const Boundary b = boundary_triangles(mesh);
  PolycubeCharts out;
  out.frame = choose_frame(mesh, field, b);

  std::vector<int> &label = out.tri_label;
  if (how == ChartLabelling::GraphCut) {
    label = graphcut_labels(mesh, out.frame, hex_size);
  } else {
    label.assign(b.normal.size(), 0);
    for (size_t t = 0; t < label.size(); ++t) {
      double best = -2;
      for (int l = 0; l < 6; ++l) {
        const double nd = b.normal[t].dot(direction(out.frame, l));
        if (nd > best) best = nd, label[t] = l;
      }
    }
    smooth_labels(b, out.frame, label);
  }

  // Cleaning rounds: each pass can undo the other's work at a few triangles, so they alternate
  // until neither changes anything. GraphCut: then one round of repair, and the cleaning again,
  // while faults remain and the repair changes something.
  const double min_area = hex_size * hex_size;
  auto cleaning_changes = [&](int round) {
    // GraphCut, after 30 rounds: the repair alone absorbs small charts and separates opposite
    // ones (by edge; at a node they make a corner fault), for the cleaning's own passes can
    // undo each other round after round.
    if (how == ChartLabelling::GraphCut && round >= 30) return absorb_pinched_triangles(mesh, label);
    const bool absorbed = absorb_small_charts(mesh, b, out.frame, min_area, label);
    const bool separated = separate_opposites(mesh, b, out.frame, label);
    return absorbed || separated || absorb_pinched_triangles(mesh, label);
  };
  bool clean = false;
  const int rounds = how == ChartLabelling::GraphCut ? 60 : 30;
  for (int round = 0; round < rounds && !clean; ++round) {
    clean = !cleaning_changes(round);
    if (clean && how == ChartLabelling::GraphCut && repair_round(mesh, out.frame, min_area, label)) clean = false;
  }
  if (how == ChartLabelling::GraphCut) {
    // A labelling with faults left folds its map on every part measured (hundreds of tets):
    // refused here, with the fault, rather than after three maps.
    for (int round = 0; round < 30 && !clean; ++round) clean = !cleaning_changes(rounds);
    const std::vector<LabellingFault> faults = faults_to_repair(mesh, label, min_area);
    if (!faults.empty())
      fail(Status::NotImplemented, "polycube fallback: the graph-cut labelling is still invalid after " +
                                       std::to_string(rounds) + " rounds of repair (" + std::to_string(faults.size()) +
                                       " faults, the first: " + faults.front().message + ")");
  }
  if (!clean)
    fail(Status::NotImplemented, "polycube fallback: the boundary labelling did not settle (small or opposite "
                                 "charts keep reappearing)");

  const Index n = label_charts(mesh, label, out.tri_chart);
  out.chart_axis.assign(size_t(n), -1);
  double aligned = 0, total = 0;
  const double cos20 = std::cos(20.0 * kPi / 180.0);
  for (size_t t = 0; t < label.size(); ++t) {
    out.chart_axis[size_t(out.tri_chart[t])] = label[t] / 2;
    total += b.area[t];
    if (b.normal[t].dot(direction(out.frame, label[t])) > cos20) aligned += b.area[t];
  }
  out.aligned_fraction = total > 0 ? aligned / total : 0.0;
  return out;
}

}  // namespace hb
