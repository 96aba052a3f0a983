#include "blocks/methods/stepped/stepped_structure.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "blocks/hexing/entity_finder.h"
#include "blocks/hexing/structure_boundary.h"
#include "core/clamped_count.h"

namespace hb {

namespace {

std::array<Index, 2> edge_key(Index a, Index b) { return a < b ? std::array<Index, 2>{a, b} : std::array<Index, 2>{b, a}; }

// Side k of 2D block f: its polyline from corner k to corner k + 1.
std::vector<Vec2> side_polyline(const CapGraph &g, const CapFace &face, int k) {
  const size_t n = face.half_edges.size();
  size_t i = size_t(face.corner[size_t(k)]);
  const size_t end = size_t(face.corner[size_t((k + 1) % 4)]);
  std::vector<Vec2> p;
  do {
    const std::vector<Vec2> q = half_poly(g, face.half_edges[i]);
    p.insert(p.end(), q.begin() + (p.empty() ? 0 : 1), q.end());
    i = (i + 1) % n;
  } while (i != end);
  return p;
}

class StructureBuilder {
 public:
  StructureBuilder(const SteppedExtrusion &ex, BlockStructure &s) : ex_(ex), s_(s) {}

  Index corner(int vertex, size_t level, const Vec2 &p) {
    const auto [it, added] = corner_of_.emplace(std::make_pair(vertex, level), Index(s_.corners.size()));
    if (added) s_.corners.push_back(ex_.frame.to3d(p, ex_.levels[level]));
    return it->second;
  }
  // The side from corner a to corner b at a level: its path (when it is no segment), its count.
  void side(Index a, Index b, const std::vector<Vec2> &poly, size_t level, int count) {
    const std::array<Index, 2> key = edge_key(a, b);
    s_.edge_intervals[key] = count;
    if (poly.size() <= 2 || s_.edge_paths.count(key)) return;
    std::vector<Vec3> path;
    for (const Vec2 &q : poly) path.push_back(ex_.frame.to3d(q, ex_.levels[level]));
    path.front() = s_.corners[size_t(a)], path.back() = s_.corners[size_t(b)];
    if (a > b) std::reverse(path.begin(), path.end());
    s_.edge_paths[key] = std::move(path);
  }

 private:
  const SteppedExtrusion &ex_;
  BlockStructure &s_;
  std::map<std::pair<int, size_t>, Index> corner_of_;
};

// Where the blocks' grid nodes go: the cap's quad mesh (Coons, Winslow where it folds, smoothed
// in 2D) extruded through the slab, uniform in height. Per block its 2D block, slab and whether
// its corner order is the 2D block's mirrored (its axes 0 and 1 along the 2D block's j and i).
class ExtrudedQuads {
 public:
  ExtrudedQuads(const SteppedExtrusion &ex, const CapQuadMesh &quads) : ex_(ex), quads_(quads) {
    int first = 0;
    for (const auto &c : quads.face_counts) {
      first_quad_.push_back(first);
      first += c[0] * c[1];
    }
  }
  void add_block(size_t face, size_t slab, bool mirrored) { blocks_.push_back({face, slab, mirrored}); }

  Vec3 operator()(Index b, const std::array<int, 3> &ijk, const std::array<int, 3> &n) const {
    const Block &k = blocks_[size_t(b)];
    const double u = double(ijk[0]) / n[0], v = double(ijk[1]) / n[1];
    const Vec2 p = k.mirrored ? at(k.face, v, u) : at(k.face, u, v);
    const double lo = ex_.levels[k.slab], hi = ex_.levels[k.slab + 1];
    return ex_.frame.to3d(p, lo + (hi - lo) * double(ijk[2]) / n[2]);
  }

 private:
  struct Block {
    size_t face, slab;
    bool mirrored;
  };
  // The 2D block's quad mesh at (s, t) in [0, 1]^2 along its sides 0 and 1: a node where the
  // counts agree, else bilinear in its quad.
  Vec2 at(size_t f, double s, double t) const {
    const int n = quads_.face_counts[f][0], m = quads_.face_counts[f][1];
    const double x = s * n, y = t * m;
    const int i = std::min(int(std::floor(x)), n - 1), j = std::min(int(std::floor(y)), m - 1);
    const auto &q = quads_.quads[size_t(first_quad_[f] + j * n + i)];
    const double a = x - i, c = y - j;
    const auto node = [&](int k) { return quads_.nodes[size_t(q[size_t(k)])]; };
    return (1 - a) * (1 - c) * node(0) + a * (1 - c) * node(1) + a * c * node(2) + (1 - a) * c * node(3);
  }
  const SteppedExtrusion &ex_;
  const CapQuadMesh &quads_;
  std::vector<int> first_quad_;
  std::vector<Block> blocks_;
};

}  // namespace

BlockStructure stepped_structure(const TetMesh &mesh, const SteppedExtrusion &ex, const SteppedLayout &lay,
                                 const CapQuadMesh &quads, double hex_size, double tol) {
  BlockStructure s;
  StructureBuilder build(ex, s);
  ExtrudedQuads place(ex, quads);
  const CapGraph &g = lay.graph;
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const CapFace &face = g.faces[f];
    std::array<int, 4> v{};
    std::array<std::vector<Vec2>, 4> sides;
    for (int k = 0; k < 4; ++k) {
      v[size_t(k)] = half_tail(g, face.half_edges[size_t(face.corner[size_t(k)])]);
      sides[size_t(k)] = side_polyline(g, face, k);
    }
    for (size_t slab = 0; slab < ex.sections.size(); ++slab) {
      if (!lay.in_slab[f][slab]) continue;
      std::array<Index, 8> b{};
      for (size_t level : {slab, slab + 1})
        for (size_t k = 0; k < 4; ++k)
          b[k + (level == slab ? 0 : 4)] = build.corner(v[k], level, g.vertices[size_t(v[k])].p);
      for (size_t level : {slab, slab + 1})
        for (size_t k = 0; k < 4; ++k) {
          const size_t off = level == slab ? 0 : 4;
          build.side(b[off + k], b[off + (k + 1) % 4], sides[k], level, quads.face_counts[f][k % 2]);
        }
      // The layers of the slab: its height over the hex size, at least one.
      const int layers = clamped_count(std::round((ex.levels[slab + 1] - ex.levels[slab]) / hex_size), 1);
      for (size_t k = 0; k < 4; ++k) s.edge_intervals[edge_key(b[k], b[k + 4])] = layers;
      s.blocks.push_back(right_handed_block(s.corners, b));
      place.add_block(f, slab, s.blocks.back()[1] != b[1]);
      s.block_tet.push_back(-1);
    }
  }
  const EntityFinder find(mesh);
  name_structure_boundary(find, tol, s);
  // A corner of the overlay on a round outline lies on the fitted circle, off the side's facets
  // by their sagitta: onto its curve or surface, and the paths' ends with it.
  for (size_t c = 0; c < s.corners.size(); ++c) {
    const NodeKind k = s.corner_on[c].kind;
    if (k == NodeKind::Curve) s.corners[c] = find.facets().onto_curve(s.corners[c]);
    if (k == NodeKind::Surface) s.corners[c] = find.facets().onto_surface(s.corners[c]);
  }
  for (auto &[key, path] : s.edge_paths) path.front() = s.corners[size_t(key[0])], path.back() = s.corners[size_t(key[1])];
  s.placement = place;
  return s;
}

}  // namespace hb
