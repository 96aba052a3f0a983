#include "blocks/hexing/structure_grid.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "blocks/kernels/coons_patch.h"
#include "blocks/planar/arc_length.h"
#include "core/error.h"

namespace hb {

namespace {

struct QuadHash {
  size_t operator()(const std::array<Index, 4> &k) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the four ids
    for (Index v : k) h = (h ^ uint32_t(v)) * 1099511628211ull;
    return size_t(h);
  }
};

// A block face as the grid numbers it: corners in canonical order (the smallest id first,
// then its smaller neighbour; c[0] -> c[1] is the face's a axis, c[0] -> c[3] its b axis),
// the counts along a and b, its first inner node, the blocks it bounds.
struct FaceGrid {
  std::array<Index, 4> c{};
  int na = 0, nb = 0;
  Index first = 0;
  int num_blocks = 0;
};

// A block face seen from its block: corners at the face's local grid corners (0,0), (nu,0),
// (nu,nv), (0,nv), where u runs along the block's lower free axis.
struct LocalFace {
  std::array<Index, 4> corner{};
  int nu = 0, nv = 0;
};

// Face (axis d, side) of block b: its free axes in increasing order.
LocalFace local_face(const std::array<Index, 8> &block, const std::array<int, 3> &n, int d, int side) {
  const int a1 = d == 0 ? 1 : 0, a2 = d == 2 ? 1 : 2;
  LocalFace f;
  static constexpr int kUV[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (size_t k = 0; k < 4; ++k) {
    int x[3];
    x[d] = side, x[a1] = kUV[k][0], x[a2] = kUV[k][1];
    f.corner[k] = block[size_t(block_corner_at(x[0], x[1], x[2]))];
  }
  f.nu = n[size_t(a1)], f.nv = n[size_t(a2)];
  return f;
}

std::array<Index, 4> sorted_key(std::array<Index, 4> k) {
  std::sort(k.begin(), k.end());
  return k;
}

HexNodeClass class_of(const EntityRef &e) {
  switch (e.kind) {
    case NodeKind::Surface: return HexNodeClass::Surface;
    case NodeKind::Curve: return HexNodeClass::Curve;
    case NodeKind::Corner: return HexNodeClass::Corner;
    default: return HexNodeClass::BlockFace;
  }
}

class GridBuilder {
 public:
  GridBuilder(const BlockStructure &s, const StructureEdges &e, BlockMeshResult &out, std::vector<EntityRef> &ent,
              const BoundaryPlacer &onto_boundary)
      : s_(s), e_(e), out_(out), ent_(ent), onto_boundary_(onto_boundary) {}

  void run() {
    number_edges();
    const size_t edge_nodes = out_.nodes.size();
    number_faces();
    const size_t face_nodes = out_.nodes.size();
    number_blocks();
    if (s_.placement) {
      for (size_t b = 0; b < s_.blocks.size(); ++b) mesh_block(b);
      to_boundary(s_.corners.size(), face_nodes);
      return;
    }
    place_edges();
    to_boundary(s_.corners.size(), edge_nodes);
    place_faces();
    to_boundary(edge_nodes, face_nodes);
    for (size_t b = 0; b < s_.blocks.size(); ++b) mesh_block(b);
  }

 private:
  void add_node(const Vec3 &x, const EntityRef &on, HexNodeClass c) {
    out_.nodes.push_back(x);
    out_.node_class.push_back(c);
    ent_.push_back(on);
  }

  void number_edges() {
    out_.nodes = s_.corners;
    for (size_t c = 0; c < s_.corners.size(); ++c) {
      out_.node_class.push_back(class_of(s_.corner_on[c]));
      ent_.push_back(s_.corner_on[c]);
    }
    edge_first_.resize(e_.corners.size());
    for (size_t e = 0; e < e_.corners.size(); ++e) {
      edge_first_[e] = Index(out_.nodes.size());
      const auto it = s_.boundary_edges.find(e_.corners[e]);
      const EntityRef on = it == s_.boundary_edges.end() ? EntityRef{} : it->second;
      for (int t = 1; t < e_.count[e]; ++t) add_node(Vec3::Zero(), on, class_of(on));
    }
  }

  // Node at t intervals from corner p towards corner q along their block edge.
  Index edge_node(Index p, Index q, int t) const {
    const Index e = e_.id.at(p < q ? std::array<Index, 2>{p, q} : std::array<Index, 2>{q, p});
    const int n = e_.count[size_t(e)];
    if (t == 0) return p;
    if (t == n) return q;
    return edge_first_[size_t(e)] + (p < q ? t : n - t) - 1;
  }

  void number_faces() {
    for (size_t b = 0; b < s_.blocks.size(); ++b)
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
          const LocalFace f = local_face(s_.blocks[b], e_.block_counts[b], d, side);
          const auto [it, added] = face_id_.emplace(sorted_key(f.corner), Index(faces_.size()));
          if (added) faces_.push_back(canonical(f));
          ++faces_[size_t(it->second)].num_blocks;
        }
    for (const FaceGrid &f : faces_) {
      if (f.num_blocks > 2)
        fail(Status::Internal, "mesh_blocks: a block face is shared by " + std::to_string(f.num_blocks) + " blocks");
      (f.num_blocks == 2 ? out_.num_inner_block_faces : out_.num_boundary_block_faces) += 1;
    }
    for (FaceGrid &f : faces_) {
      f.first = Index(out_.nodes.size());
      const auto it = s_.boundary_faces.find(sorted_key(f.c));
      const EntityRef on = it == s_.boundary_faces.end() ? EntityRef{} : it->second;
      for (int k = 0; k < (f.na - 1) * (f.nb - 1); ++k) add_node(Vec3::Zero(), on, class_of(on));
    }
  }

  static FaceGrid canonical(const LocalFace &f) {
    const size_t m = size_t(std::min_element(f.corner.begin(), f.corner.end()) - f.corner.begin());
    const size_t next = (m + 1) % 4, prev = (m + 3) % 4;
    const size_t n1 = f.corner[next] < f.corner[prev] ? next : prev, n3 = n1 == next ? prev : next;
    FaceGrid g;
    g.c = {f.corner[m], f.corner[n1], f.corner[(m + 2) % 4], f.corner[n3]};
    const bool a_along_u = std::min(m, n1) % 2 == 0 && std::max(m, n1) - std::min(m, n1) == 1;
    g.na = a_along_u ? f.nu : f.nv;
    g.nb = a_along_u ? f.nv : f.nu;
    return g;
  }

  // The inner node (u, v) of a block's local face f, 0 < u < nu, 0 < v < nv.
  Index face_node(const LocalFace &f, int u, int v) const {
    const FaceGrid &g = faces_[size_t(face_id_.at(sorted_key(f.corner)))];
    static constexpr int kUV[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto pos = [&](Index c) { return size_t(std::find(f.corner.begin(), f.corner.end(), c) - f.corner.begin()); };
    const size_t m = pos(g.c[0]), p1 = pos(g.c[1]);
    const int mu = kUV[m][0] * f.nu, mv = kUV[m][1] * f.nv;
    const bool a_along_u = kUV[p1][0] != kUV[m][0];
    const int a = a_along_u ? std::abs(u - mu) : std::abs(v - mv);
    const int b = a_along_u ? std::abs(v - mv) : std::abs(u - mu);
    return g.first + Index((b - 1) * (g.na - 1) + (a - 1));
  }

  void number_blocks() {
    block_first_.resize(s_.blocks.size());
    for (size_t b = 0; b < s_.blocks.size(); ++b) {
      block_first_[b] = Index(out_.nodes.size());
      const auto &n = e_.block_counts[b];
      const int inner = (n[0] - 1) * (n[1] - 1) * (n[2] - 1);
      for (int k = 0; k < inner; ++k) add_node(Vec3::Zero(), EntityRef{}, HexNodeClass::BlockInterior);
    }
  }

  // The boundary nodes among [from, to) onto their surface or curve, before the faces and
  // blocks inside them are interpolated from them.
  void to_boundary(size_t from, size_t to) {
    if (!onto_boundary_) return;
    for (size_t v = from; v < to; ++v)
      if (ent_[v].kind == NodeKind::Surface || ent_[v].kind == NodeKind::Curve) onto_boundary_(v, out_.nodes[v]);
  }

  void place_edges() {
    for (size_t e = 0; e < e_.corners.size(); ++e) {
      const int n = e_.count[e];
      const auto path = s_.edge_paths.find(e_.corners[e]);
      if (path != s_.edge_paths.end()) {
        const std::vector<Vec3> p = by_arc_length(path->second, n);
        for (int t = 1; t < n; ++t) out_.nodes[size_t(edge_first_[e] + t - 1)] = p[size_t(t)];
        continue;
      }
      const Vec3 &p = s_.corners[size_t(e_.corners[e][0])], &q = s_.corners[size_t(e_.corners[e][1])];
      for (int t = 1; t < n; ++t) out_.nodes[size_t(edge_first_[e] + t - 1)] = p + (q - p) * (double(t) / n);
    }
  }

  // Coons patch of each face's four edges, in its canonical frame.
  void place_faces() {
    for (const FaceGrid &g : faces_) {
      const auto x = [&](Index id) -> const Vec3 & { return out_.nodes[size_t(id)]; };
      for (int b = 1; b < g.nb; ++b)
        for (int a = 1; a < g.na; ++a) {
          out_.nodes[size_t(g.first + (b - 1) * (g.na - 1) + (a - 1))] =
              coons_patch(double(a) / g.na, double(b) / g.nb, x(edge_node(g.c[0], g.c[1], a)),
                          x(edge_node(g.c[3], g.c[2], a)), x(edge_node(g.c[0], g.c[3], b)),
                          x(edge_node(g.c[1], g.c[2], b)), x(g.c[0]), x(g.c[1]), x(g.c[2]), x(g.c[3]));
        }
    }
  }

  // Node id of the block's grid node (i, j, k) on its boundary or inside.
  Index grid_node(size_t b, const std::array<int, 3> &ijk) const {
    const auto &n = e_.block_counts[b];
    const auto &block = s_.blocks[b];
    int fixed = 0, free_axis[3], num_free = 0, side[3];
    for (int a = 0; a < 3; ++a) {
      side[a] = ijk[size_t(a)] == 0 ? 0 : ijk[size_t(a)] == n[size_t(a)] ? 1 : -1;
      if (side[a] >= 0) ++fixed;
      else free_axis[num_free++] = a;
    }
    if (fixed == 3) return block[size_t(block_corner_at(side[0], side[1], side[2]))];
    if (fixed == 2) {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) lo[a] = hi[a] = std::max(side[a], 0);
      const int f = free_axis[0];
      lo[f] = 0, hi[f] = 1;
      return edge_node(block[size_t(block_corner_at(lo[0], lo[1], lo[2]))],
                       block[size_t(block_corner_at(hi[0], hi[1], hi[2]))], ijk[size_t(f)]);
    }
    if (fixed == 1) {
      const int d = 3 - free_axis[0] - free_axis[1];
      return face_node(local_face(block, n, d, side[d]), ijk[size_t(free_axis[0])], ijk[size_t(free_axis[1])]);
    }
    return block_first_[b] + Index(((ijk[2] - 1) * (n[1] - 1) + (ijk[1] - 1)) * (n[0] - 1) + (ijk[0] - 1));
  }

  void mesh_block(size_t b);

  const BlockStructure &s_;
  const StructureEdges &e_;
  BlockMeshResult &out_;
  std::vector<EntityRef> &ent_;
  const BoundaryPlacer &onto_boundary_;
  std::vector<Index> edge_first_, block_first_;
  std::vector<FaceGrid> faces_;
  std::unordered_map<std::array<Index, 4>, Index, QuadHash> face_id_;
};

// The block's node grid, its inner nodes by transfinite interpolation, its hexes.
void GridBuilder::mesh_block(size_t b) {
  const auto &n = e_.block_counts[b];
  const auto at = [&](int i, int j, int k) { return size_t((k * (n[1] + 1) + j) * (n[0] + 1) + i); };
  std::vector<Index> ids(size_t((n[0] + 1) * (n[1] + 1) * (n[2] + 1)));
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) ids[at(i, j, k)] = grid_node(b, {i, j, k});
  const auto x = [&](int i, int j, int k) -> const Vec3 & { return out_.nodes[size_t(ids[at(i, j, k)])]; };
  if (s_.placement)
    for (int k = 0; k <= n[2]; ++k)
      for (int j = 0; j <= n[1]; ++j)
        for (int i = 0; i <= n[0]; ++i) {
          const size_t v = size_t(ids[at(i, j, k)]);
          if (v >= s_.corners.size()) out_.nodes[v] = s_.placement(Index(b), {i, j, k}, n);
        }
  for (int k = 1; k < n[2] && !s_.placement; ++k)
    for (int j = 1; j < n[1]; ++j)
      for (int i = 1; i < n[0]; ++i) {
        const int ijk[3] = {i, j, k};
        const double t[3] = {double(i) / n[0], double(j) / n[1], double(k) / n[2]};
        Vec3 p = Vec3::Zero();
        // Sum over the 26 boundary pieces of the cube (faces +, edges -, corners +): a piece
        // fixes some axes at 0 or n and leaves the others at (i, j, k).
        for (int code = 1; code < 27; ++code) {
          int c[3] = {code % 3, (code / 3) % 3, code / 9}, g[3];
          double w = 1;
          int num_fixed = 0;
          for (int a = 0; a < 3; ++a) {
            if (c[a] == 0) g[a] = ijk[a];
            else {
              g[a] = c[a] == 1 ? 0 : n[size_t(a)];
              w *= c[a] == 1 ? 1 - t[a] : t[a];
              ++num_fixed;
            }
          }
          p += (num_fixed == 2 ? -w : w) * x(g[0], g[1], g[2]);
        }
        out_.nodes[size_t(ids[at(i, j, k)])] = p;
      }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        out_.hexes.push_back({ids[at(i, j, k)], ids[at(i + 1, j, k)], ids[at(i + 1, j + 1, k)], ids[at(i, j + 1, k)],
                              ids[at(i, j, k + 1)], ids[at(i + 1, j, k + 1)], ids[at(i + 1, j + 1, k + 1)],
                              ids[at(i, j + 1, k + 1)]});
        out_.hex_block.push_back(int32_t(b));
      }
}

}  // namespace

void build_structure_grid(const BlockStructure &s, const StructureEdges &edges, BlockMeshResult &out,
                          std::vector<EntityRef> &node_entity, const BoundaryPlacer &onto_boundary) {
  out.nodes.clear(), out.node_class.clear(), out.hexes.clear(), out.hex_block.clear(), node_entity.clear();
  out.num_inner_block_faces = out.num_boundary_block_faces = 0;
  GridBuilder(s, edges, out, node_entity, onto_boundary).run();
  out.block_corners = s.blocks;
  out.num_blocks = int(s.blocks.size());
}

}  // namespace hb
