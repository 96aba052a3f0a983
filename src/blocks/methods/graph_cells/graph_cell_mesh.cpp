#include "blocks/methods/graph_cells/graph_cell_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "blocks/kernels/coons_patch.h"
#include "blocks/planar/arc_length.h"
#include "blocks/hexing/curvature_intervals.h"
#include "blocks/hexing/faceting_gap.h"
#include "blocks/methods/graph_cells/graph_cells.h"
#include "blocks/hexing/hex_quality.h"
#include "blocks/structure/hex_topology.h"
#include "blocks/hexing/sweep_projector.h"
#include "blocks/hexing/winslow_block.h"
#include "core/checked_size.h"
#include "core/clamped_count.h"
#include "core/disjoint_sets.h"
#include "core/error.h"
#include "graph/boundary_lines.h"

namespace hb {

namespace {
constexpr const char *kSmallHexSize = "the hex size is too small for this part: choose a larger one";
}  // namespace

namespace {

[[noreturn]] void not_implemented(const std::string &why) {
  fail(Status::NotImplemented, "blocks from the singularity graph's cells: " + why);
}

// The point of face f's Coons patch at (i, j) / kSamples, from its edges sampled by arc
// length at kSamples intervals (samples[e][k] from the edge's v[0]).
constexpr int kSamples = 16;

Vec3 coons_sample(const GraphCellComplex &c, const std::vector<std::vector<Vec3>> &samples, int f, int i, int j) {
  const CellFace &cf = c.faces[size_t(f)];
  auto on = [&](int k, int t) {  // point t of face edge k counted from verts[k]
    const int e = cf.edges[size_t(k)];
    return samples[size_t(e)][size_t(c.edges[size_t(e)].v[0] == cf.verts[size_t(k)] ? t : kSamples - t)];
  };
  const int n = kSamples;
  const double u = double(i) / n, v = double(j) / n;
  return coons_patch(u, v, on(0, i), on(2, n - i), on(3, n - j), on(1, j), on(0, 0), on(1, 0), on(2, 0), on(3, 0));
}

// One interval count per class of opposite edges: the longest line of the class over the hex
// size, at least 1. The lines are the edges and the middle iso-lines of the faces (pulled onto
// the boundary on boundary faces): across a curved face the middle line is longer than its
// sides (by 28% across a face of the cubed sphere), and counting from the sides alone would
// leave its middle hexes that much larger than asked for. The lines on the boundary (its edges,
// the boundary faces' middle lines) also bound the count by their turning
// (curvature_intervals.h, max_turn per interval; 0: none): the chords of the boundary quads then
// lose under 1% of the volume at the default bound.
std::vector<int> interval_counts(const GraphCellComplex &c, const SideProjector &surface, double hex_size,
                                 double max_turn) {
  DisjointSets<> classes(c.edges.size());
  auto find = [&](int x) { return classes.find(x); };
  for (const CellFace &f : c.faces)
    for (int k = 0; k < 2; ++k) classes.unite(f.edges[size_t(k)], f.edges[size_t(k + 2)]);
  auto length = [](const std::vector<Vec3> &p) {
    double l = 0;
    for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
    return l;
  };
  std::vector<double> longest(c.edges.size(), 0.0);
  std::vector<int> turning(c.edges.size(), 1);
  std::vector<std::vector<Vec3>> samples;
  for (size_t e = 0; e < c.edges.size(); ++e) {
    samples.push_back(by_arc_length(c.edges[e].polyline, kSamples));
    double &m = longest[size_t(find(int(e)))];
    m = std::max(m, length(c.edges[e].polyline));
    if (c.edges[e].on_boundary || c.edges[e].on_curve) {
      int &t = turning[size_t(find(int(e)))];
      t = std::max(t, curvature_intervals(c.edges[e].polyline, hex_size, max_turn));
    }
  }
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<Vec3> mid;
      for (int t = 0; t <= kSamples; ++t) {
        const Vec3 p = axis == 0 ? coons_sample(c, samples, int(f), t, kSamples / 2)
                                 : coons_sample(c, samples, int(f), kSamples / 2, t);
        mid.push_back(c.faces[f].on_boundary ? surface.onto_surface(p) : p);
      }
      const int cls = find(c.faces[f].edges[size_t(axis)]);
      longest[size_t(cls)] = std::max(longest[size_t(cls)], length(mid));
      if (c.faces[f].on_boundary)
        turning[size_t(cls)] = std::max(turning[size_t(cls)], curvature_intervals(mid, hex_size, max_turn));
    }
  std::vector<int> n(c.edges.size());
  for (size_t e = 0; e < c.edges.size(); ++e) {
    const int cls = find(int(e));
    n[e] = std::max(turning[size_t(cls)], clamped_count(std::round(longest[size_t(cls)] / hex_size), 0));
  }
  return n;
}

// The hex nodes of the complex: one per vertex, n - 1 inside each edge (from its v[0]), a grid
// inside each face, a grid inside each block.
class CellNodes {
 public:
  CellNodes(const GraphCellComplex &c, std::vector<int> n) : c_(c), n_(std::move(n)) {
    Index next = Index(c.vertices.size());
    for (size_t e = 0; e < c.edges.size(); ++e) {
      edge_first_.push_back(next);
      next += Index(n_[e] - 1);
    }
    for (const CellFace &f : c.faces) {
      face_first_.push_back(next);
      next += Index((face_n(f, 0) - 1) * (face_n(f, 1) - 1));
    }
    num_ = next;
  }
  int edge_n(int e) const { return n_[size_t(e)]; }
  int face_n(const CellFace &f, int axis) const { return n_[size_t(f.edges[size_t(axis)])]; }
  Index num_nodes() const { return num_; }
  Index add_nodes(Index count) {
    num_ += count;
    return num_ - count;
  }
  // Node k of edge e counted from its end vertex s.
  Index edge_node(int e, int k, int s) const {
    const CellEdge &ce = c_.edges[size_t(e)];
    const int n = n_[size_t(e)];
    const int from_v0 = ce.v[0] == s ? k : n - k;
    if (from_v0 == 0) return Index(ce.v[0]);
    if (from_v0 == n) return Index(ce.v[1]);
    return edge_first_[size_t(e)] + Index(from_v0 - 1);
  }
  // Node (i, j) of face f: i along its edge 0 (verts[0] -> verts[1]), j along its edge 1.
  Index face_node(int f, int i, int j) const {
    const CellFace &cf = c_.faces[size_t(f)];
    const int n0 = face_n(cf, 0), n1 = face_n(cf, 1);
    if (j == 0) return edge_node(cf.edges[0], i, cf.verts[0]);
    if (i == n0) return edge_node(cf.edges[1], j, cf.verts[1]);
    if (j == n1) return edge_node(cf.edges[2], n0 - i, cf.verts[2]);
    if (i == 0) return edge_node(cf.edges[3], n1 - j, cf.verts[3]);
    return face_first_[size_t(f)] + Index((i - 1) + (n0 - 1) * (j - 1));
  }

 private:
  const GraphCellComplex &c_;
  std::vector<int> n_;
  std::vector<Index> edge_first_, face_first_;
  Index num_ = 0;
};

// A block's structured grid: its intervals along the three axes of its corner order, and the
// node at (i, j, k) (boundary nodes through its faces, inner ones from `first`).
struct BlockGrid3 {
  std::array<int, 3> n{};
  Index first = 0;
  std::array<int, 6> face_of_side{};              // side 2a + b: the face where axis a is at b * n[a]
  std::array<std::array<int, 3>, 8> corner_at{};  // corner k's grid position

  template <class Nodes, class Complex>
  Index node(const Nodes &nodes, const Complex &c, const Cell &cell, int i, int j, int k) const {
    const std::array<int, 3> p{{i, j, k}};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 2; ++b) {
        if (p[size_t(a)] != b * n[size_t(a)]) continue;
        const int f = face_of_side[size_t(2 * a + b)];
        const CellFace &cf = c.faces[size_t(f)];
        // Face corners 0, 1, 3 in the block's grid: (i, j) of the face along 0->1 and 0->3.
        auto grid_of = [&](int v) {
          for (int q = 0; q < 8; ++q)
            if (cell.corners[size_t(q)] == v) return corner_at[size_t(q)];
          return corner_at[0];
        };
        const auto g0 = grid_of(cf.verts[0]), g1 = grid_of(cf.verts[1]), g3 = grid_of(cf.verts[3]);
        int s = 0, t = 0;
        for (int d = 0; d < 3; ++d) {
          s += (p[size_t(d)] - g0[size_t(d)]) * (g1[size_t(d)] - g0[size_t(d)]);
          t += (p[size_t(d)] - g0[size_t(d)]) * (g3[size_t(d)] - g0[size_t(d)]);
        }
        return nodes.face_node(f, s / nodes.face_n(cf, 0), t / nodes.face_n(cf, 1));
      }
    return first + Index((i - 1) + (n[0] - 1) * ((j - 1) + (n[1] - 1) * (k - 1)));
  }
};

// The edge of the cell between corners a and b (-1 if none).
int cell_edge(const GraphCellComplex &c, const Cell &cell, int a, int b) {
  for (int f : cell.faces)
    for (int e : c.faces[size_t(f)].edges) {
      const auto &v = c.edges[size_t(e)].v;
      if ((v[0] == a && v[1] == b) || (v[0] == b && v[1] == a)) return e;
    }
  return -1;
}

double corner_orientation(const std::vector<Vec3> &x, const std::array<Index, 8> &h) {
  double s = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 &o = x[size_t(h[size_t(k)])];
    s += (x[size_t(h[size_t(kHexNeighbour[k][0])])] - o)
             .cross(x[size_t(h[size_t(kHexNeighbour[k][1])])] - o)
             .dot(x[size_t(h[size_t(kHexNeighbour[k][2])])] - o);
  }
  return s;
}

// Volume of a hex with its faces split at their centres (24 triangles about the centroid).
double hex_volume(const std::vector<Vec3> &x, const std::array<Index, 8> &h) {
  Vec3 o = Vec3::Zero();
  for (Index v : h) o += x[size_t(v)] / 8.0;
  double vol = 0;
  for (const auto &f : kHexFaces) {
    Vec3 m = Vec3::Zero();
    for (int k = 0; k < 4; ++k) m += x[size_t(h[size_t(f[k])])] / 4.0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 a = x[size_t(h[size_t(f[k])])] - o, b = x[size_t(h[size_t(f[(k + 1) % 4])])] - o;
      vol += (m - o).dot(a.cross(b)) / 6.0;  // faces counter-clockwise seen from outside
    }
  }
  return vol;
}

// Boundary face grids: Laplacian passes on the surface, the face's edges fixed (Gauss-Seidel,
// in place). A Coons patch repeats a corner's angle across its first quad; where the field
// puts a block corner's separatrices far from 120 degrees apart (from 66 to 159 on the
// sphere) the quad at the wide corner is a flat parallelogram whose diagonal node nearly meets
// the corner, and the hex below it inverts. (Relaxing the boundary edges too, off the traced
// lines, was tried: with the block corners fixed where the field put them it made the corner
// angles worse, 174 degrees on the sphere at h = 0.1.)
void relax_boundary_faces(const GraphCellComplex &c, const CellNodes &nodes, const SideProjector &surface,
                          std::vector<Vec3> &x) {
  for (size_t f = 0; f < c.faces.size(); ++f) {
    const CellFace &cf = c.faces[f];
    if (!cf.on_boundary) continue;
    const int n0 = nodes.face_n(cf, 0), n1 = nodes.face_n(cf, 1);
    auto at = [&](int i, int j) -> Vec3 & { return x[size_t(nodes.face_node(int(f), i, j))]; };
    const int passes = std::clamp(2 * std::max(n0, n1), 20, 100);
    for (int pass = 0; pass < passes; ++pass)
      for (int j = 1; j < n1; ++j)
        for (int i = 1; i < n0; ++i)
          at(i, j) = surface.onto_surface((at(i - 1, j) + at(i + 1, j) + at(i, j - 1) + at(i, j + 1)) / 4.0);
  }
}

// What the steps of mesh_graph_cells share: the complex, its node numbering, the boundary, the
// result being filled (nodes, classes, hexes) and which nodes are face grid nodes.
struct CellMesher {
  const TetMesh &mesh;
  const GraphCellComplex &c;
  CellNodes &nodes;
  const SideProjector &surface;
  BlockMeshResult &out;
  std::vector<char> on_face;  // face grid nodes (not on an edge)
};

// The complex's vertices, those on the boundary pulled onto it.
void place_vertices(CellMesher &m) {
  std::vector<Vec3> &x = m.out.nodes;
  std::vector<HexNodeClass> &cls = m.out.node_class;
  x.assign(size_t(m.nodes.num_nodes()), Vec3::Zero());
  cls.assign(size_t(m.nodes.num_nodes()), HexNodeClass::BlockFace);
  for (size_t v = 0; v < m.c.vertices.size(); ++v) {
    x[v] = m.c.vertices[v];
    if (m.c.vertex_is_corner[v]) {
      cls[v] = HexNodeClass::Corner;
    } else if (m.c.vertex_on_curve[v]) {
      cls[v] = HexNodeClass::Curve;
      x[v] = m.surface.onto_curve(x[v]);
    } else if (m.c.vertex_on_boundary[v]) {
      cls[v] = HexNodeClass::Surface;
      x[v] = m.surface.onto_surface(x[v]);
    }
  }
}

// Edge e's inner nodes by arc length along polyline, on the curve or surface it lies on.
void place_edge(CellMesher &m, size_t e, const std::vector<Vec3> &polyline) {
  const CellEdge &ce = m.c.edges[e];
  const int n = m.nodes.edge_n(int(e));
  const std::vector<Vec3> p = by_arc_length(polyline, n);
  for (int k = 1; k < n; ++k) {
    const size_t id = size_t(m.nodes.edge_node(int(e), k, ce.v[0]));
    m.out.nodes[id] = ce.on_curve      ? m.surface.onto_curve(p[size_t(k)])
                      : ce.on_boundary ? m.surface.onto_surface(p[size_t(k)])
                                       : p[size_t(k)];
    m.out.node_class[id] =
        ce.on_curve ? HexNodeClass::Curve : ce.on_boundary ? HexNodeClass::Surface : HexNodeClass::BlockFace;
  }
}

// The room at corner k of face cf: its angle's distance to 0 or 180 degrees.
double corner_room(const CellMesher &m, const CellFace &cf, int k) {
  const std::vector<Vec3> &x = m.out.nodes;
  const int v = cf.verts[size_t(k)];
  const Vec3 a = x[size_t(m.nodes.edge_node(cf.edges[size_t(k)], 1, v))] - x[size_t(v)];
  const Vec3 b = x[size_t(m.nodes.edge_node(cf.edges[size_t((k + 3) % 4)], 1, v))] - x[size_t(v)];
  const double degrees = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
  return std::min(degrees, 180.0 - degrees);
}

// The chord of edge e between its end nodes (pulled onto the boundary for a boundary edge).
std::vector<Vec3> edge_chord(const CellMesher &m, int e) {
  const CellEdge &ce = m.c.edges[size_t(e)];
  std::vector<Vec3> p;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = double(k) / kSamples;
    const Vec3 q = (1 - t) * m.out.nodes[size_t(ce.v[0])] + t * m.out.nodes[size_t(ce.v[1])];
    p.push_back(ce.on_boundary && k > 0 && k < kSamples ? m.surface.onto_surface(q) : q);
  }
  return p;
}

// Two edges of a face leaving its corner nearly together, or nearly opposite, make a face
// with no room at the corner (or at the grid node across it): the hex there inverts whatever
// the grid does. Seen on the sphere: at h = 0.05 a separatrix traced from the far point
// reaches the corner along another one (the corner's own trace went astray, the diagonal
// line dropped above); at 0.045 two traces leave a point 169 degrees apart. The topology is
// right, the traces are not: one or both of the corner's edges are replaced by their chords
// (pulled onto the boundary for boundary edges), whichever leaves the most room at the
// corners along them; a curve piece is never moved. Repaired below 30 degrees of room when a
// chord gives more (a 154-degree corner on the sphere at h = 0.05 inverts its hex). What stays
// narrow is judged by the hexes: inverted ones refuse the mesh (Status::Blocks). Returns the
// number of edges replaced (traced lines the mesh does not follow).
int repair_narrow_corners(CellMesher &m) {
  const GraphCellComplex &c = m.c;
  std::vector<std::vector<int>> faces_of_edge(c.edges.size());
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int e : c.faces[f].edges) faces_of_edge[size_t(e)].push_back(int(f));
  auto narrowest_at = [&](int e) {  // the least room at the corners of the faces along edge e at its ends
    double worst = 180;
    for (int f : faces_of_edge[size_t(e)])
      for (int k = 0; k < 4; ++k)
        if (c.faces[size_t(f)].verts[size_t(k)] == c.edges[size_t(e)].v[0] ||
            c.faces[size_t(f)].verts[size_t(k)] == c.edges[size_t(e)].v[1])
          worst = std::min(worst, corner_room(m, c.faces[size_t(f)], k));
    return worst;
  };
  const double kRepair = 30.0;
  std::vector<char> replaced(c.edges.size(), 0);
  for (const CellFace &cf : c.faces)
    for (int k = 0; k < 4; ++k) {
      const double room = corner_room(m, cf, k);
      if (room >= kRepair) continue;
      const int ea = cf.edges[size_t(k)], eb = cf.edges[size_t((k + 3) % 4)];
      std::vector<std::vector<int>> options;
      if (!c.edges[size_t(ea)].on_curve) options.push_back({ea});
      if (!c.edges[size_t(eb)].on_curve) options.push_back({eb});
      if (options.size() == 2) options.push_back({ea, eb});
      size_t best = options.size();
      double best_room = room;
      for (size_t o = 0; o < options.size(); ++o) {
        for (int e : options[o]) place_edge(m, size_t(e), edge_chord(m, e));
        double r = 180;
        for (int e : options[o]) r = std::min(r, narrowest_at(e));
        if (r > best_room) best = o, best_room = r;
        for (int e : options[o]) place_edge(m, size_t(e), c.edges[size_t(e)].polyline);
      }
      if (best < options.size())
        for (int e : options[best]) {
          place_edge(m, size_t(e), edge_chord(m, e));
          replaced[size_t(e)] = 1;
        }
    }
  return int(std::count(replaced.begin(), replaced.end(), 1));
}

// Face f's inner grid nodes: the Coons patch of its 4 edges (pulled onto the boundary for a
// boundary face).
void coons_face(CellMesher &m, size_t f) {
  const CellFace &cf = m.c.faces[f];
  std::vector<Vec3> &x = m.out.nodes;
  const int n0 = m.nodes.face_n(cf, 0), n1 = m.nodes.face_n(cf, 1);
  auto at = [&](int i, int j) { return x[size_t(m.nodes.face_node(int(f), i, j))]; };
  for (int j = 1; j < n1; ++j)
    for (int i = 1; i < n0; ++i) {
      const double u = double(i) / n0, v = double(j) / n1;
      const Vec3 p = coons_patch(u, v, at(i, 0), at(i, n1), at(0, j), at(n0, j), at(0, 0), at(n0, 0), at(n0, n1), at(0, n1));
      const size_t id = size_t(m.nodes.face_node(int(f), i, j));
      x[id] = cf.on_boundary ? m.surface.onto_surface(p) : p;
      m.on_face[id] = 1;
      m.out.node_class[id] = cf.on_boundary ? HexNodeClass::Surface : HexNodeClass::BlockFace;
    }
}

// Each boundary 4-cycle must bound a disc of the boundary, and together they must cover it
// once: a 4-cycle around no disc of its own (a belt of the surface) doubles or misses area.
void check_boundary_cover(const CellMesher &m) {
  const std::vector<Vec3> &x = m.out.nodes;
  double quad_area = 0, boundary_area = 0;
  for (size_t f = 0; f < m.c.faces.size(); ++f) {
    const CellFace &cf = m.c.faces[f];
    if (!cf.on_boundary) continue;
    auto at = [&](int i, int j) { return x[size_t(m.nodes.face_node(int(f), i, j))]; };
    for (int j = 0; j < m.nodes.face_n(cf, 1); ++j)
      for (int i = 0; i < m.nodes.face_n(cf, 0); ++i)
        quad_area += 0.5 * ((at(i + 1, j) - at(i, j)).cross(at(i + 1, j + 1) - at(i, j)).norm() +
                            (at(i + 1, j + 1) - at(i, j)).cross(at(i, j + 1) - at(i, j)).norm());
  }
  for (const auto &t : m.mesh.boundary_tris)
    boundary_area += 0.5 * (m.mesh.points[size_t(t[1])] - m.mesh.points[size_t(t[0])])
                               .cross(m.mesh.points[size_t(t[2])] - m.mesh.points[size_t(t[0])])
                               .norm();
  if (!(std::abs(quad_area - boundary_area) < 0.05 * boundary_area))
    not_implemented("the " +
                    std::to_string(std::count_if(m.c.faces.begin(), m.c.faces.end(),
                                                 [](const CellFace &f) { return f.on_boundary; })) +
                    " boundary 4-cycles cover " + std::to_string(quad_area) + " of the boundary's area " +
                    std::to_string(boundary_area));
}

// The block grid of cell: its interval counts along its corner's 3 edges, its corners in the
// grid, the face on each side. False when the cell is no cube.
bool cell_grid(const CellMesher &m, const Cell &cell, BlockGrid3 &g) {
  const GraphCellComplex &c = m.c;
  for (int a = 0; a < 3; ++a) {
    const int e = cell_edge(c, cell, cell.corners[0], cell.corners[a == 0 ? 1 : a == 1 ? 3 : 4]);
    if (e < 0) return false;
    g.n[size_t(a)] = m.nodes.edge_n(e);
  }
  for (int q = 0; q < 8; ++q)
    for (int a = 0; a < 3; ++a) g.corner_at[size_t(q)][size_t(a)] = kHexCorner[q][a] * g.n[size_t(a)];
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) {
      std::array<int, 4> want{}, have{};
      int k = 0;
      for (int q = 0; q < 8; ++q)
        if (kHexCorner[q][a] == s) want[size_t(k++)] = cell.corners[size_t(q)];
      std::sort(want.begin(), want.end());
      g.face_of_side[size_t(2 * a + s)] = -1;
      for (int f : cell.faces) {
        have = c.faces[size_t(f)].verts;
        std::sort(have.begin(), have.end());
        if (have == want) g.face_of_side[size_t(2 * a + s)] = f;
      }
      if (g.face_of_side[size_t(2 * a + s)] < 0) return false;
    }
  return true;
}

// The inner nodes of a block: the Coons volume of its 6 faces (transfinite interpolation);
// where it folds a hex, Winslow's grid with the same faces (winslow_block.h) replaces it if its
// worst hex is better.
template <class Id>
void fill_block(std::vector<Vec3> &x, int ni, int nj, int nk, const Id &id) {
  auto X = [&](int i, int j, int k) { return x[size_t(id(i, j, k))]; };
  for (int k = 1; k < nk; ++k)
    for (int j = 1; j < nj; ++j)
      for (int i = 1; i < ni; ++i) {
        const double u = double(i) / ni, v = double(j) / nj, w = double(k) / nk;
        const Vec3 faces = (1 - u) * X(0, j, k) + u * X(ni, j, k) + (1 - v) * X(i, 0, k) + v * X(i, nj, k) +
                           (1 - w) * X(i, j, 0) + w * X(i, j, nk);
        const Vec3 edges = (1 - v) * (1 - w) * X(i, 0, 0) + (1 - v) * w * X(i, 0, nk) + v * (1 - w) * X(i, nj, 0) +
                           v * w * X(i, nj, nk) + (1 - u) * (1 - w) * X(0, j, 0) + u * (1 - w) * X(ni, j, 0) +
                           (1 - u) * w * X(0, j, nk) + u * w * X(ni, j, nk) + (1 - u) * (1 - v) * X(0, 0, k) +
                           u * (1 - v) * X(ni, 0, k) + (1 - u) * v * X(0, nj, k) + u * v * X(ni, nj, k);
        Vec3 corners = Vec3::Zero();
        for (int q = 0; q < 8; ++q) {
          const int *bit = kHexCorner[q];
          corners += (bit[0] ? u : 1 - u) * (bit[1] ? v : 1 - v) * (bit[2] ? w : 1 - w) *
                     X(bit[0] * ni, bit[1] * nj, bit[2] * nk);
        }
        x[size_t(id(i, j, k))] = faces - edges + corners;
      }
  Grid3 block;
  block.n = {{ni, nj, nk}};
  block.x.resize(size_t((ni + 1) * (nj + 1) * (nk + 1)));
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) block.at(i, j, k) = X(i, j, k);
  if (winslow_where_folded(block))
    for (int k = 1; k < nk; ++k)
      for (int j = 1; j < nj; ++j)
        for (int i = 1; i < ni; ++i) x[size_t(id(i, j, k))] = block.at(i, j, k);
}

// Cell b as block b: its grid, inner nodes, parameters and hexes.
void mesh_cell(CellMesher &m, size_t b) {
  const GraphCellComplex &c = m.c;
  BlockMeshResult &out = m.out;
  std::vector<Vec3> &x = out.nodes;
  Cell cell = c.cells[b];
  BlockGrid3 g;
  if (!cell_grid(m, cell, g)) fail(Status::Internal, "mesh_blocks: a graph cell is no cube");
  std::array<Index, 8> corner_nodes;
  for (int q = 0; q < 8; ++q) corner_nodes[size_t(q)] = Index(cell.corners[size_t(q)]);
  // The corner order is a cube's up to a mirror image: mirrored, its hexes would be inverted.
  if (corner_orientation(x, corner_nodes) < 0) {
    std::swap(cell.corners[1], cell.corners[3]);
    std::swap(cell.corners[5], cell.corners[7]);
    if (!cell_grid(m, cell, g)) fail(Status::Internal, "mesh_blocks: a graph cell is no cube");
  }
  const int ni = g.n[0], nj = g.n[1], nk = g.n[2];
  const int64_t inner = int64_t(checked_size({ni - 1, nj - 1, nk - 1}, 1, "a block's inner nodes", kSmallHexSize));
  checked_size({int64_t(m.nodes.num_nodes()) + inner}, 2 * sizeof(Vec3) + 9 * sizeof(Index) + 1, "the hex mesh's nodes",
               kSmallHexSize);
  g.first = m.nodes.add_nodes(Index(inner));
  x.resize(size_t(m.nodes.num_nodes()), Vec3::Zero());
  out.node_class.resize(x.size(), HexNodeClass::BlockInterior);
  out.node_param.resize(x.size(), Vec3::Zero());
  auto id = [&](int i, int j, int k) { return g.node(m.nodes, c, cell, i, j, k); };
  fill_block(x, ni, nj, nk, id);
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        Vec3 &param = out.node_param[size_t(id(i, j, k))];
        if (param.isZero()) param = Vec3(double(i) / ni, double(j) / nj, double(k) / nk);
      }
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        out.hexes.push_back({{id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                              id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)}});
        out.hex_block.push_back(int32_t(b));
      }
  std::array<Index, 8> bc;
  for (int q = 0; q < 8; ++q) bc[size_t(q)] = Index(cell.corners[size_t(q)]);
  out.block_corners.push_back(bc);
}

// The cells must fill the domain: a cell the graph missed, or one counted twice, shows here.
// The faceting of curved boundaries by the quads is added back (faceting_gap.h): without the
// curvature bound (intervals_per_turn 0) and with a coarse hex size it exceeds any fixed
// share (6.7% on the sphere at hex size R / 2.5). The bound leaves room for what that estimate
// misses (2.5% on the sphere at h = R / 5 without it, falling as h^2).
void check_cells_fill(const CellMesher &m) {
  const TetMesh &mesh = m.mesh;
  double tet_volume = 0, hex_vol = 0;
  for (const auto &t : mesh.tets) {
    const Vec3 &o = mesh.points[size_t(t[0])];
    tet_volume +=
        (mesh.points[size_t(t[1])] - o).cross(mesh.points[size_t(t[2])] - o).dot(mesh.points[size_t(t[3])] - o) / 6.0;
  }
  for (const auto &h : m.out.hexes) hex_vol += hex_volume(m.out.nodes, h);
  hex_vol += faceting_gap_volume(m.out.nodes, m.out.node_class, m.out.hexes, m.surface);
  if (!(std::abs(hex_vol - tet_volume) < 0.05 * tet_volume))
    not_implemented("the " + std::to_string(m.out.num_blocks) + " cells hold " + std::to_string(hex_vol) +
                    " of the domain's volume " + std::to_string(tet_volume));
}

}  // namespace

BlockMeshResult mesh_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, const Params &params,
                                 double hex_size, const Progress &progress) {
  if (mesh.num_components != 1)
    not_implemented("the mesh has " + std::to_string(mesh.num_components) + " connected components");
  BlockMeshResult out;
  out.hex_size = hex_size;
  progress.report(0.0, "cell complex of the singularity graph");
  GraphCellComplex c;
  const std::string why = build_graph_cells(mesh, graph, 0.5 * out.hex_size, c);
  if (!why.empty()) not_implemented(why);

  progress.report(0.3, "block edges and faces");
  std::vector<Index> all_tris(mesh.boundary_tris.size());
  std::iota(all_tris.begin(), all_tris.end(), 0);
  const SideProjector surface(mesh, all_tris);
  CellNodes nodes(c, interval_counts(c, surface, out.hex_size, max_turn_per_interval(params)));
  CellMesher m{mesh, c, nodes, surface, out, {}};
  place_vertices(m);
  for (size_t e = 0; e < c.edges.size(); ++e) place_edge(m, e, c.edges[e].polyline);
  out.num_ignored_lines += repair_narrow_corners(m);
  m.on_face.assign(out.nodes.size(), 0);
  for (size_t f = 0; f < c.faces.size(); ++f)
    if (c.faces[f].on_boundary) coons_face(m, f);
  relax_boundary_faces(c, nodes, surface, out.nodes);
  check_boundary_cover(m);
  // The inner faces from the boundary edges.
  for (size_t f = 0; f < c.faces.size(); ++f)
    if (!c.faces[f].on_boundary) coons_face(m, f);

  progress.report(0.5, "blocks");
  out.node_param.assign(out.nodes.size(), Vec3::Zero());
  for (size_t b = 0; b < c.cells.size(); ++b) mesh_cell(m, b);
  out.num_blocks = int(c.cells.size());
  out.num_ignored_lines += c.num_ignored_lines;
  for (const CellFace &f : c.faces) ++(f.on_boundary ? out.num_boundary_block_faces : out.num_inner_block_faces);
  check_cells_fill(m);

  progress.report(0.8, "hex smoothing");
  // The face grids of the boundary may be poor where the field puts a block corner's
  // separatrices far from 120 degrees apart (a flat corner quad whose diagonal node nearly
  // meets the corner): their inner nodes slide on the boundary too.
  m.on_face.resize(out.nodes.size(), 0);
  smooth_and_measure(out, 20, "hex mesh of the graph's cells", [&](size_t v, Vec3 &p) {
    if (!m.on_face[v]) return false;
    p = m.surface.onto_surface(p);
    return true;
  });
  progress.report(1.0, "hex mesh");
  return out;
}

}  // namespace hb
