#include "blocks/methods/ring/ring_cut.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace hb {

namespace {

std::vector<double> geodesic_distance(const TetMesh &mesh, Index seed) {
  std::vector<double> d(mesh.points.size(), 1e300);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  d[size_t(seed)] = 0;
  queue.push({0.0, seed});
  while (!queue.empty()) {
    const auto [dv, v] = queue.top();
    queue.pop();
    if (dv > d[size_t(v)]) continue;
    for (Index i = mesh.node_edge_offsets[size_t(v)]; i < mesh.node_edge_offsets[size_t(v) + 1]; ++i) {
      const auto &e = mesh.edges[size_t(mesh.node_edges[size_t(i)])];
      const Index w = e[0] == v ? e[1] : e[0];
      const double dw = dv + (mesh.points[size_t(w)] - mesh.points[size_t(v)]).norm();
      if (dw < d[size_t(w)]) {
        d[size_t(w)] = dw;
        queue.push({dw, w});
      }
    }
  }
  return d;
}

Index farthest(const std::vector<double> &d) {
  Index best = 0;
  for (size_t v = 0; v < d.size(); ++v)
    if (d[v] < 1e300 && d[v] > d[size_t(best)]) best = Index(v);
  return best;
}

// Components of a set of mesh faces, neighbours through a shared mesh edge.
std::vector<std::vector<Index>> face_components(const TetMesh &mesh, const std::vector<Index> &faces) {
  std::map<Index, std::vector<size_t>> by_edge;
  for (size_t i = 0; i < faces.size(); ++i)
    for (Index e : mesh.face_edges[size_t(faces[i])]) by_edge[e].push_back(i);
  std::vector<size_t> parent(faces.size());
  std::iota(parent.begin(), parent.end(), size_t(0));
  std::function<size_t(size_t)> find = [&](size_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const auto &kv : by_edge)
    for (size_t i : kv.second) parent[find(i)] = find(kv.second[0]);
  std::map<size_t, std::vector<Index>> groups;
  for (size_t i = 0; i < faces.size(); ++i) groups[find(i)].push_back(faces[i]);
  std::vector<std::vector<Index>> out;
  for (auto &kv : groups) out.push_back(std::move(kv.second));
  return out;
}

// The plane through one of the two discs between the halves nearer each of two farthest seeds.
std::string section_plane(const TetMesh &mesh, Vec3 &origin, Vec3 &normal) {
  Index seed = 0;
  for (size_t v = 0; v < mesh.points.size(); ++v)
    if (mesh.points[v].x() > mesh.points[size_t(seed)].x()) seed = Index(v);
  const Index a = farthest(geodesic_distance(mesh, seed));
  const std::vector<double> da = geodesic_distance(mesh, a);
  const Index b = farthest(da);
  const std::vector<double> db = geodesic_distance(mesh, b);
  std::vector<char> near_a(mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    double s = 0;
    for (Index v : mesh.tets[t]) s += da[size_t(v)] - db[size_t(v)];
    near_a[t] = s < 0;
  }
  std::vector<Index> interface;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto &ft = mesh.face_tets[f];
    if (ft[0] >= 0 && ft[1] >= 0 && near_a[size_t(ft[0])] != near_a[size_t(ft[1])]) interface.push_back(Index(f));
  }
  const auto parts = face_components(mesh, interface);
  if (parts.size() != 2)
    return "the halves nearer two farthest points meet in " + std::to_string(parts.size()) +
           " pieces, not two discs across a ring";
  // The larger disc; its area-weighted best-fitting plane.
  double best_area = -1;
  for (const auto &part : parts) {
    double area = 0;
    Vec3 c = Vec3::Zero();
    std::vector<std::pair<Vec3, double>> tri;
    for (Index f : part) {
      const auto &n = mesh.faces[size_t(f)];
      const Vec3 &p0 = mesh.points[size_t(n[0])], &p1 = mesh.points[size_t(n[1])], &p2 = mesh.points[size_t(n[2])];
      const double w = 0.5 * (p1 - p0).cross(p2 - p0).norm();
      tri.push_back({(p0 + p1 + p2) / 3.0, w});
      area += w;
      c += w * tri.back().first;
    }
    if (area <= best_area) continue;
    best_area = area;
    c /= area;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto &[q, w] : tri) cov += w * (q - c) * (q - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    origin = c;
    normal = eig.eigenvectors().col(0).normalized();
  }
  return "";
}

// The cut's boundary triangles tagged with the ring's surfaces (input.tri, input.tri_tag), the
// two sides of the cut with two new tags. Derived from dihedral angles instead, the surfaces of
// a coarse tube (a hole of 6 facets around turns by 60 degrees from facet to facet) would break
// into patches, and the cut would have no two caps that all others join. A triangle off the cut
// lies in one triangle of the ring's boundary: the one through the mesh nodes it is made of
// (its nodes are those nodes or lie on their edges). When one is not found (never seen), the
// cut is left unclassified, as before.
void classify_cut_boundary(const TetMesh &mesh, const std::vector<std::array<Index, 4>> &tets,
                           const std::vector<std::array<Index, 2>> &made_of, const std::vector<char> &cut_node,
                           size_t first_copy, MeshInput &input) {
  // Every tet face as (sorted nodes, oriented nodes), sorted: a face met once is a boundary
  // face. A sorted vector, not a map: at 1M tets the map's 4M nodes made this the slowest step
  // of the ring method (cache misses, n^1.8 from 200k to 850k tets); the order is the same.
  using Face = std::pair<std::array<Index, 3>, std::array<Index, 3>>;
  std::vector<Face> faces;
  faces.reserve(4 * tets.size());
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (const auto &t : tets)
    for (const auto &f : kFace) {
      std::array<Index, 3> tri{{t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]}}, key = tri;
      std::sort(key.begin(), key.end());
      faces.emplace_back(key, tri);
    }
  std::sort(faces.begin(), faces.end(), [](const Face &a, const Face &b) { return a.first < b.first; });
  const int32_t side_tag = int32_t(mesh.num_surfaces);  // and side_tag + 1: the copies' side
  std::vector<int64_t> tri;
  std::vector<int32_t> tag;
  for (size_t i = 0; i < faces.size(); ++i) {
    const bool once = (i == 0 || faces[i - 1].first != faces[i].first) &&
                      (i + 1 == faces.size() || faces[i + 1].first != faces[i].first);
    if (!once) continue;
    const auto &t = faces[i].second;
    bool on_cut = true, copies = false;
    std::set<Index> through;
    for (Index v : t) {
      on_cut = on_cut && cut_node[size_t(v)];
      copies = copies || size_t(v) >= first_copy;
      for (Index o : made_of[size_t(v)])
        if (o >= 0) through.insert(o);
    }
    int32_t surface = side_tag + (copies ? 1 : 0);
    if (!on_cut) {
      const std::vector<Index> abc(through.begin(), through.end());
      const Index f = abc.size() == 3 ? mesh.find_face(abc[0], abc[1], abc[2]) : -1;
      const auto it = std::lower_bound(mesh.boundary_faces.begin(), mesh.boundary_faces.end(), f);
      if (f < 0 || it == mesh.boundary_faces.end() || *it != f) return;
      surface = int32_t(mesh.boundary_tri_surface[size_t(it - mesh.boundary_faces.begin())]);
    }
    for (Index v : t) tri.push_back(v);
    tag.push_back(surface);
  }
  input.tri = std::move(tri);
  input.tri_tag = std::move(tag);
}

// What the steps of cut_ring share: the node positions (moved onto the plane, split nodes
// appended), their signed distances and sides, the tets around each node, the parts made.
struct RingCutter {
  struct Part {
    std::array<Index, 4> tet;
    int side;
  };
  const TetMesh &mesh;
  RingCut &out;
  std::vector<Vec3> x;
  std::vector<double> phi;
  std::vector<int> sign;
  std::vector<Index> tet_offsets, node_tets;  // the tets of node v: node_tets[tet_offsets[v] ..]
  std::map<std::pair<Index, Index>, Index> edge_node;
  std::vector<Index> source;
  std::vector<std::array<Index, 2>> made_of;  // the mesh node {v, -1} or edge {p, q} it lies on
  std::vector<Part> parts;
  std::vector<char> on_cut;  // grows with x

  bool crossed(const std::array<Index, 4> &t) const {
    int lo = 1, hi = -1, zeros = 0;
    for (Index v : t) {
      lo = std::min(lo, sign[size_t(v)]);
      hi = std::max(hi, sign[size_t(v)]);
      zeros += sign[size_t(v)] == 0;
    }
    return (lo < 0 && hi > 0) || zeros == 3;
  }
};

void index_node_tets(RingCutter &rc) {
  const size_t n = rc.mesh.points.size();
  rc.tet_offsets.assign(n + 1, 0);
  for (const auto &t : rc.mesh.tets)
    for (Index v : t) ++rc.tet_offsets[size_t(v) + 1];
  for (size_t v = 0; v < n; ++v) rc.tet_offsets[v + 1] += rc.tet_offsets[v];
  rc.node_tets.resize(size_t(rc.tet_offsets[n]));
  std::vector<Index> fill(rc.tet_offsets.begin(), rc.tet_offsets.end() - 1);
  for (size_t t = 0; t < rc.mesh.tets.size(); ++t)
    for (Index v : rc.mesh.tets[t]) rc.node_tets[size_t(fill[size_t(v)]++)] = Index(t);
}

// The connected piece of the section through the disc: tets that the plane crosses (or that
// have a face on it), neighbours through faces it crosses or nodes on it, from the crossed tet
// nearest the disc's centre.
std::vector<char> section_piece(const RingCutter &rc) {
  const TetMesh &mesh = rc.mesh;
  std::vector<char> in(mesh.tets.size(), 0);
  Index start = -1;
  double best = 1e300;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    if (!rc.crossed(mesh.tets[t])) continue;
    Vec3 c = Vec3::Zero();
    for (Index v : mesh.tets[t]) c += 0.25 * rc.x[size_t(v)];
    if ((c - rc.out.origin).norm() < best) best = (c - rc.out.origin).norm(), start = Index(t);
  }
  if (start < 0) return in;
  std::vector<Index> stack{start};
  in[size_t(start)] = 1;
  auto visit = [&](Index u) {
    if (u >= 0 && !in[size_t(u)] && rc.crossed(mesh.tets[size_t(u)])) {
      in[size_t(u)] = 1;
      stack.push_back(u);
    }
  };
  while (!stack.empty()) {
    const Index t = stack.back();
    stack.pop_back();
    for (Index f : mesh.tet_faces[size_t(t)]) {
      const auto &fn = mesh.faces[size_t(f)];
      int lo = 1, hi = -1;
      for (Index v : fn) lo = std::min(lo, rc.sign[size_t(v)]), hi = std::max(hi, rc.sign[size_t(v)]);
      if (lo < 0 && hi > 0)
        for (Index u : mesh.face_tets[size_t(f)]) visit(u);
    }
    // Through the nodes on the plane too: near the rim a tet may meet the rest at one node.
    for (Index v : mesh.tets[size_t(t)])
      if (rc.sign[size_t(v)] == 0)
        for (Index i = rc.tet_offsets[size_t(v)]; i < rc.tet_offsets[size_t(v) + 1]; ++i) visit(rc.node_tets[size_t(i)]);
  }
  return in;
}

// Nodes of the piece's crossed edges within 15% of the plane move onto it: no sliver tets.
void snap_to_plane(RingCutter &rc, const std::vector<char> &in_piece) {
  const TetMesh &mesh = rc.mesh;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    if (!in_piece[t]) continue;
    const auto &tet = mesh.tets[t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Index p = tet[size_t(i)], q = tet[size_t(j)];
        if (rc.sign[size_t(p)] * rc.sign[size_t(q)] >= 0) continue;
        const double s = rc.phi[size_t(p)] / (rc.phi[size_t(p)] - rc.phi[size_t(q)]);
        const Index near = s < 0.15 ? p : s > 0.85 ? q : -1;
        if (near >= 0) rc.sign[size_t(near)] = 0;
      }
  }
  for (size_t v = 0; v < mesh.points.size(); ++v)
    if (rc.sign[v] == 0 && rc.phi[v] != 0) {
      rc.x[v] -= rc.phi[v] * rc.out.normal;
      rc.phi[v] = 0;
    }
}

// The new node where the plane crosses edge pq (made once per edge).
Index split_node(RingCutter &rc, Index p, Index q) {
  const auto key = std::make_pair(std::min(p, q), std::max(p, q));
  auto it = rc.edge_node.find(key);
  if (it != rc.edge_node.end()) return it->second;
  const double s = rc.phi[size_t(p)] / (rc.phi[size_t(p)] - rc.phi[size_t(q)]);
  rc.x.push_back((1 - s) * rc.x[size_t(p)] + s * rc.x[size_t(q)]);
  rc.sign.push_back(0);
  rc.source.push_back(s < 0.5 ? p : q);
  rc.made_of.push_back({{p, q}});
  const Index id = Index(rc.x.size() - 1);
  rc.edge_node[key] = id;
  return id;
}

void add_part(RingCutter &rc, std::array<Index, 4> t, int side) {
  const auto &x = rc.x;
  const double vol = (x[size_t(t[1])] - x[size_t(t[0])]).cross(x[size_t(t[2])] - x[size_t(t[0])]).dot(x[size_t(t[3])] - x[size_t(t[0])]);
  if (vol < 0) std::swap(t[2], t[3]);
  rc.parts.push_back({t, side});
}

// The convex part of a crossed tet on one side of the plane, coned from its lowest-numbered
// vertex over its faces (quads split through their lowest vertex): neighbouring parts agree on
// every shared face.
void split_tet_side(RingCutter &rc, const std::array<Index, 4> &tet, int side) {
  std::vector<std::vector<Index>> faces;
  std::vector<Index> cut;
  for (int k = 0; k < 4; ++k) {
    std::array<Index, 3> f;
    for (int c = 0, m = 0; c < 4; ++c)
      if (c != k) f[size_t(m++)] = tet[size_t(c)];
    std::vector<Index> poly;
    bool off_plane = false;
    for (int c = 0; c < 3; ++c) {
      const Index p = f[size_t(c)], q = f[size_t((c + 1) % 3)];
      if (rc.sign[size_t(p)] * side >= 0) {
        poly.push_back(p);
        off_plane = off_plane || rc.sign[size_t(p)] != 0;
      }
      if (rc.sign[size_t(p)] * rc.sign[size_t(q)] < 0) poly.push_back(split_node(rc, p, q));
    }
    if (poly.size() >= 3 && off_plane) faces.push_back(poly);
  }
  for (Index v : tet)
    if (rc.sign[size_t(v)] == 0) cut.push_back(v);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (rc.sign[size_t(tet[size_t(i)])] * rc.sign[size_t(tet[size_t(j)])] < 0)
        cut.push_back(split_node(rc, tet[size_t(i)], tet[size_t(j)]));
  rc.on_cut.resize(rc.x.size(), 0);
  for (Index v : cut) rc.on_cut[size_t(v)] = 1;
  // The cut polygon in cyclic order about its centre.
  const auto &x = rc.x;
  Vec3 c = Vec3::Zero();
  for (Index v : cut) c += x[size_t(v)] / double(cut.size());
  const Vec3 e1 = (x[size_t(cut[0])] - c).normalized(), e2 = rc.out.normal.cross(e1);
  std::sort(cut.begin(), cut.end(), [&](Index p, Index q) {
    const Vec3 a = x[size_t(p)] - c, b = x[size_t(q)] - c;
    return std::atan2(a.dot(e2), a.dot(e1)) < std::atan2(b.dot(e2), b.dot(e1));
  });
  faces.push_back(cut);
  Index apex = std::numeric_limits<Index>::max();
  for (const auto &f : faces)
    for (Index v : f) apex = std::min(apex, v);
  for (const auto &f : faces) {
    if (std::find(f.begin(), f.end(), apex) != f.end()) continue;
    if (f.size() == 3) {
      add_part(rc, {{apex, f[0], f[1], f[2]}}, side);
      continue;
    }
    const size_t m = size_t(std::min_element(f.begin(), f.end()) - f.begin());
    const Index a = f[m], b = f[(m + 1) % 4], cc = f[(m + 2) % 4], d = f[(m + 3) % 4];
    add_part(rc, {{apex, a, b, cc}}, side);
    add_part(rc, {{apex, a, cc, d}}, side);
  }
}

// The nodes on the cut are doubled: the parts below the plane take the copies; the cut mesh's
// input from the parts. Returns the number of nodes before the copies, or -1 for a flat tet.
Index double_cut_nodes(RingCutter &rc) {
  auto &x = rc.x;
  rc.out.twin.assign(x.size(), -1);
  const size_t before = x.size();
  for (size_t v = 0; v < before; ++v)
    if (rc.on_cut[v]) {
      x.push_back(x[v]);
      rc.source.push_back(rc.source[v]);
      rc.made_of.push_back(rc.made_of[v]);
      rc.out.twin[v] = Index(x.size() - 1);
      rc.out.twin.push_back(Index(v));
    }
  for (RingCutter::Part &p : rc.parts) {
    if (p.side > 0) continue;
    for (Index &v : p.tet)
      if (size_t(v) < before && rc.on_cut[size_t(v)]) v = rc.out.twin[size_t(v)];
  }
  for (const RingCutter::Part &p : rc.parts) {
    const auto &t = p.tet;
    const double vol = (x[size_t(t[1])] - x[size_t(t[0])]).cross(x[size_t(t[2])] - x[size_t(t[0])]).dot(x[size_t(t[3])] - x[size_t(t[0])]);
    if (!(vol > 1e-12 * std::pow(rc.mesh.mean_edge_length, 3))) return -1;
    for (Index v : t) rc.out.input.tets.push_back(v);
  }
  return Index(before);
}

}  // namespace

bool is_ring(const TetMesh &mesh) {
  if (mesh.num_components != 1 || mesh.boundary_tris.empty()) return false;
  std::vector<Index> faces(mesh.boundary_faces.begin(), mesh.boundary_faces.end());
  std::map<Index, Index> tri_of_face;
  for (size_t t = 0; t < mesh.boundary_faces.size(); ++t) tri_of_face[mesh.boundary_faces[t]] = Index(t);
  for (const auto &part : face_components(mesh, faces)) {
    std::set<Index> nodes;
    std::set<std::pair<Index, Index>> edges;
    for (Index f : part) {
      const auto &t = mesh.boundary_tris[size_t(tri_of_face.at(f))];
      for (int k = 0; k < 3; ++k) {
        nodes.insert(t[size_t(k)]);
        const Index p = t[size_t(k)], q = t[size_t((k + 1) % 3)];
        edges.insert({std::min(p, q), std::max(p, q)});
      }
    }
    if (int64_t(nodes.size()) - int64_t(edges.size()) + int64_t(part.size()) != 0) return false;
  }
  return true;
}

std::string rough_section(const TetMesh &mesh, Vec3 &origin, Vec3 &normal) {
  return section_plane(mesh, origin, normal);
}

std::string cut_ring(const TetMesh &mesh, const Vec3 &origin, const Vec3 &normal, RingCut &out) {
  out = RingCut();
  out.origin = origin;
  out.normal = normal.normalized();
  const size_t n = mesh.points.size();
  RingCutter rc{mesh, out, mesh.points, std::vector<double>(n), std::vector<int>(n), {}, {}, {}, {}, {}, {}, {}};
  for (size_t v = 0; v < n; ++v) rc.phi[v] = (rc.x[v] - out.origin).dot(out.normal);
  for (size_t v = 0; v < n; ++v) rc.sign[v] = rc.phi[v] > 0 ? 1 : rc.phi[v] < 0 ? -1 : 0;
  index_node_tets(rc);
  snap_to_plane(rc, section_piece(rc));
  const std::vector<char> in_piece = section_piece(rc);

  // New nodes at the crossed edges of the piece; the piece's tets split into the convex parts on
  // either side.
  rc.source.resize(n);
  std::iota(rc.source.begin(), rc.source.end(), Index(0));
  rc.made_of.resize(n);
  for (size_t v = 0; v < n; ++v) rc.made_of[v] = {{Index(v), -1}};
  rc.on_cut.assign(n, 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto &tet = mesh.tets[t];
    int lo = 1, hi = -1;
    for (Index v : tet) lo = std::min(lo, rc.sign[size_t(v)]), hi = std::max(hi, rc.sign[size_t(v)]);
    if (!in_piece[t] || !(lo < 0 && hi > 0)) {
      rc.parts.push_back({tet, hi > 0 ? 1 : -1});
      rc.on_cut.resize(rc.x.size(), 0);
      if (in_piece[t])  // a face on the plane
        for (Index v : tet)
          if (rc.sign[size_t(v)] == 0) rc.on_cut[size_t(v)] = 1;
      continue;
    }
    for (int side : {1, -1}) split_tet_side(rc, tet, side);
  }
  rc.on_cut.resize(rc.x.size(), 0);

  const Index before = double_cut_nodes(rc);
  if (before < 0) return "cutting the ring along its section leaves a flat tet";
  for (const Vec3 &p : rc.x)
    for (int k = 0; k < 3; ++k) out.input.xyz.push_back(p[k]);
  std::vector<std::array<Index, 4>> tets;
  for (const RingCutter::Part &p : rc.parts) tets.push_back(p.tet);
  std::vector<char> cut_node(rc.x.size(), 1);  // the nodes on the cut: on_cut, and their copies
  for (size_t v = 0; v < size_t(before); ++v) cut_node[v] = rc.on_cut[v];
  classify_cut_boundary(mesh, tets, rc.made_of, cut_node, size_t(before), out.input);
  out.source_node = std::move(rc.source);
  return "";
}

}  // namespace hb
