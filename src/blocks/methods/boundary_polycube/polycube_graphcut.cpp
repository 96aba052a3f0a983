#include "blocks/methods/boundary_polycube/polycube_graphcut.h"

#include <algorithm>
#include <array>
#include <cmath>

// Boost.Graph's edge iterators trip GCC's -Wmaybe-uninitialized (a false positive inside Boost,
// at the instantiations below), hence the pragma over this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace hb {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_color_t, boost::default_color_type,
                    boost::property<boost::vertex_distance_t, long,
                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>,
    boost::property<boost::edge_capacity_t, long,
                    boost::property<boost::edge_residual_capacity_t, long,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

// The problem's constant parts: data costs per triangle and label, weighted triangle pairs.
struct Terms {
  std::vector<std::array<double, 6>> data;
  double area = 0;  // of the whole boundary
  struct Pair {
    Index a, b;
    double weight;
  };
  std::vector<Pair> pairs;
};

double label_distance(int a, int b) { return a == b ? 0.0 : (a ^ 1) == b ? 2.0 : 1.0; }

Terms terms_of(const TetMesh &mesh, const Mat3 &frame, double length_scale, const GraphCutWeights &w) {
  const size_t nb = mesh.boundary_tris.size();
  Terms terms;
  terms.data.resize(nb);
  std::vector<Vec3> normal(nb);
  for (size_t b = 0; b < nb; ++b) {
    const auto &t = mesh.boundary_tris[b];
    const Vec3 c = (mesh.points[size_t(t[1])] - mesh.points[size_t(t[0])]).cross(mesh.points[size_t(t[2])] - mesh.points[size_t(t[0])]);
    const double area = 0.5 * c.norm();
    normal[b] = area > 0 ? Vec3(c.normalized()) : Vec3::Zero();
    terms.area += area;
    for (int l = 0; l < 6; ++l) {
      const double nd = normal[b].dot(frame.col(l / 2)) * (l % 2 == 0 ? 1.0 : -1.0);
      terms.data[b][size_t(l)] = area * ((1 - nd) + (nd > 0 ? 0.0 : 2.0));
    }
  }
  const double cos30 = std::cos(30.0 * kPi / 180.0);
  for (size_t e = 0; e < mesh.edges.size(); ++e) {
    const auto &pair = mesh.edge_boundary_tris[e];
    if (pair[0] < 0 || pair[1] < 0) continue;
    const double len = (mesh.points[size_t(mesh.edges[e][1])] - mesh.points[size_t(mesh.edges[e][0])]).norm();
    const bool curve = e < mesh.edge_curve.size() && mesh.edge_curve[e] >= 0;
    const bool sharp = normal[size_t(pair[0])].dot(normal[size_t(pair[1])]) < cos30;
    const double factor = curve || sharp ? w.feature_factor : 1.0;
    terms.pairs.push_back({pair[0], pair[1], w.compactness * length_scale * len * factor});
  }
  return terms;
}

double energy_of(const Terms &terms, const std::vector<int> &label) {
  double e = 0;
  for (size_t b = 0; b < label.size(); ++b) e += terms.data[b][size_t(label[b])];
  for (const auto &p : terms.pairs) e += p.weight * label_distance(label[size_t(p.a)], label[size_t(p.b)]);
  return e;
}

// One expansion move: every triangle keeps its label (source side) or takes alpha (sink side),
// whichever the minimum cut says. Capacities in integers scaled by `scale` (exact max-flow).
void expand(const Terms &terms, int alpha, double scale, std::vector<int> &label) {
  const size_t n = label.size();
  std::vector<double> keep(n, 0.0), take(n, 0.0);  // cost of x = 0 (keep), x = 1 (alpha)
  for (size_t b = 0; b < n; ++b) keep[b] = terms.data[b][size_t(label[b])], take[b] = terms.data[b][size_t(alpha)];
  Graph g(n + 2);
  const auto s = boost::vertex(n, g), t = boost::vertex(n + 1, g);
  auto cap = boost::get(boost::edge_capacity, g);
  auto rev = boost::get(boost::edge_reverse, g);
  auto add = [&](size_t a, size_t b, double ab, double ba) {
    const auto e = boost::add_edge(boost::vertex(a, g), boost::vertex(b, g), g).first;
    const auto r = boost::add_edge(boost::vertex(b, g), boost::vertex(a, g), g).first;
    cap[e] = std::lround(ab * scale);
    cap[r] = std::lround(ba * scale);
    rev[e] = r;
    rev[r] = e;
  };
  for (const auto &p : terms.pairs) {
    const size_t a = size_t(p.a), b = size_t(p.b);
    const double pa = p.weight * label_distance(label[a], label[b]);  // both keep
    const double pb = p.weight * label_distance(label[a], alpha);     // a keeps, b takes
    const double pc = p.weight * label_distance(alpha, label[b]);     // a takes, b keeps
    // E = pa + (pc - pa) x_a - pc x_b + (pb + pc - pa) (1 - x_a) x_b.
    if (pc >= pa) take[a] += pc - pa;
    else keep[a] += pa - pc;
    keep[b] += pc;
    const double both = pb + pc - pa;
    if (both > 0) add(a, b, both, 0.0);
  }
  for (size_t b = 0; b < n; ++b) {
    const double m = std::min(keep[b], take[b]);
    add(n, b, take[b] - m, 0.0);  // cut when b takes alpha
    add(b, n + 1, keep[b] - m, 0.0);  // cut when b keeps
  }
  boost::boykov_kolmogorov_max_flow(g, s, t);
  const auto color = boost::get(boost::vertex_color, g);
  for (size_t b = 0; b < n; ++b)
    if (boost::get(color, boost::vertex(b, g)) != boost::black_color) label[b] = alpha;
}

}  // namespace

double graphcut_energy(const TetMesh &mesh, const Mat3 &frame, double length_scale, const GraphCutWeights &weights,
                       const std::vector<int> &label) {
  return energy_of(terms_of(mesh, frame, length_scale, weights), label);
}

std::vector<int> graphcut_labels(const TetMesh &mesh, const Mat3 &frame, double length_scale,
                                 const GraphCutWeights &weights) {
  const Terms terms = terms_of(mesh, frame, length_scale, weights);
  const size_t n = terms.data.size();
  std::vector<int> label(n, 0);
  for (size_t b = 0; b < n; ++b) {
    const auto &d = terms.data[b];
    label[b] = int(std::min_element(d.begin(), d.end()) - d.begin());
  }
  if (n == 0 || !(terms.area > 0)) return label;
  // Integer capacities: the mean triangle's area is 1e4 units, far from overflow.
  const double scale = 1e4 * double(n) / terms.area;
  double e = energy_of(terms, label);
  for (int cycle = 0; cycle < weights.max_cycles; ++cycle) {
    bool improved = false;
    for (int alpha = 0; alpha < 6; ++alpha) {
      std::vector<int> moved = label;
      expand(terms, alpha, scale, moved);
      const double em = energy_of(terms, moved);
      if (em < e * (1 - 1e-12)) label.swap(moved), e = em, improved = true;
    }
    if (!improved) break;
  }
  return label;
}

}  // namespace hb

#pragma GCC diagnostic pop
