#include "blocks/methods/graph_cells/graph_cell_structure.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "blocks/hexing/structure_intervals.h"
#include "blocks/planar/arc_length.h"
#include "blocks/hexing/entity_finder.h"

namespace hb {

namespace {

std::array<Index, 2> key_of(int a, int b) {
  return a < b ? std::array<Index, 2>{Index(a), Index(b)} : std::array<Index, 2>{Index(b), Index(a)};
}

// The complex's vertices as corners: those on a curve onto it, those on a surface onto it.
void place_corners(const GraphCellComplex &c, const EntityFinder &find, BlockStructure &s) {
  for (size_t v = 0; v < c.vertices.size(); ++v) {
    Vec3 x = c.vertices[v];
    EntityRef on;
    if (c.vertex_is_corner[v]) {
      on = find.corner_at(x);
    } else if (c.vertex_on_curve[v]) {
      x = find.facets().onto_curve(x);
      on = find.curve_at(x);
    } else if (c.vertex_on_boundary[v]) {
      x = find.facets().onto_surface(x);
      on = find.surface_at(x);
    }
    s.corners.push_back(x);
    s.corner_on.push_back(on);
  }
}

// The traced lines of the complex's edges, ends at their corners, and the boundary entity of
// each boundary edge. "" or why the edges are no structure's.
std::string add_edges(const GraphCellComplex &c, const EntityFinder &find, BlockStructure &s,
                      std::vector<std::vector<Vec3>> &paths) {
  for (size_t e = 0; e < c.edges.size(); ++e) {
    const CellEdge &ce = c.edges[e];
    std::vector<Vec3> p = ce.polyline;
    p.front() = s.corners[size_t(ce.v[0])];
    p.back() = s.corners[size_t(ce.v[1])];
    paths.push_back(p);
    const std::array<Index, 2> key = key_of(ce.v[0], ce.v[1]);
    if (s.edge_paths.count(key))
      return "two lines join the points at " + format_point(s.corners[size_t(key[0])]) + " and " +
             format_point(s.corners[size_t(key[1])]);
    if (ce.v[0] > ce.v[1]) std::reverse(p.begin(), p.end());
    const Vec3 mid = by_arc_length(p, 2)[1];
    s.edge_paths[key] = std::move(p);
    if (ce.on_curve) s.boundary_edges[key] = find.curve_at(mid);
    else if (ce.on_boundary) s.boundary_edges[key] = find.surface_at(find.facets().onto_surface(mid));
  }
  return "";
}

// The boundary faces' surfaces (that of the Coons patch's centre) and the cells as blocks,
// right-handed. "" or why the faces are no structure's.
std::string add_faces_and_blocks(const GraphCellComplex &c, const EntityFinder &find,
                                 const std::vector<std::vector<Vec3>> &paths, BlockStructure &s) {
  std::map<std::array<Index, 4>, int> face_of;
  for (size_t f = 0; f < c.faces.size(); ++f) {
    const CellFace &cf = c.faces[f];
    std::array<Index, 4> key{};
    Vec3 centre = Vec3::Zero();
    for (size_t k = 0; k < 4; ++k) {
      key[k] = Index(cf.verts[k]);
      centre += by_arc_length(paths[size_t(cf.edges[k])], 2)[1] / 2.0 - s.corners[size_t(cf.verts[k])] / 4.0;
    }
    std::sort(key.begin(), key.end());
    if (!face_of.emplace(key, int(f)).second)
      return "two 4-cycles join the same four points around " + format_point(centre);
    if (cf.on_boundary) s.boundary_faces[key] = find.surface_at(find.facets().onto_surface(centre));
  }
  for (const Cell &cell : c.cells) {
    std::array<Index, 8> b{};
    for (size_t q = 0; q < 8; ++q) b[q] = Index(cell.corners[q]);
    // The corner order is a cube's up to a mirror image: mirrored, its hexes would be inverted.
    s.blocks.push_back(right_handed_block(s.corners, b));
    s.block_tet.push_back(-1);
  }
  return "";
}

// A face corner's edges and the first grid nodes along them, at the structure's counts.
class CornerRoom {
 public:
  CornerRoom(const GraphCellComplex &c, const EntityFinder &find, const BlockStructure &s, const StructureEdges &edges,
             std::vector<std::vector<Vec3>> &paths)
      : c_(c), find_(find), s_(s), edges_(edges), paths_(paths) {}

  // The room at corner k of face cf: its angle's distance to 0 or 180 degrees.
  double at(const CellFace &cf, int k) const {
    const int v = cf.verts[size_t(k)];
    const Vec3 &o = s_.corners[size_t(v)];
    const Vec3 a = first_node(cf.edges[size_t(k)], v) - o, b = first_node(cf.edges[size_t((k + 3) % 4)], v) - o;
    const double degrees = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
    return std::min(degrees, 180.0 - degrees);
  }
  // The chord of edge e between its corners (on the boundary for a boundary edge).
  std::vector<Vec3> chord(int e) const {
    const CellEdge &ce = c_.edges[size_t(e)];
    constexpr int kSamples = 16;
    std::vector<Vec3> p;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = double(k) / kSamples;
      const Vec3 q = (1 - t) * s_.corners[size_t(ce.v[0])] + t * s_.corners[size_t(ce.v[1])];
      p.push_back(ce.on_boundary && k > 0 && k < kSamples ? find_.facets().onto_surface(q) : q);
    }
    return p;
  }
  std::vector<Vec3> &path(int e) { return paths_[size_t(e)]; }

 private:
  // The grid node next to vertex v along edge e (on its curve or surface).
  Vec3 first_node(int e, int v) const {
    const CellEdge &ce = c_.edges[size_t(e)];
    const int n = edges_.count[size_t(edges_.id.at(key_of(ce.v[0], ce.v[1])))];
    const int other = ce.v[0] == v ? ce.v[1] : ce.v[0];
    if (n == 1) return s_.corners[size_t(other)];
    std::vector<Vec3> p = paths_[size_t(e)];
    if (ce.v[0] != v) std::reverse(p.begin(), p.end());
    const Vec3 q = by_arc_length(p, n)[1];
    return ce.on_curve ? find_.facets().onto_curve(q) : ce.on_boundary ? find_.facets().onto_surface(q) : q;
  }
  const GraphCellComplex &c_;
  const EntityFinder &find_;
  const BlockStructure &s_;
  const StructureEdges &edges_;
  std::vector<std::vector<Vec3>> &paths_;
};

// Two edges of a face leaving its corner nearly together, or nearly opposite, make a face
// with no room at the corner (or at the grid node across it): the hex there inverts whatever
// the grid does. Seen on the sphere: at h = 0.05 a separatrix traced from the far point
// reaches the corner along another one (the corner's own trace went astray, the diagonal
// line dropped above); at 0.045 two traces leave a point 169 degrees apart. The topology is
// right, the traces are not: one or both of the corner's edges are replaced by their chords
// (on the boundary for boundary edges), whichever leaves the most room at the corners along
// them; a curve piece is never moved. Repaired below 30 degrees of room when a chord gives
// more (a 154-degree corner on the sphere at h = 0.05 inverts its hex). What stays narrow is
// judged by the hexes: inverted ones refuse the mesh (Status::Blocks). Returns the number of
// edges replaced (traced lines the mesh does not follow).
int repair_narrow_corners(const GraphCellComplex &c, CornerRoom &room) {
  std::vector<std::vector<int>> faces_of_edge(c.edges.size());
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int e : c.faces[f].edges) faces_of_edge[size_t(e)].push_back(int(f));
  auto narrowest_at = [&](int e) {  // the least room at the corners of the faces along edge e at its ends
    double worst = 180;
    for (int f : faces_of_edge[size_t(e)])
      for (int k = 0; k < 4; ++k)
        if (c.faces[size_t(f)].verts[size_t(k)] == c.edges[size_t(e)].v[0] ||
            c.faces[size_t(f)].verts[size_t(k)] == c.edges[size_t(e)].v[1])
          worst = std::min(worst, room.at(c.faces[size_t(f)], k));
    return worst;
  };
  const double kRepair = 30.0;
  std::vector<char> replaced(c.edges.size(), 0);
  for (const CellFace &cf : c.faces)
    for (int k = 0; k < 4; ++k) {
      const double r0 = room.at(cf, k);
      if (r0 >= kRepair) continue;
      const int ea = cf.edges[size_t(k)], eb = cf.edges[size_t((k + 3) % 4)];
      std::vector<std::vector<int>> options;
      if (!c.edges[size_t(ea)].on_curve) options.push_back({ea});
      if (!c.edges[size_t(eb)].on_curve) options.push_back({eb});
      if (options.size() == 2) options.push_back({ea, eb});
      size_t best = options.size();
      double best_room = r0;
      for (size_t o = 0; o < options.size(); ++o) {
        std::vector<std::vector<Vec3>> kept;
        for (int e : options[o]) kept.push_back(room.path(e)), room.path(e) = room.chord(e);
        double r = 180;
        for (int e : options[o]) r = std::min(r, narrowest_at(e));
        if (r > best_room) best = o, best_room = r;
        for (size_t i = 0; i < options[o].size(); ++i) room.path(options[o][i]) = kept[i];
      }
      if (best < options.size())
        for (int e : options[best]) {
          room.path(e) = room.chord(e);
          replaced[size_t(e)] = 1;
        }
    }
  return int(std::count(replaced.begin(), replaced.end(), 1));
}

}  // namespace

std::string graph_cell_structure(const TetMesh &mesh, const GraphCellComplex &c, double hex_size, double max_turn,
                                 BlockStructure &out, int &num_replaced) {
  out = BlockStructure();
  num_replaced = 0;
  const EntityFinder find(mesh);
  place_corners(c, find, out);
  std::vector<std::vector<Vec3>> paths;
  std::string why = add_edges(c, find, out, paths);
  if (why.empty()) why = add_faces_and_blocks(c, find, paths, out);
  if (!why.empty()) return why;
  const EntityPlacer onto = [&](const EntityRef &on, Vec3 &x) {
    x = on.kind == NodeKind::Curve ? find.facets().onto_curve(x) : find.facets().onto_surface(x);
  };
  // The counts are the traced lines': a chord that replaces one at a narrow corner keeps them,
  // so that the repair moves the nodes and does not change their number.
  const StructureEdges edges = assign_intervals(out, hex_size, 1e300, max_turn, onto);
  for (size_t e = 0; e < edges.corners.size(); ++e) out.edge_intervals[edges.corners[e]] = edges.count[e];
  CornerRoom room(c, find, out, edges, paths);
  num_replaced = repair_narrow_corners(c, room);
  for (size_t e = 0; e < c.edges.size(); ++e) {
    std::vector<Vec3> p = paths[e];
    if (c.edges[e].v[0] > c.edges[e].v[1]) std::reverse(p.begin(), p.end());
    out.edge_paths[key_of(c.edges[e].v[0], c.edges[e].v[1])] = std::move(p);
  }
  return "";
}

}  // namespace hb
