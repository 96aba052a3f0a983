#include "blocks/hexing/boundary_padding.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>

#include "blocks/structure/hex_topology.h"
#include "core/error.h"
#include "core/disjoint_sets.h"

namespace hb {

namespace {

using Quad = std::array<Index, 4>;

Quad face_of(const std::array<Index, 8> &h, int f) {
  Quad q;
  for (int i = 0; i < 4; ++i) q[size_t(i)] = h[size_t(kHexFaces[f][i])];
  return q;
}

Quad sorted(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

struct BoundaryQuad {
  Quad nodes;  // outward order
  Index hex;
};

// The quads held by one hex only, in hex and face order.
std::vector<BoundaryQuad> boundary_quads(const BlockMeshResult &out) {
  std::vector<std::pair<Quad, std::pair<Index, int>>> all;
  all.reserve(out.hexes.size() * 6);
  for (size_t h = 0; h < out.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) all.push_back({sorted(face_of(out.hexes[h], f)), {Index(h), f}});
  std::sort(all.begin(), all.end());
  std::vector<std::pair<Index, int>> single;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    if (j - i == 1) single.push_back(all[i].second);
    i = j;
  }
  std::sort(single.begin(), single.end());
  std::vector<BoundaryQuad> quads;
  quads.reserve(single.size());
  for (const auto &hf : single) quads.push_back({face_of(out.hexes[size_t(hf.first)], hf.second), hf.first});
  return quads;
}

// Per boundary quad and edge i (nodes i, i+1), the boundary quad across it (-1: none).
std::vector<std::array<Index, 4>> quad_neighbours(const std::vector<BoundaryQuad> &quads) {
  std::vector<std::pair<std::array<Index, 2>, std::pair<Index, int>>> edges;
  for (size_t q = 0; q < quads.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      const Index a = quads[q].nodes[size_t(i)], b = quads[q].nodes[size_t((i + 1) % 4)];
      edges.push_back({{{std::min(a, b), std::max(a, b)}}, {Index(q), i}});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<Index, 4>> across(quads.size(), std::array<Index, 4>{{-1, -1, -1, -1}});
  for (size_t i = 0; i + 1 < edges.size(); ++i)
    if (edges[i + 1].first == edges[i].first) {
      const auto &p = edges[i].second, &q = edges[i + 1].second;
      across[size_t(p.first)][size_t(p.second)] = q.first;
      across[size_t(q.first)][size_t(q.second)] = p.first;
    }
  return across;
}

// Which boundary quads form one block face: quads of one block that share an edge and belong
// to different hexes (two faces of the same hex that share an edge meet at a block edge).
std::vector<Index> block_faces(const BlockMeshResult &out, const std::vector<BoundaryQuad> &quads,
                               const std::vector<std::array<Index, 4>> &across, Index &count) {
  DisjointSets<Index> sets(quads.size());
  for (size_t q = 0; q < quads.size(); ++q)
    for (Index r : across[q])
      if (r >= 0 && quads[q].hex != quads[size_t(r)].hex &&
          out.hex_block[size_t(quads[q].hex)] == out.hex_block[size_t(quads[size_t(r)].hex)])
        sets.unite(Index(q), r);
  std::vector<Index> face(quads.size(), -1), number(quads.size(), -1);
  count = 0;
  for (size_t q = 0; q < quads.size(); ++q) {
    const Index r = sets.find(Index(q));
    if (number[size_t(r)] < 0) number[size_t(r)] = count++;
    face[q] = number[size_t(r)];
  }
  return face;
}

// The inward move of a boundary node: d with n_i . d = -thickness for every face normal n_i
// around it, in the area-weighted least-squares sense, directions the normals do not span
// (along a smooth surface or a straight edge) left out.
Vec3 inward_offset(const std::vector<std::pair<Vec3, double>> &normals, double thickness) {
  Mat3 m = Mat3::Zero();
  Vec3 r = Vec3::Zero();
  for (const auto &na : normals) {
    m += na.second * na.first * na.first.transpose();
    r += na.second * na.first;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
  const double top = eig.eigenvalues().maxCoeff();
  Vec3 d = Vec3::Zero();
  if (!(top > 0)) return d;
  for (int k = 0; k < 3; ++k) {
    const double l = eig.eigenvalues()[k];
    if (l > 0.1 * top) d -= thickness * eig.eigenvectors().col(k) * (eig.eigenvectors().col(k).dot(r) / l);
  }
  return d;
}

// Inner copies of the boundary nodes (copy[v], -1 for the others), numbered after the existing
// nodes in ascending order of the boundary node (origin: per copy, its boundary node).
void add_inner_copies(BlockMeshResult &out, const std::vector<BoundaryQuad> &quads, double thickness,
                      std::vector<Index> &copy, std::vector<Index> &origin) {
  const size_t n = out.nodes.size();
  std::vector<std::vector<std::pair<Vec3, double>>> normals(n);
  for (const BoundaryQuad &q : quads) {
    const Vec3 &a = out.nodes[size_t(q.nodes[0])], &b = out.nodes[size_t(q.nodes[1])];
    const Vec3 &c = out.nodes[size_t(q.nodes[2])], &d = out.nodes[size_t(q.nodes[3])];
    const Vec3 cross = (c - a).cross(d - b);  // twice the vector area, outward
    const double area = 0.5 * cross.norm();
    if (!(area > 0)) continue;
    for (Index v : q.nodes) normals[size_t(v)].push_back({cross.normalized(), area});
  }
  copy.assign(n, -1);
  for (const BoundaryQuad &q : quads)
    for (Index v : q.nodes) copy[size_t(v)] = 0;
  // The layer takes at most half of the hex layer it is cut from: per boundary node, half its
  // shortest hex edge that leaves the boundary (a small block of one thin layer stays valid).
  std::vector<double> room(n, thickness);
  for (const auto &h : out.hexes)
    for (const auto &e : kHexEdges) {
      const Index a = h[size_t(e[0])], b = h[size_t(e[1])];
      if ((copy[size_t(a)] < 0) == (copy[size_t(b)] < 0)) continue;  // along the boundary, or inside
      const double half = 0.5 * (out.nodes[size_t(a)] - out.nodes[size_t(b)]).norm();
      for (Index v : {a, b})
        if (copy[size_t(v)] >= 0) room[size_t(v)] = std::min(room[size_t(v)], half);
    }
  for (size_t v = 0; v < n; ++v) {
    if (copy[v] < 0) continue;
    copy[v] = Index(out.nodes.size());
    origin.push_back(Index(v));
    out.nodes.push_back(out.nodes[v] + inward_offset(normals[v], room[v]));
    out.node_param.push_back(out.node_param[v]);
    out.node_class.push_back(HexNodeClass::BlockFace);
  }
}

}  // namespace

void pad_boundary(BlockMeshResult &out, double thickness) {
  const std::vector<BoundaryQuad> quads = boundary_quads(out);
  if (quads.empty()) return;
  Index num_faces = 0;
  const std::vector<std::array<Index, 4>> across = quad_neighbours(quads);
  const std::vector<Index> face = block_faces(out, quads, across, num_faces);

  const size_t n = out.nodes.size();
  std::vector<Index> copy, origin;  // origin: per copy (from n on), its boundary node
  add_inner_copies(out, quads, thickness, copy, origin);
  auto inner = [&](Index v) { return copy[size_t(v)] >= 0 ? copy[size_t(v)] : v; };

  for (auto &h : out.hexes)
    for (Index &v : h) v = inner(v);
  for (auto &c : out.block_corners)
    for (Index &v : c) v = inner(v);

  // Padding block p = num_blocks + face. Its hexes must share one grid frame (a block's
  // corner p sits at position p of a hex: block_mesh.h), so each quad is turned, from the one
  // at the face's first corner across the face, to continue its neighbour's frame: across
  // the neighbour's edge i (nodes i, i+1) node i is at position i + 3 (mod 4).
  const int first = out.num_blocks;
  std::vector<std::vector<Index>> face_quads(static_cast<size_t>(num_faces));  // ascending
  for (size_t q = 0; q < quads.size(); ++q) face_quads[size_t(face[q])].push_back(Index(q));
  std::vector<Quad> turned(quads.size());
  std::vector<char> done(quads.size(), 0);
  std::vector<std::array<Index, 8>> corners(static_cast<size_t>(num_faces));
  for (Index p = 0; p < num_faces; ++p) {
    const std::vector<Index> &mine = face_quads[size_t(p)];
    const auto &bc = out.block_corners[size_t(out.hex_block[size_t(quads[size_t(mine[0])].hex)])];
    std::vector<Index> face_nodes;
    for (Index r : mine)
      for (Index v : quads[size_t(r)].nodes) face_nodes.push_back(inner(v));
    std::sort(face_nodes.begin(), face_nodes.end());
    Quad c{{-1, -1, -1, -1}};  // the block face's corners (inner copies)
    for (int f = 0; f < 6 && c[0] < 0; ++f) {
      const Quad k = face_of(bc, f);
      bool all = true;
      for (Index v : k) all = all && std::binary_search(face_nodes.begin(), face_nodes.end(), v);
      if (all) c = k;
    }
    if (c[0] < 0) fail(Status::Internal, "mesh_blocks: a boundary block face has no 4 block corners (padding)");
    const Index c0 = origin[size_t(c[0]) - n];
    Index start = -1;
    for (Index r : mine)
      if (start < 0 && std::find(quads[size_t(r)].nodes.begin(), quads[size_t(r)].nodes.end(), c0) != quads[size_t(r)].nodes.end())
        start = r;
    auto turn = [&](Index q, Index node, int position) {
      const Quad &k = quads[size_t(q)].nodes;
      const int at = int(std::find(k.begin(), k.end(), node) - k.begin());
      for (int i = 0; i < 4; ++i) turned[size_t(q)][size_t((position + i) % 4)] = k[size_t((at + i) % 4)];
      done[size_t(q)] = 1;
    };
    turn(start, c0, 0);
    std::vector<Index> stack{start};
    while (!stack.empty()) {
      const Index q = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        // The turned edge i (nodes i, i+1) is the quad's own edge e, which across[] is kept by.
        const Index at = turned[size_t(q)][size_t(i)];
        const int e = int(std::find(quads[size_t(q)].nodes.begin(), quads[size_t(q)].nodes.end(), at) -
                          quads[size_t(q)].nodes.begin());
        const Index r = across[size_t(q)][size_t(e)];
        if (r < 0 || face[size_t(r)] != p || done[size_t(r)]) continue;
        turn(r, at, (i + 3) % 4);
        stack.push_back(r);
      }
    }
    // The corners by the position each holds in its (turned) quad: the padding block's frame.
    std::array<Index, 8> k{{-1, -1, -1, -1, -1, -1, -1, -1}};
    for (Index ci : c) {
      const Index outer_node = origin[size_t(ci) - n];
      for (Index r : mine) {
        const Quad &tr = turned[size_t(r)];
        const auto it = std::find(tr.begin(), tr.end(), outer_node);
        if (it == tr.end()) continue;
        const size_t pos = size_t(it - tr.begin());
        if (k[pos + 4] < 0 || k[pos + 4] == outer_node) k[pos + 4] = outer_node, k[pos] = ci;
      }
    }
    for (Index v : k)
      if (v < 0) fail(Status::Internal, "mesh_blocks: a padding block's quads do not form one grid");
    corners[size_t(p)] = k;
  }
  for (size_t q = 0; q < quads.size(); ++q) {
    if (!done[q]) fail(Status::Internal, "mesh_blocks: a padding quad was not reached from its face's corner");
    const Quad &t = turned[q];
    out.hexes.push_back({{inner(t[0]), inner(t[1]), inner(t[2]), inner(t[3]), t[0], t[1], t[2], t[3]}});
    out.hex_block.push_back(first + int(face[q]));
  }
  for (const auto &k : corners) out.block_corners.push_back(k);
  out.num_blocks += int(num_faces);
  out.num_inner_block_faces += 3 * int(num_faces);  // each padding block's inner face and 4 sides, shared
  out.num_boundary_block_faces = int(num_faces);
}

}  // namespace hb
