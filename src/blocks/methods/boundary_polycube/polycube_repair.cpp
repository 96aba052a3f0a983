#include "blocks/methods/boundary_polycube/polycube_repair.h"

#include <algorithm>
#include <array>
#include <string>

#include "blocks/methods/boundary_polycube/boundary_triangles.h"

namespace hb {

namespace {

struct Charts {
  std::vector<Index> of;     // per triangle
  std::vector<double> area;  // per chart
  std::vector<int> label;    // per chart
  std::vector<std::vector<Index>> members;  // per chart, its triangles ascending
};

Charts charts_of(const TetMesh &mesh, const BoundaryTriangles &b, const std::vector<int> &label) {
  Charts c;
  const Index n = label_charts(mesh, label, c.of);
  c.area.assign(size_t(n), 0.0);
  c.label.assign(size_t(n), 0);
  c.members.resize(size_t(n));
  for (size_t t = 0; t < label.size(); ++t) {
    const size_t k = size_t(c.of[t]);
    c.area[k] += b.area[t];
    c.label[k] = label[t];
    c.members[k].push_back(Index(t));
  }
  return c;
}

// The repair's state in one round: triangles relabelled this round are not relabelled again.
struct Repair {
  const TetMesh &mesh;
  const BoundaryTriangles &b;
  const Mat3 &frame;
  const Charts &charts;
  std::vector<int> &label;
  std::vector<char> touched;

  bool free_to_change(const std::vector<Index> &tris) const {
    for (Index t : tris)
      if (touched[size_t(t)]) return false;
    return !tris.empty();
  }
  bool set(const std::vector<Index> &tris, const std::vector<int> &to) {
    bool changed = false;
    for (size_t i = 0; i < tris.size(); ++i) {
      touched[size_t(tris[i])] = 1;
      if (label[size_t(tris[i])] != to[i]) label[size_t(tris[i])] = to[i], changed = true;
    }
    return changed;
  }
  std::vector<Index> tris_at(Index v) const {
    return std::vector<Index>(mesh.node_btris.begin() + mesh.node_btri_offsets[size_t(v)],
                              mesh.node_btris.begin() + mesh.node_btri_offsets[size_t(v) + 1]);
  }

  // The whole chart takes the neighbouring label of the longest shared border it faces.
  bool merge_chart(Index c) {
    const std::vector<Index> &tris = charts.members[size_t(c)];
    std::array<double, 6> border{}, facing{};
    for (Index ti : tris) {
      const size_t t = size_t(ti);
      for (int l = 0; l < 6; ++l) facing[size_t(l)] += b.area[t] * b.normal[t].dot(label_direction(frame, l));
      for (int i = 0; i < 3; ++i) {
        const Index o = b.neighbour[t][size_t(i)];
        if (o >= 0 && charts.of[size_t(o)] != c) border[size_t(label[size_t(o)])] += b.edge_length[t][size_t(i)];
      }
    }
    if (!free_to_change(tris)) return false;
    int to = -1;
    for (int pass = 0; pass < 2 && to < 0; ++pass)
      for (int l = 0; l < 6; ++l)
        if (border[size_t(l)] > 0 && (pass == 1 || facing[size_t(l)] > 0) && (to < 0 || border[size_t(l)] > border[size_t(to)]))
          to = l;
    if (to < 0) return false;
    return set(tris, std::vector<int>(tris.size(), to));
  }

  // The smaller chart's triangles at nodes of the other's take their best label of another axis.
  bool separate(Index c, Index o) {
    const Index small = charts.area[size_t(c)] <= charts.area[size_t(o)] ? c : o, big = small == c ? o : c;
    const int k = charts.label[size_t(small)] / 2;
    std::vector<Index> tris;
    std::vector<int> to;
    for (Index ti : charts.members[size_t(small)]) {
      const size_t t = size_t(ti);
      bool at = false;
      for (Index v : mesh.boundary_tris[t])
        for (Index s : tris_at(v)) at = at || charts.of[size_t(s)] == big;
      if (!at) continue;
      int best = -1;
      double best_nd = -2;
      for (int l = 0; l < 6; ++l) {
        const double nd = b.normal[t].dot(label_direction(frame, l));
        if (l / 2 != k && nd > best_nd) best_nd = nd, best = l;
      }
      tris.push_back(Index(t));
      to.push_back(best);
    }
    return free_to_change(tris) && set(tris, to);
  }

  // Label borders at node v (edges at v between triangles of different labels), with the ring's
  // triangles (every triangle across an edge at v is one) labelled `lab` (by ring position).
  int borders_at(Index v, const std::vector<Index> &ring, const std::vector<int> &lab) const {
    int n = 0;
    for (size_t r = 0; r < ring.size(); ++r)
      for (int i = 0; i < 3; ++i) {
        const size_t t = size_t(ring[r]);
        const Index e = mesh.face_edges[size_t(mesh.boundary_faces[t])][size_t(i)];
        const auto &ev = mesh.edges[size_t(e)];
        const Index o = b.neighbour[t][size_t(i)];
        if (!(ev[0] == v || ev[1] == v) || o < 0) continue;
        const size_t q = size_t(std::find(ring.begin(), ring.end(), o) - ring.begin());
        if (q < ring.size() && lab[q] != lab[r]) ++n;
      }
    return n / 2;
  }

  // One chart's triangles at v relabelled to the label that leaves a valid corner (or none).
  bool fix_corner(Index v) {
    const std::vector<Index> ring = tris_at(v);
    if (!free_to_change(ring)) return false;
    std::vector<int> now(ring.size());
    for (size_t r = 0; r < ring.size(); ++r) now[r] = label[size_t(ring[r])];
    std::vector<std::pair<double, Index>> by_area;  // (area at v, chart)
    for (Index t : ring) {
      const Index c = charts.of[size_t(t)];
      auto it = std::find_if(by_area.begin(), by_area.end(), [&](const auto &p) { return p.second == c; });
      if (it == by_area.end()) by_area.emplace_back(b.area[size_t(t)], c);
      else it->first += b.area[size_t(t)];
    }
    std::sort(by_area.begin(), by_area.end());
    int best_score = borders_at(v, ring, now);
    std::vector<int> best;
    for (const auto &ac : by_area) {
      for (size_t r = 0; r < ring.size(); ++r) {
        const int to = now[r];
        if (charts.of[size_t(ring[r])] == ac.second || to == charts.label[size_t(ac.second)]) continue;
        std::vector<int> trial = now;
        bool opposite = false;
        for (size_t q = 0; q < ring.size(); ++q)
          if (charts.of[size_t(ring[q])] == ac.second) {
            trial[q] = to;
            for (Index o : b.neighbour[size_t(ring[q])]) opposite = opposite || (o >= 0 && label[size_t(o)] == (to ^ 1));
          }
        if (opposite) continue;
        std::array<int, 6> seen{};
        for (int l : trial) seen[size_t(l)] = 1;
        const int labels = seen[0] + seen[1] + seen[2] + seen[3] + seen[4] + seen[5];
        const int borders = borders_at(v, ring, trial);
        const int score = labels <= 2 || borders == 3 ? 0 : borders;
        if (score < best_score) best_score = score, best = trial;
      }
      if (best_score == 0) break;
    }
    if (best_score > 0) {
      // No chart's share fixes it: the whole ring becomes a small chart of an axis none of the
      // charts at v has, so that v is inside it and each border that reached v now ends on it
      // at a corner of three axes (a valence-4 corner split in two of valence 3).
      std::array<int, 3> axes{{0, 0, 0}};
      for (int l : now) axes[size_t(l / 2)] = 1;
      int pick = -1;
      double pick_facing = 0;
      for (int l = 0; l < 6; ++l) {
        if (axes[size_t(l / 2)]) continue;
        double facing = 0;
        bool opposite = false;
        for (Index t : ring) {
          facing += b.area[size_t(t)] * b.normal[size_t(t)].dot(label_direction(frame, l));
          for (Index o : b.neighbour[size_t(t)]) opposite = opposite || (o >= 0 && label[size_t(o)] == (l ^ 1));
        }
        if (!opposite && facing > pick_facing) pick = l, pick_facing = facing;
      }
      if (pick >= 0) best.assign(ring.size(), pick);
    }
    return !best.empty() && set(ring, best);
  }
};

}  // namespace

std::vector<LabellingFault> faults_to_repair(const TetMesh &mesh, const std::vector<int> &label, double min_area) {
  std::vector<LabellingFault> all = labelling_faults(mesh, label), out;
  for (auto &f : all)
    if (!(f.criterion == LabellingCriterion::ChartNotDisc && f.node < 0 && f.euler <= 0)) out.push_back(std::move(f));
  const BoundaryTriangles b = boundary_triangles(mesh);
  const Charts charts = charts_of(mesh, b, label);
  for (size_t c = 0; c < charts.area.size(); ++c)
    if (charts.area[c] < min_area) {
      LabellingFault f;
      f.criterion = LabellingCriterion::TooFewNeighbours;
      f.chart = Index(c);
      f.message = "chart " + std::to_string(c) + " is smaller than a hex face";
      out.push_back(std::move(f));
    }
  return out;
}

bool repair_round(const TetMesh &mesh, const Mat3 &frame, double min_area, std::vector<int> &label) {
  const std::vector<LabellingFault> faults = faults_to_repair(mesh, label, min_area);
  if (faults.empty()) return false;
  const BoundaryTriangles b = boundary_triangles(mesh);
  const Charts charts = charts_of(mesh, b, label);
  Repair r{mesh, b, frame, charts, label, std::vector<char>(label.size(), 0)};
  bool changed = false;
  for (const auto &f : faults) {
    switch (f.criterion) {
      case LabellingCriterion::ChartNotDisc:
      case LabellingCriterion::TooFewNeighbours: changed = r.merge_chart(f.chart) || changed; break;
      case LabellingCriterion::OppositeNeighbours: changed = r.separate(f.chart, f.other) || changed; break;
      case LabellingCriterion::CornerNotValence3: changed = r.fix_corner(f.node) || changed; break;
      case LabellingCriterion::Valid: break;
    }
  }
  return changed;
}

}  // namespace hb
