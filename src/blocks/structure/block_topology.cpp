// Block topology from the hexes: each block's grid is recovered by walking from the hex that
// holds its corner 0, cell by cell across shared quads, so that nothing a method believes
// about its blocks is trusted; faces and edges are then merged by their node sets (an edge by
// its chain of nodes, since two block edges of a ring may join the same two corners).
#include "blocks/structure/block_topology.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "blocks/block_mesh.h"
#include "blocks/structure/hex_topology.h"
#include "core/error.h"

namespace hb {

namespace {

using Quad = std::array<Index, 4>;
using Cell = std::array<Index, 8>;  // a grid cell's nodes, in Gmsh order of the grid's axes

// The 4 corner positions of a hex on the side coordinate d == s.
std::array<int, 4> side(int d, int s) {
  std::array<int, 4> q{};
  int n = 0;
  for (int p = 0; p < 8; ++p)
    if (kHexCorner[p][d] == s) q[size_t(n++)] = p;
  return q;
}

Quad sorted_quad(const Cell &c, const std::array<int, 4> &pos) {
  Quad k;
  for (size_t i = 0; i < 4; ++i) k[i] = c[size_t(pos[i])];
  std::sort(k.begin(), k.end());
  return k;
}

[[noreturn]] void not_a_grid(int b, const std::string &why) {
  fail(Status::Blocks, "mesh_blocks: block " + std::to_string(b) + " is not a structured grid of hexes (" + why + ")");
}

// Every quad of every hex with its hex, sorted: the hexes across a quad by binary search.
class QuadIndex {
 public:
  explicit QuadIndex(const std::vector<Cell> &hexes) {
    entries_.reserve(hexes.size() * 6);
    for (size_t h = 0; h < hexes.size(); ++h)
      for (int d = 0; d < 3; ++d)
        for (int s = 0; s < 2; ++s) entries_.push_back({sorted_quad(hexes[h], side(d, s)), Index(h)});
    std::sort(entries_.begin(), entries_.end());
  }
  // The hex other than h that holds quad k, -1 when none (a boundary quad).
  Index across(const Quad &k, Index h) const {
    for (Index g : holders(k))
      if (g != h) return g;
    return -1;
  }
  // The hexes that hold quad k, ascending.
  std::vector<Index> holders(const Quad &k) const {
    std::vector<Index> hs;
    for (auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(k, Index(-1)));
         it != entries_.end() && it->first == k; ++it)
      hs.push_back(it->second);
    return hs;
  }

 private:
  std::vector<std::pair<Quad, Index>> entries_;
};

// One block's structured grid: nodes (ni+1) x (nj+1) x (nk+1), i fastest.
struct Grid {
  std::array<int, 3> n{{0, 0, 0}};  // cells per axis
  std::vector<Index> nodes;
  Index &at(int i, int j, int k) { return nodes[size_t(i + (n[0] + 1) * (j + (n[1] + 1) * k))]; }
  Index at(const std::array<int, 3> &g) const { return nodes[size_t(g[0] + (n[0] + 1) * (g[1] + (n[1] + 1) * g[2]))]; }
};

class GridWalker {
 public:
  GridWalker(const BlockMeshResult &r, const QuadIndex &quads) : r_(r), quads_(quads) {}

  // The cell beyond `cur` (held by hex h) in +d, or false when no hex of the same block lies
  // there. The next cell's nodes on the shared side are cur's; each of its other nodes is the
  // next hex's node joined by a hex edge to the shared one.
  bool step(int b, Index h, const Cell &cur, int d, Index &next_h, Cell &next) const {
    const std::array<int, 4> up = side(d, 1);
    const Quad shared = sorted_quad(cur, up);
    next_h = quads_.across(shared, h);
    if (next_h < 0 || r_.hex_block[size_t(next_h)] != b) return false;
    const Cell &g = r_.hexes[size_t(next_h)];
    for (int p : up) {
      int x[3] = {kHexCorner[p][0], kHexCorner[p][1], kHexCorner[p][2]};
      x[d] = 0;
      next[size_t(hex_corner_at(x[0], x[1], x[2]))] = cur[size_t(p)];
      const int at = int(std::find(g.begin(), g.end(), cur[size_t(p)]) - g.begin());
      Index beyond = -1;
      for (int f = 0; f < 3 && at < 8; ++f) {
        int y[3] = {kHexCorner[at][0], kHexCorner[at][1], kHexCorner[at][2]};
        y[f] ^= 1;
        const Index v = g[size_t(hex_corner_at(y[0], y[1], y[2]))];
        if (!std::binary_search(shared.begin(), shared.end(), v)) beyond = v;
      }
      if (beyond < 0) not_a_grid(b, "hex " + std::to_string(next_h) + " does not continue the grid");
      next[size_t(p)] = beyond;
    }
    return true;
  }

  Grid walk(int b, const std::vector<Index> &block_hexes) const {
    const Index c0 = r_.block_corners[size_t(b)][0];
    Index h0 = -1;
    int at = -1, holders = 0;
    for (Index h : block_hexes) {
      const Cell &c = r_.hexes[size_t(h)];
      const auto it = std::find(c.begin(), c.end(), c0);
      if (it == c.end()) continue;
      ++holders;
      h0 = h;
      at = int(it - c.begin());
    }
    if (holders != 1) not_a_grid(b, "its corner node " + std::to_string(c0) + " lies in " + std::to_string(holders) + " of its hexes");
    // The grid's axes leave c0 along the corner hex's edges; flipping an odd number of the
    // hex's axes would mirror the grid, so two of them are then swapped back.
    const int *a = kHexCorner[at];
    const bool mirrored = (a[0] + a[1] + a[2]) % 2 == 1;
    Cell first;
    for (int p = 0; p < 8; ++p) {
      int x = kHexCorner[p][0], y = kHexCorner[p][1];
      if (mirrored) std::swap(x, y);
      first[size_t(p)] = r_.hexes[size_t(h0)][size_t(hex_corner_at(a[0] ^ x, a[1] ^ y, a[2] ^ kHexCorner[p][2]))];
    }

    Grid g;
    for (int d = 0; d < 3; ++d) {
      Index h = h0, nh;
      Cell cur = first, next;
      g.n[size_t(d)] = 1;
      while (step(b, h, cur, d, nh, next)) {
        if (++g.n[size_t(d)] > int(block_hexes.size())) not_a_grid(b, "its hexes close up into a ring");
        h = nh;
        cur = next;
      }
    }
    const size_t cells = size_t(g.n[0]) * size_t(g.n[1]) * size_t(g.n[2]);
    if (cells != block_hexes.size())
      not_a_grid(b, std::to_string(block_hexes.size()) + " hexes, but its grid from the corner is " + std::to_string(g.n[0]) +
                        " x " + std::to_string(g.n[1]) + " x " + std::to_string(g.n[2]));
    g.nodes.assign(size_t(g.n[0] + 1) * size_t(g.n[1] + 1) * size_t(g.n[2] + 1), -1);

    // Cells in i, j, k order, each reached from the one before it along the first axis that
    // has one; every node a cell gives must agree with what earlier cells gave.
    std::vector<Index> cell_hex(cells, -1);
    std::vector<Cell> cell_nodes(cells);
    std::set<Index> used;
    auto id = [&](int i, int j, int k) { return size_t(i + g.n[0] * (j + g.n[1] * k)); };
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          Index h = h0;
          Cell c = first;
          if (i + j + k > 0) {
            const int d = i > 0 ? 0 : j > 0 ? 1 : 2;
            const size_t from = d == 0 ? id(i - 1, j, k) : d == 1 ? id(i, j - 1, k) : id(i, j, k - 1);
            if (!step(b, cell_hex[from], cell_nodes[from], d, h, c))
              not_a_grid(b, "no hex at cell (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ")");
          }
          if (!used.insert(h).second) not_a_grid(b, "hex " + std::to_string(h) + " is two cells of the grid");
          cell_hex[id(i, j, k)] = h;
          cell_nodes[id(i, j, k)] = c;
          for (int p = 0; p < 8; ++p) {
            Index &v = g.at(i + kHexCorner[p][0], j + kHexCorner[p][1], k + kHexCorner[p][2]);
            if (v >= 0 && v != c[size_t(p)]) not_a_grid(b, "hex " + std::to_string(h) + " does not fit its neighbours");
            v = c[size_t(p)];
          }
        }

    std::vector<Index> sorted = g.nodes;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      fail(Status::Blocks, "mesh_blocks: block " + std::to_string(b) + " is not a topological cube (its grid meets itself)");
    std::array<Index, 8> want = r_.block_corners[size_t(b)], got;
    for (int p = 0; p < 8; ++p)
      got[size_t(p)] = g.at({{kHexCorner[p][0] * g.n[0], kHexCorner[p][1] * g.n[1], kHexCorner[p][2] * g.n[2]}});
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    if (want != got) not_a_grid(b, "its 8 corners are not the corners of the grid of its hexes");
    return g;
  }

 private:
  const BlockMeshResult &r_;
  const QuadIndex &quads_;
};

// Grid position of node (u, v) on side s of axis d (u, v in units of cells along the two
// other axes, d+1 and d+2).
std::array<int, 3> on_side(const Grid &g, int d, int s, int u, int v) {
  std::array<int, 3> x{};
  x[size_t(d)] = s * g.n[size_t(d)];
  x[size_t((d + 1) % 3)] = u;
  x[size_t((d + 2) % 3)] = v;
  return x;
}

class Merger {
 public:
  Merger(const BlockMeshResult &r, const QuadIndex &quads, BlockTopology &t) : r_(r), quads_(quads), t_(t) {}

  void add_faces(int b, const Grid &g) {
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) add_face(b, g, d, s);
  }

  void add_edges(const Grid &g) {
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 4; ++e) {
        std::array<int, 3> x{};
        x[size_t((d + 1) % 3)] = (e & 1) * g.n[size_t((d + 1) % 3)];
        x[size_t((d + 2) % 3)] = (e >> 1) * g.n[size_t((d + 2) % 3)];
        std::vector<Index> chain;
        for (x[size_t(d)] = 0; x[size_t(d)] <= g.n[size_t(d)]; ++x[size_t(d)]) chain.push_back(g.at(x));
        std::vector<Index> key = chain;
        if (key.front() > key.back()) std::reverse(key.begin(), key.end());
        if (!edges_.emplace(key, int(t_.edge_corners.size())).second) continue;
        t_.edge_corners.push_back({{chain.front(), chain.back()}});
        t_.edge_nodes.insert(t_.edge_nodes.end(), chain.begin(), chain.end());
        t_.edge_offsets.push_back(int64_t(t_.edge_nodes.size()));
      }
  }

 private:
  void add_face(int b, const Grid &g, int d, int s) {
    const int nu = g.n[size_t((d + 1) % 3)], nv = g.n[size_t((d + 2) % 3)];
    const std::string where = "face " + std::to_string(2 * d + s) + " of block " + std::to_string(b);
    // The blocks beyond each of the face's quads (-1: the boundary): all must agree.
    std::set<int> beyond;
    for (int u = 0; u < nu; ++u)
      for (int v = 0; v < nv; ++v) {
        Quad k{{g.at(on_side(g, d, s, u, v)), g.at(on_side(g, d, s, u + 1, v)), g.at(on_side(g, d, s, u + 1, v + 1)),
                g.at(on_side(g, d, s, u, v + 1))}};
        std::sort(k.begin(), k.end());
        // One hex of the block holds the quad; a second one would glue the block to itself.
        int mine = 0, ob = -1;
        for (Index h : quads_.holders(k)) {
          if (r_.hex_block[size_t(h)] == b) ++mine;
          else ob = r_.hex_block[size_t(h)];
        }
        if (mine > 1) fail(Status::Blocks, "mesh_blocks: " + where + " is glued to the block itself");
        beyond.insert(ob);
      }
    if (beyond.size() > 1) {
      std::string who;
      for (int o : beyond)
        who += (who.empty() ? "" : o == *beyond.rbegin() ? " and " : ", ") + (o < 0 ? std::string("the boundary") : "block " + std::to_string(o));
      fail(Status::Blocks, "mesh_blocks: " + where + " meets " + who + ": a T-junction");
    }
    const int other = *beyond.begin();

    std::vector<Index> key;
    for (int u = 0; u <= nu; ++u)
      for (int v = 0; v <= nv; ++v) key.push_back(g.at(on_side(g, d, s, u, v)));
    std::sort(key.begin(), key.end());
    const auto found = faces_.find(key);
    if (found != faces_.end()) {
      if (t_.face_blocks[size_t(found->second)] != std::array<int32_t, 2>{{int32_t(other), int32_t(b)}})
        fail(Status::Blocks, "mesh_blocks: " + where + " is a face of more than two blocks");
      return;
    }
    if (other >= 0 && other < b)
      fail(Status::Blocks, "mesh_blocks: " + where + " covers only part of a face of block " + std::to_string(other) +
                               ": a T-junction");
    faces_.emplace(key, int(t_.face_corners.size()));
    // Counter-clockwise seen from outside: axes d+1, d+2 turn positively about +d (the grid is
    // right-handed), so the +d side (s = 1) takes them in that order, the other side reversed.
    std::array<Index, 4> c{{g.at(on_side(g, d, s, 0, 0)), g.at(on_side(g, d, s, nu, 0)), g.at(on_side(g, d, s, nu, nv)),
                            g.at(on_side(g, d, s, 0, nv))}};
    if (s == 0) std::swap(c[1], c[3]);
    t_.face_corners.push_back(c);
    t_.face_blocks.push_back({{int32_t(b), int32_t(other)}});
  }

  const BlockMeshResult &r_;
  const QuadIndex &quads_;
  BlockTopology &t_;
  std::map<std::vector<Index>, int> faces_, edges_;
};

}  // namespace

int BlockTopology::num_inner_faces() const {
  int n = 0;
  for (const auto &fb : face_blocks) n += fb[1] >= 0;
  return n;
}

BlockTopology block_topology(const BlockMeshResult &r) {
  const int nb = r.num_blocks;
  if (r.hex_block.size() != r.hexes.size() || r.block_corners.size() != size_t(nb))
    fail(Status::Internal, "block_topology: the block arrays do not match the hexes");
  std::vector<std::vector<Index>> block_hexes(size_t(std::max(nb, 0)));
  for (size_t h = 0; h < r.hexes.size(); ++h) {
    const int b = r.hex_block[h];
    if (b < 0 || b >= nb)
      fail(Status::Blocks, "mesh_blocks: hex " + std::to_string(h) + " has block id " + std::to_string(b) + ", not in 0.." +
                               std::to_string(nb - 1));
    block_hexes[size_t(b)].push_back(Index(h));
  }
  const QuadIndex quads(r.hexes);
  const GridWalker walker(r, quads);
  BlockTopology t;
  Merger merger(r, quads, t);
  std::vector<Grid> grids;
  grids.reserve(size_t(std::max(nb, 0)));
  for (int b = 0; b < nb; ++b) {
    if (block_hexes[size_t(b)].empty()) fail(Status::Blocks, "mesh_blocks: block " + std::to_string(b) + " has no hex");
    grids.push_back(walker.walk(b, block_hexes[size_t(b)]));
  }
  // Faces of all blocks before any edge: a T-junction is reported as such, not as whatever
  // edge mismatch it causes.
  for (int b = 0; b < nb; ++b) merger.add_faces(b, grids[size_t(b)]);
  for (int b = 0; b < nb; ++b) merger.add_edges(grids[size_t(b)]);
  for (const auto &c : r.block_corners) t.vertices.insert(t.vertices.end(), c.begin(), c.end());
  std::sort(t.vertices.begin(), t.vertices.end());
  t.vertices.erase(std::unique(t.vertices.begin(), t.vertices.end()), t.vertices.end());
  return t;
}

}  // namespace hb
