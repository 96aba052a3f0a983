#include "blocks/methods/boundary_polycube/polycube_validity.h"

#include <algorithm>
#include <array>
#include <set>
#include <utility>

namespace hb {

namespace {

const char *const kLabelName[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// The boundary triangle across edge i of boundary triangle b (-1 at none).
Index across(const TetMesh &mesh, size_t b, int i) {
  const Index e = mesh.face_edges[size_t(mesh.boundary_faces[b])][size_t(i)];
  const auto &pair = mesh.edge_boundary_tris[size_t(e)];
  return pair[0] == Index(b) ? pair[1] : pair[0];
}

bool has_node(const std::array<Index, 2> &edge, Index v) { return edge[0] == v || edge[1] == v; }

// The fans of one chart's triangles around node v: connected through edges at v.
int fans_at(const TetMesh &mesh, Index v, const std::vector<Index> &tris) {
  std::vector<size_t> parent(tris.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  int fans = int(tris.size());
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const size_t b = size_t(tris[i]);
      const Index e = mesh.face_edges[size_t(mesh.boundary_faces[b])][size_t(k)];
      if (!has_node(mesh.edges[size_t(e)], v)) continue;
      const Index o = across(mesh, b, k);
      const auto it = std::find(tris.begin(), tris.end(), o);
      if (it == tris.end()) continue;
      const size_t a = root(i), c = root(size_t(it - tris.begin()));
      if (a != c) parent[a] = c, --fans;
    }
  return fans;
}

std::string chart_name(const std::vector<int> &chart_label, Index c) {
  return "chart " + std::to_string(c) + " (" + kLabelName[chart_label[size_t(c)]] + ")";
}

// Criterion 1: the Euler characteristic V - E + F of each chart, with a pinched node counted
// once per fan (so that it is the surface's own), and the pinched nodes themselves.
void disc_faults(const TetMesh &mesh, const std::vector<Index> &tri_chart, const std::vector<int> &chart_label,
                 std::vector<LabellingFault> &out) {
  const size_t nc = chart_label.size();
  std::vector<long> euler(nc, 0);
  std::vector<Index> pinch(nc, -1);
  for (size_t b = 0; b < tri_chart.size(); ++b) euler[size_t(tri_chart[b])] += 1;
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    const auto &pair = mesh.edge_boundary_tris[e];
    if (pair[0] < 0 || pair[1] < 0) continue;
    const Index c0 = tri_chart[size_t(pair[0])], c1 = tri_chart[size_t(pair[1])];
    euler[size_t(c0)] -= 1;
    if (c1 != c0) euler[size_t(c1)] -= 1;
  }
  std::vector<std::pair<Index, Index>> at;  // (chart, triangle) around a node
  std::vector<Index> tris;
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    at.clear();
    for (Index i = mesh.node_btri_offsets[size_t(v)]; i < mesh.node_btri_offsets[size_t(v) + 1]; ++i) {
      const Index b = mesh.node_btris[size_t(i)];
      at.emplace_back(tri_chart[size_t(b)], b);
    }
    std::sort(at.begin(), at.end());
    for (size_t s = 0; s < at.size();) {
      size_t e = s;
      tris.clear();
      while (e < at.size() && at[e].first == at[s].first) tris.push_back(at[e++].second);
      const int fans = fans_at(mesh, v, tris);
      const size_t c = size_t(at[s].first);
      euler[c] += fans;
      if (fans > 1 && pinch[c] < 0) pinch[c] = v;
      s = e;
    }
  }
  for (size_t c = 0; c < nc; ++c) {
    if (euler[c] == 1 && pinch[c] < 0) continue;
    LabellingFault f;
    f.criterion = LabellingCriterion::ChartNotDisc;
    f.chart = Index(c);
    f.node = pinch[c];
    f.euler = euler[c];
    f.message = chart_name(chart_label, Index(c)) + " is not a disc: " +
                (pinch[c] >= 0 ? "it touches itself at node " + std::to_string(pinch[c])
                               : "Euler characteristic " + std::to_string(euler[c]));
    out.push_back(std::move(f));
  }
}

// Criteria 2 and 4 from the chart adjacency across triangle edges.
void neighbour_faults(const TetMesh &mesh, const std::vector<Index> &tri_chart, const std::vector<int> &chart_label,
                      LabellingCriterion which, std::vector<LabellingFault> &out) {
  std::vector<std::set<Index>> next(chart_label.size());
  for (size_t b = 0; b < tri_chart.size(); ++b)
    for (int i = 0; i < 3; ++i) {
      const Index o = across(mesh, b, i);
      if (o >= 0 && tri_chart[size_t(o)] != tri_chart[b]) next[size_t(tri_chart[b])].insert(tri_chart[size_t(o)]);
    }
  for (size_t c = 0; c < next.size(); ++c) {
    const int l = chart_label[c];
    if (which == LabellingCriterion::OppositeNeighbours) {
      for (Index o : next[c]) {
        if (o < Index(c) || chart_label[size_t(o)] != (l ^ 1)) continue;
        LabellingFault f;
        f.criterion = which;
        f.chart = Index(c);
        f.other = o;
        f.message = chart_name(chart_label, Index(c)) + " borders the opposite " + chart_name(chart_label, o);
        out.push_back(std::move(f));
      }
    } else if (next[c].size() < 4) {
      LabellingFault f;
      f.criterion = which;
      f.chart = Index(c);
      f.message = chart_name(chart_label, Index(c)) + " has " + std::to_string(next[c].size()) +
                  " neighbouring charts, fewer than four";
      out.push_back(std::move(f));
    }
  }
}

// Criterion 3: at a node where three charts or more meet, three chart borders between charts
// of three axes.
void corner_faults(const TetMesh &mesh, const std::vector<Index> &tri_chart, const std::vector<int> &chart_label,
                   std::vector<LabellingFault> &out) {
  std::vector<Index> charts;
  for (Index v = 0; v < mesh.num_nodes(); ++v) {
    charts.clear();
    for (Index i = mesh.node_btri_offsets[size_t(v)]; i < mesh.node_btri_offsets[size_t(v) + 1]; ++i)
      charts.push_back(tri_chart[size_t(mesh.node_btris[size_t(i)])]);
    std::sort(charts.begin(), charts.end());
    charts.erase(std::unique(charts.begin(), charts.end()), charts.end());
    if (charts.size() < 3) continue;
    int borders = 0;
    for (Index i = mesh.node_edge_offsets[size_t(v)]; i < mesh.node_edge_offsets[size_t(v) + 1]; ++i) {
      const auto &pair = mesh.edge_boundary_tris[size_t(mesh.node_edges[size_t(i)])];
      if (pair[0] >= 0 && pair[1] >= 0 && tri_chart[size_t(pair[0])] != tri_chart[size_t(pair[1])]) ++borders;
    }
    std::array<int, 3> per_axis{{0, 0, 0}};
    for (Index c : charts) ++per_axis[size_t(chart_label[size_t(c)] / 2)];
    const bool three_axes = per_axis[0] == 1 && per_axis[1] == 1 && per_axis[2] == 1;
    if (borders == 3 && three_axes) continue;
    LabellingFault f;
    f.criterion = LabellingCriterion::CornerNotValence3;
    f.chart = charts[0];
    f.node = v;
    f.message = "the corner at node " + std::to_string(v) + " has " + std::to_string(borders) + " chart borders and " +
                std::to_string(charts.size()) + " charts" + (three_axes ? "" : " not of three different axes");
    out.push_back(std::move(f));
  }
}

}  // namespace

Index label_charts(const TetMesh &mesh, const std::vector<int> &tri_label, std::vector<Index> &tri_chart) {
  tri_chart.assign(tri_label.size(), -1);
  Index n = 0;
  std::vector<Index> stack;
  for (size_t s = 0; s < tri_label.size(); ++s) {
    if (tri_chart[s] >= 0) continue;
    tri_chart[s] = n;
    stack.assign(1, Index(s));
    while (!stack.empty()) {
      const size_t t = size_t(stack.back());
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const Index o = across(mesh, t, i);
        if (o >= 0 && tri_chart[size_t(o)] < 0 && tri_label[size_t(o)] == tri_label[s]) {
          tri_chart[size_t(o)] = n;
          stack.push_back(o);
        }
      }
    }
    ++n;
  }
  return n;
}

std::vector<LabellingFault> labelling_faults(const TetMesh &mesh, const std::vector<int> &tri_label) {
  std::vector<Index> tri_chart;
  const Index n = label_charts(mesh, tri_label, tri_chart);
  std::vector<int> chart_label(size_t(n), 0);
  for (size_t b = 0; b < tri_label.size(); ++b) chart_label[size_t(tri_chart[b])] = tri_label[b];
  std::vector<LabellingFault> out;
  disc_faults(mesh, tri_chart, chart_label, out);
  neighbour_faults(mesh, tri_chart, chart_label, LabellingCriterion::OppositeNeighbours, out);
  corner_faults(mesh, tri_chart, chart_label, out);
  neighbour_faults(mesh, tri_chart, chart_label, LabellingCriterion::TooFewNeighbours, out);
  return out;
}

LabellingFault check_polycube_labelling(const TetMesh &mesh, const std::vector<int> &tri_label) {
  std::vector<LabellingFault> all = labelling_faults(mesh, tri_label);
  return all.empty() ? LabellingFault() : std::move(all.front());
}

}  // namespace hb
