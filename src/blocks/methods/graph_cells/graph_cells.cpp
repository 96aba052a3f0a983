#include "blocks/methods/graph_cells/graph_cells.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <set>

#include "blocks/hexing/sweep_projector.h"
#include "core/disjoint_sets.h"
#include "mesh/spatial_grid.h"

namespace hb {

std::string format_point(const Vec3 &p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return buf;
}

namespace {

std::string at(const Vec3 &p) { return format_point(p); }

// The graph's points merged within merge_distance (a line's end and the point it reaches are
// traced separately and meet only approximately); vertex_of[p] is point p's vertex.
void merge_points(const SingularityGraph &graph, double merge_distance, GraphCellComplex &out,
                  std::vector<int> &vertex_of) {
  const size_t n = graph.points.size();
  DisjointSets<> merged(n);
  // Two ends of one line are two points however close (a short radial line of the sphere,
  // from an inner point just below the surface): only points no line joins merge.
  std::set<std::pair<size_t, size_t>> joined;
  for (const GraphLine &l : graph.lines)
    if (l.end[0] >= 0 && l.end[1] >= 0)
      joined.insert({size_t(std::min(l.end[0], l.end[1])), size_t(std::max(l.end[0], l.end[1]))});
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if ((graph.points[i].position - graph.points[j].position).norm() < merge_distance && !joined.count({i, j}))
        merged.unite(int(i), int(j));
  std::map<int, int> root_vertex;
  vertex_of.assign(n, -1);
  std::vector<int> members;
  for (size_t i = 0; i < n; ++i) {
    const int r = merged.find(int(i));
    auto it = root_vertex.find(r);
    if (it == root_vertex.end()) {
      it = root_vertex.emplace(r, int(out.vertices.size())).first;
      out.vertices.push_back(Vec3::Zero());
      out.vertex_on_boundary.push_back(0);
      out.vertex_is_corner.push_back(0);
      out.vertex_on_curve.push_back(0);
      members.push_back(0);
    }
    const int v = it->second;
    vertex_of[i] = v;
    const GraphPoint &p = graph.points[i];
    // A CAD corner is where the vertex is; otherwise the mean of the merged points.
    if (out.vertex_is_corner[size_t(v)]) continue;
    if (p.kind == PointKind::Corner) {
      out.vertices[size_t(v)] = p.position;
      out.vertex_is_corner[size_t(v)] = 1;
      members[size_t(v)] = 1;
    } else {
      out.vertices[size_t(v)] = (out.vertices[size_t(v)] * members[size_t(v)] + p.position) / (members[size_t(v)] + 1);
      ++members[size_t(v)];
    }
    if (p.kind != PointKind::Inner) out.vertex_on_boundary[size_t(v)] = 1;
    if (p.kind == PointKind::Curve || p.kind == PointKind::Corner) out.vertex_on_curve[size_t(v)] = 1;
  }
}

int nearest_vertex(const GraphCellComplex &c, const Vec3 &p, double within) {
  int best = -1;
  double d = within;
  for (size_t v = 0; v < c.vertices.size(); ++v)
    if ((c.vertices[v] - p).norm() < d) {
      d = (c.vertices[v] - p).norm();
      best = int(v);
    }
  return best;
}

// An edge along `poly` from vertex a to vertex b. A traced line stops only within a distance
// of the point it reaches, and may pass it and turn back: its points within `trim` of either
// end vertex are dropped, and the vertices joined to the rest by straight segments.
void add_edge(GraphCellComplex &c, const std::vector<Vec3> &poly, int a, int b, double trim, bool on_boundary,
              bool on_curve) {
  const Vec3 &pa = c.vertices[size_t(a)], &pb = c.vertices[size_t(b)];
  size_t first = 0, last = poly.size();
  for (size_t i = 0; i < poly.size(); ++i)
    if ((poly[i] - pa).norm() < trim) first = i + 1;
  for (size_t i = poly.size(); i-- > first;)
    if ((poly[i] - pb).norm() < trim) last = i;
  std::vector<Vec3> kept{pa};
  for (size_t i = first; i < last; ++i) kept.push_back(poly[i]);
  kept.push_back(pb);
  c.edges.push_back({std::move(kept), {{a, b}}, on_boundary, on_curve});
}

// Where a boundary line crosses a feature curve. The tracer carries separatrices across
// curves (into the next surface, to the point there), but a block corner sits at the crossing:
// the line is cut there. A point's surface is its nearest surface node's; near the curve that
// flickers, so each point takes the surface most of the points within half a merge distance
// of arc hold, and a crossing is where that changes.
class CurveCrossings {
 public:
  explicit CurveCrossings(const TetMesh &mesh) : mesh_(mesh) {
    std::vector<Index> tris(mesh.boundary_tris.size());
    std::iota(tris.begin(), tris.end(), 0);
    projector_ = std::make_unique<SideProjector>(mesh, tris);
    std::vector<Vec3> pts;
    for (Index v = 0; v < mesh.num_nodes(); ++v)
      if (mesh.node_kind[size_t(v)] == NodeKind::Surface) {
        nodes_.push_back(v);
        pts.push_back(mesh.points[size_t(v)]);
      }
    grid_.build(pts, mesh.mean_edge_length);
  }
  // The points where poly crosses a curve, in order; "" or what is wrong.
  std::string find(const std::vector<Vec3> &poly, double merge, std::vector<Vec3> &out) const {
    out.clear();
    const size_t n = poly.size();
    std::vector<double> arc(n, 0.0);
    for (size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (poly[i] - poly[i - 1]).norm();
    std::vector<Index> raw(n);
    for (size_t i = 0; i < n; ++i) {
      const Index near = nodes_.empty() ? -1 : grid_.nearest(poly[i]);
      if (near < 0) return "no surface node near the boundary line at " + at(poly[i]);  // all on curves
      raw[i] = mesh_.node_surface[size_t(nodes_[size_t(near)])];
    }
    std::vector<Index> surf(n);
    for (size_t i = 0; i < n; ++i) {
      std::map<Index, int> votes;
      for (size_t j = 0; j < n; ++j)
        if (std::abs(arc[j] - arc[i]) <= 0.5 * merge) ++votes[raw[j]];
      surf[i] = std::max_element(votes.begin(), votes.end(), [](const auto &a, const auto &b) {
                  return a.second < b.second;
                })->first;
    }
    for (size_t i = 0; i + 1 < n; ++i) {
      if (surf[i] == surf[i + 1]) continue;
      const Vec3 mid = 0.5 * (poly[i] + poly[i + 1]);
      const Vec3 q = projector_->onto_curve(mid);
      if ((q - mid).norm() > merge)
        return "a boundary line goes from surface " + std::to_string(surf[i]) + " to " + std::to_string(surf[i + 1]) +
               " at " + at(mid) + ", away from a feature curve";
      out.push_back(q);
    }
    return "";
  }

 private:
  const TetMesh &mesh_;
  std::unique_ptr<SideProjector> projector_;
  std::vector<Index> nodes_;
  SpatialGrid grid_;
};

// The singular lines as edges. Returns what is wrong, "" when nothing is.
std::string add_line_edges(const SingularityGraph &graph, const std::vector<int> &vertex_of, double merge_distance,
                           const CurveCrossings *crossings, GraphCellComplex &c) {
  for (size_t i = 0; i < graph.lines.size(); ++i) {
    const GraphLine &l = graph.lines[i];
    if (l.kind == LineKind::Feature) continue;  // the curves are taken from the mesh
    const char *what = l.kind == LineKind::Inner ? "inner" : "boundary";
    if (l.closed || l.polyline.size() < 2)
      return std::string(what) + " singular line " + std::to_string(i) + " is closed (no block corner on it)";
    int v[2];
    for (int e = 0; e < 2; ++e) {
      const Vec3 &p = e ? l.polyline.back() : l.polyline.front();
      v[e] = l.end[e] >= 0 ? vertex_of[size_t(l.end[e])] : nearest_vertex(c, p, merge_distance);
      if (v[e] < 0)
        return std::string(what) + " singular line " + std::to_string(i) + " ends at " + at(p) + " at no point";
    }
    if (v[0] == v[1])
      return std::string(what) + " singular line " + std::to_string(i) + " starts and ends at the point at " +
             at(c.vertices[size_t(v[0])]) + " (closed, or its ends closer than " + std::to_string(merge_distance) +
             ": no room for a hex across it)";
    std::vector<Vec3> cuts;
    if (l.kind == LineKind::Boundary && crossings) {
      const std::string why = crossings->find(l.polyline, merge_distance, cuts);
      if (!why.empty()) return why;
    }
    // Pieces between the cuts, each cut a new vertex on a curve (or one it is near).
    int from = v[0];
    size_t start = 0;
    for (const Vec3 &q : cuts) {
      int w = nearest_vertex(c, q, merge_distance);
      if (w < 0) {
        w = int(c.vertices.size());
        c.vertices.push_back(q);
        c.vertex_on_boundary.push_back(1);
        c.vertex_is_corner.push_back(0);
        c.vertex_on_curve.push_back(0);
      }
      c.vertex_on_curve[size_t(w)] = 1;
      size_t k = start;
      double best = 1e300;
      for (size_t j = start; j < l.polyline.size(); ++j)
        if ((l.polyline[j] - q).norm() < best) best = (l.polyline[j] - q).norm(), k = j;
      if (w == from || w == v[1]) continue;  // a crossing at an end: that end is the corner
      add_edge(c, std::vector<Vec3>(l.polyline.begin() + long(start), l.polyline.begin() + long(k) + 1), from, w,
               merge_distance, true, false);
      from = w;
      start = k;
    }
    if (from == v[1])
      return "boundary line " + std::to_string(i) + " comes back to the point at " + at(c.vertices[size_t(from)]);
    add_edge(c, std::vector<Vec3>(l.polyline.begin() + long(start), l.polyline.end()), from, v[1], merge_distance,
             l.kind != LineKind::Inner, false);
  }
  return "";
}

// The feature curves, cut into pieces at the vertices on them (CAD corners, ends of boundary
// lines on a curve): each piece is an edge.
std::string add_curve_edges(const TetMesh &mesh, double merge_distance, GraphCellComplex &c) {
  if (mesh.num_curves == 0) return "";
  // Curve nodes that are vertices: the nearest curve node of each vertex on a curve.
  std::map<Index, int> node_vertex;
  std::vector<Index> curve_nodes;
  for (Index v = 0; v < mesh.num_nodes(); ++v)
    if (mesh.node_kind[size_t(v)] == NodeKind::Curve || mesh.node_kind[size_t(v)] == NodeKind::Corner)
      curve_nodes.push_back(v);
  for (size_t w = 0; w < c.vertices.size(); ++w) {
    if (!c.vertex_on_curve[w]) continue;
    // A vertex on a curve edge is within half a mesh edge of a curve node.
    Index best = -1;
    double d = merge_distance + mesh.mean_edge_length;
    for (Index v : curve_nodes)
      if ((mesh.points[size_t(v)] - c.vertices[w]).norm() < d) {
        d = (mesh.points[size_t(v)] - c.vertices[w]).norm();
        best = v;
      }
    if (best >= 0) node_vertex[best] = int(w);
  }
  for (Index v : curve_nodes)
    if (mesh.node_kind[size_t(v)] == NodeKind::Corner && !node_vertex.count(v))
      return "CAD corner at " + at(mesh.points[size_t(v)]) + " is no graph point";
  // Walk every curve edge once, from vertex to vertex.
  std::vector<char> used(mesh.edges.size(), 0);
  auto next_edge = [&](Index node, Index from) {
    for (Index k = mesh.node_edge_offsets[size_t(node)]; k < mesh.node_edge_offsets[size_t(node) + 1]; ++k) {
      const Index e = mesh.node_edges[size_t(k)];
      if (e != from && mesh.edge_curve[size_t(e)] >= 0 && !used[size_t(e)]) return e;
    }
    return Index(-1);
  };
  for (const auto &[start, vertex] : node_vertex) {
    for (Index e = next_edge(start, -1); e >= 0; e = next_edge(start, -1)) {
      std::vector<Vec3> poly{mesh.points[size_t(start)]};
      Index node = start;
      while (true) {
        used[size_t(e)] = 1;
        node = mesh.edges[size_t(e)][0] == node ? mesh.edges[size_t(e)][1] : mesh.edges[size_t(e)][0];
        poly.push_back(mesh.points[size_t(node)]);
        if (node_vertex.count(node)) break;
        e = next_edge(node, e);
        if (e < 0) return "feature curve at " + at(mesh.points[size_t(node)]) + " ends at no graph point";
      }
      const int end = node_vertex.at(node);
      if (end == vertex) return "feature curve through " + at(mesh.points[size_t(start)]) + " is closed at one point";
      add_edge(c, poly, vertex, end, merge_distance, true, true);
    }
  }
  for (size_t e = 0; e < mesh.edges.size(); ++e)
    if (mesh.edge_curve[e] >= 0 && !used[e])
      return "feature curve through " + at(mesh.points[size_t(mesh.edges[e][0])]) + " has no graph point";
  return "";
}

// Every 4-cycle of edges, once.
void find_faces(GraphCellComplex &c) {
  std::vector<std::vector<std::pair<int, int>>> around(c.vertices.size());  // (edge, other vertex)
  for (size_t e = 0; e < c.edges.size(); ++e) {
    around[size_t(c.edges[e].v[0])].push_back({int(e), c.edges[e].v[1]});
    around[size_t(c.edges[e].v[1])].push_back({int(e), c.edges[e].v[0]});
  }
  std::set<std::array<int, 4>> seen;
  for (size_t e0 = 0; e0 < c.edges.size(); ++e0) {
    const int a = c.edges[e0].v[0], b = c.edges[e0].v[1];
    for (const auto &[e1, cv] : around[size_t(b)]) {
      if (e1 == int(e0) || cv == a) continue;
      for (const auto &[e2, d] : around[size_t(cv)]) {
        if (e2 == e1 || d == a || d == b) continue;
        for (const auto &[e3, x] : around[size_t(d)]) {
          if (x != a || e3 == e2 || e3 == int(e0)) continue;
          std::array<int, 4> key{{int(e0), e1, e2, e3}};
          std::sort(key.begin(), key.end());
          if (!seen.insert(key).second) continue;
          CellFace f;
          f.verts = {{a, b, cv, d}};
          f.edges = {{int(e0), e1, e2, e3}};
          f.on_boundary = true;
          for (int k : f.edges) f.on_boundary = f.on_boundary && c.edges[size_t(k)].on_boundary;
          c.faces.push_back(f);
        }
      }
    }
  }
}

// Every edge bounds a face, but for boundary lines between opposite corners of a boundary face
// (left out, counted). Returns what is wrong, "" when nothing is.
std::string drop_diagonals(GraphCellComplex &c) {
  std::vector<int> faces_at(c.edges.size(), 0);
  for (const CellFace &f : c.faces)
    for (int e : f.edges) ++faces_at[size_t(e)];
  std::vector<int> renumber(c.edges.size(), -1);
  std::vector<CellEdge> kept;
  for (size_t e = 0; e < c.edges.size(); ++e) {
    const CellEdge &ce = c.edges[e];
    if (faces_at[e] == 0) {
      const bool diagonal =
          ce.on_boundary && !ce.on_curve && std::any_of(c.faces.begin(), c.faces.end(), [&](const CellFace &f) {
            return f.on_boundary && ((f.verts[0] == ce.v[0] && f.verts[2] == ce.v[1]) ||
                                     (f.verts[2] == ce.v[0] && f.verts[0] == ce.v[1]) ||
                                     (f.verts[1] == ce.v[0] && f.verts[3] == ce.v[1]) ||
                                     (f.verts[3] == ce.v[0] && f.verts[1] == ce.v[1]));
          });
      if (!diagonal)
        return std::string(ce.on_curve      ? "feature curve"
                           : ce.on_boundary ? "boundary line"
                                            : "inner line") +
               " from " + at(c.vertices[size_t(ce.v[0])]) + " to " + at(c.vertices[size_t(ce.v[1])]) +
               " bounds no 4-cycle";
      ++c.num_ignored_lines;
      continue;
    }
    renumber[e] = int(kept.size());
    kept.push_back(ce);
  }
  c.edges = std::move(kept);
  for (CellFace &f : c.faces)
    for (int &e : f.edges) e = renumber[size_t(e)];
  return "";
}

// Faces by the pair of consecutive edges they hold at a corner.
using CornerFaces = std::map<std::pair<int, int>, std::vector<int>>;

CornerFaces faces_by_corner(const GraphCellComplex &c) {
  CornerFaces out;
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int k = 0; k < 4; ++k) {
      const int a = c.faces[f].edges[size_t(k)], b = c.faces[f].edges[size_t((k + 1) % 4)];
      out[{std::min(a, b), std::max(a, b)}].push_back(int(f));
    }
  return out;
}

// The edge of face f at vertex v other than edge e.
int other_edge_at(const GraphCellComplex &c, int f, int v, int e) {
  for (int k : c.faces[size_t(f)].edges)
    if (k != e && (c.edges[size_t(k)].v[0] == v || c.edges[size_t(k)].v[1] == v)) return k;
  return -1;
}
int other_end(const GraphCellComplex &c, int e, int v) {
  return c.edges[size_t(e)].v[0] == v ? c.edges[size_t(e)].v[1] : c.edges[size_t(e)].v[0];
}

// The cube on bottom face f whose side at f's first edge is face g; "" and the cell, or why
// not (a missing face: no cube; two faces on one corner: ambiguous). `none` is set when the
// shell simply does not close (that choice of g is no cell).
std::string build_cube(const GraphCellComplex &c, const CornerFaces &corner_faces, int f, int g, Cell &cell,
                       bool &none) {
  none = false;
  const CellFace &bottom = c.faces[size_t(f)];
  std::array<int, 8> v{};
  for (int k = 0; k < 4; ++k) v[size_t(k)] = bottom.verts[size_t(k)];
  // Rising edges at corners 0 and 1, from the side face g at bottom edge 0.
  std::array<int, 4> up{};
  up[0] = other_edge_at(c, g, v[0], bottom.edges[0]);
  up[1] = other_edge_at(c, g, v[1], bottom.edges[0]);
  std::array<int, 6> faces{{f, g, -1, -1, -1, -1}};
  auto face_at = [&](int a, int b, int &out) -> std::string {
    const auto it = corner_faces.find({std::min(a, b), std::max(a, b)});
    if (it == corner_faces.end()) return "";
    if (it->second.size() > 1)
      return "two block faces share the edges " + std::to_string(a) + " and " + std::to_string(b) + " at " +
             at(c.vertices[size_t(v[0])]) + " (ambiguous 4-cycles)";
    out = it->second.front();
    return "";
  };
  // Sides at bottom edges 1, 2, 3: each from that edge and the rising edge at its start.
  for (int k = 1; k < 4; ++k) {
    std::string why = face_at(bottom.edges[size_t(k)], up[size_t(k)], faces[size_t(k + 1)]);
    if (!why.empty()) return why;
    if (faces[size_t(k + 1)] < 0) {
      none = true;
      return "";
    }
    const int next = (k + 1) % 4;
    const int rising = other_edge_at(c, faces[size_t(k + 1)], v[size_t(next)], bottom.edges[size_t(k)]);
    if (next == 0) {
      if (rising != up[0]) {
        none = true;
        return "";
      }
    } else {
      up[size_t(next)] = rising;
    }
  }
  for (int k = 0; k < 4; ++k) v[size_t(k + 4)] = other_end(c, up[size_t(k)], v[size_t(k)]);
  // Top: the face through the top edges of sides g and faces[2] at corner 5.
  const int top0 = other_edge_at(c, g, v[5], up[1]), top1 = other_edge_at(c, faces[2], v[5], up[1]);
  std::string why = face_at(top0, top1, faces[5]);
  if (!why.empty()) return why;
  if (faces[5] < 0) {
    none = true;
    return "";
  }
  std::set<int> fs(faces.begin(), faces.end()), vs(v.begin(), v.end());
  if (fs.size() != 6 || vs.size() != 8) {
    none = true;
    return "";
  }
  // The top must be the cycle v4 v5 v6 v7.
  std::set<int> top(c.faces[size_t(faces[5])].verts.begin(), c.faces[size_t(faces[5])].verts.end());
  if (top != std::set<int>{v[4], v[5], v[6], v[7]}) {
    none = true;
    return "";
  }
  cell.corners = v;
  cell.faces = faces;
  return "";
}

std::string find_cells(GraphCellComplex &c) {
  const CornerFaces corner_faces = faces_by_corner(c);
  std::map<int, std::vector<int>> faces_at_edge;
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int e : c.faces[f].edges) faces_at_edge[e].push_back(int(f));
  std::set<std::array<int, 6>> seen;
  for (size_t f = 0; f < c.faces.size(); ++f)
    for (int g : faces_at_edge[c.faces[f].edges[0]]) {
      if (g == int(f)) continue;
      Cell cell;
      bool none = false;
      const std::string why = build_cube(c, corner_faces, int(f), g, cell, none);
      if (!why.empty()) return why;
      if (none) continue;
      std::array<int, 6> key = cell.faces;
      std::sort(key.begin(), key.end());
      if (seen.insert(key).second) c.cells.push_back(cell);
    }
  // The boundary faces close into a shell of their own: the outside. When it is a cube (the
  // sphere's six surface faces) it is found as a cell; it is the domain itself only when the
  // domain is one block (then there is no inner face).
  const bool any_inner = std::any_of(c.faces.begin(), c.faces.end(), [](const CellFace &f) { return !f.on_boundary; });
  if (any_inner)
    c.cells.erase(std::remove_if(c.cells.begin(), c.cells.end(),
                                 [&](const Cell &cell) {
                                   return std::all_of(cell.faces.begin(), cell.faces.end(),
                                                      [&](int f) { return c.faces[size_t(f)].on_boundary; });
                                 }),
                  c.cells.end());
  // Every inner face between two blocks, every boundary face on one.
  std::vector<int> count(c.faces.size(), 0);
  for (const Cell &cell : c.cells)
    for (int f : cell.faces) ++count[size_t(f)];
  for (size_t f = 0; f < c.faces.size(); ++f) {
    const int want = c.faces[f].on_boundary ? 1 : 2;
    if (count[f] != want) {
      Vec3 mid = Vec3::Zero();
      for (int v : c.faces[f].verts) mid += c.vertices[size_t(v)] / 4.0;
      return std::string(c.faces[f].on_boundary ? "boundary" : "inner") + " 4-cycle around " + at(mid) + " bounds " +
             std::to_string(count[f]) + " blocks, not " + std::to_string(want);
    }
  }
  return "";
}

}  // namespace

std::string build_graph_cells(const TetMesh &mesh, const SingularityGraph &graph, double merge_distance,
                              GraphCellComplex &out) {
  out = GraphCellComplex();
  if (!graph.dangling_ends.empty())
    return std::to_string(graph.dangling_ends.size()) + " singular lines end inside the volume, one at " +
           at(graph.dangling_ends.front());
  if (graph.num_turning_points > 0)
    return std::to_string(graph.num_turning_points) + " singular lines change valence inside the volume";
  if (graph.num_improper_faces > 0)
    return std::to_string(graph.num_improper_faces) + " improper singular faces outside the points, one at " +
           at(graph.improper_face_centroids.front());
  std::vector<int> vertex_of;
  merge_points(graph, merge_distance, out, vertex_of);
  std::unique_ptr<CurveCrossings> crossings;
  if (mesh.num_curves > 0) crossings = std::make_unique<CurveCrossings>(mesh);
  std::string why = add_line_edges(graph, vertex_of, merge_distance, crossings.get(), out);
  if (why.empty()) why = add_curve_edges(mesh, merge_distance, out);
  if (!why.empty()) return why;
  // A vertex on fewer than three edges is the end of a lost line: no block corner.
  std::vector<int> degree(out.vertices.size(), 0);
  for (const CellEdge &e : out.edges) ++degree[size_t(e.v[0])], ++degree[size_t(e.v[1])];
  for (size_t v = 0; v < out.vertices.size(); ++v)
    if (degree[v] < 3)
      return "the graph point at " + at(out.vertices[v]) + " is on " + std::to_string(degree[v]) +
             " lines (a block corner is on at least 3)";
  find_faces(out);
  if (out.faces.empty()) return "the graph has no 4-cycle of lines";
  why = drop_diagonals(out);
  if (!why.empty()) return why;
  why = find_cells(out);
  if (!why.empty()) return why;
  if (out.cells.empty()) return "no closed shell of six 4-cycles";
  return "";
}

}  // namespace hb
