// Curves, corners and node kinds. A curve is a chain of feature edges; a corner is where chains
// end or meet. With CAD segments the curves are the CAD curves (tags) and the corners the CAD
// points; otherwise the feature edges are the boundary edges between two different surfaces,
// split into chains at the nodes where their number is not 2. Every chain is walked once to
// orient its edges, which gives consistent tangents and a consistent left/right side for the
// side normals.
#include <algorithm>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {

constexpr Index kUnlabelled = -2;  // feature edge whose curve id is not yet known

struct CurveBuilder {
  TetMesh &m;
  std::vector<char> corner;
  std::vector<int8_t> dir;       // per edge, see build_curves_and_kinds()
  std::vector<Index> valence;    // per node, number of incident feature edges

  Index other(Index e, Index v) const {
    const auto &q = m.edges[size_t(e)];
    return q[0] == v ? q[1] : q[0];
  }
  bool feature(Index e) const { return m.edge_curve[size_t(e)] != -1; }

  // Feature edge at w, other than `from`, with the label `label`; -1 if none.
  Index continuation(Index w, Index from, Index label) const {
    for (Index k = m.node_edge_offsets[size_t(w)]; k < m.node_edge_offsets[size_t(w) + 1]; ++k) {
      const Index e = m.node_edges[size_t(k)];
      if (e != from && m.edge_curve[size_t(e)] == label) return e;
    }
    return -1;
  }

  // Walks from node s along edge e0 until a corner (or back to s), orienting the edges and
  // labelling them `id` (they carry `label` before: kUnlabelled when deriving, their curve id
  // with CAD segments).
  void walk(Index s, Index e0, Index label, Index id) {
    Index v = s, e = e0;
    while (true) {
      m.edge_curve[size_t(e)] = id;
      dir[size_t(e)] = m.edges[size_t(e)][0] == v ? int8_t(1) : int8_t(-1);
      const Index w = other(e, v);
      if (corner[size_t(w)] || w == s) return;
      const Index next = continuation(w, e, label);
      if (next < 0 || dir[size_t(next)] != 0) return;
      v = w;
      e = next;
    }
  }

  // Every chain, corners first (ascending), then the closed loops (from their lowest edge).
  // label_of(e) gives the label an unvisited edge carries, new_id(e) the id it gets.
  template <class LabelOf, class NewId>
  void walk_all(LabelOf label_of, NewId new_id) {
    const size_t nn = m.points.size();
    for (size_t c = 0; c < nn; ++c) {
      if (!corner[c]) continue;
      for (Index k = m.node_edge_offsets[c]; k < m.node_edge_offsets[c + 1]; ++k) {
        const Index e = m.node_edges[size_t(k)];
        if (feature(e) && dir[size_t(e)] == 0) walk(Index(c), e, label_of(e), new_id(e));
      }
    }
    for (size_t e = 0; e < m.edges.size(); ++e)
      if (feature(Index(e)) && dir[e] == 0)
        walk(m.edges[e][0], Index(e), label_of(Index(e)), new_id(Index(e)));
  }
};

std::string edge_name(const TetMesh &m, Index e) {
  return node_list({m.edges[size_t(e)][0], m.edges[size_t(e)][1]});
}

bool node_on_boundary(const TetMesh &m, size_t v) { return m.node_btri_offsets[v + 1] > m.node_btri_offsets[v]; }

// Whether edge e is on the boundary between two different surfaces.
bool between_surfaces(const TetMesh &m, size_t e) {
  const auto &two = m.edge_boundary_tris[e];
  return two[0] >= 0 && m.boundary_tri_surface[size_t(two[0])] != m.boundary_tri_surface[size_t(two[1])];
}

// The curve of every boundary edge from the classified segments (curves numbered in the order
// of their CAD tags); every edge between two surfaces must be on one.
void label_cad_segments(TetMesh &m, const MeshInput &in) {
  const size_t ne = m.edges.size();
  std::vector<int32_t> tags(in.seg_tag);
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  m.curve_cad_tag = tags;
  for (size_t i = 0; i < in.seg_tag.size(); ++i) {
    const Index a = Index(in.seg[2 * i]), c = Index(in.seg[2 * i + 1]);
    const Index e = m.find_edge(a, c);
    if (e < 0)
      fail(Status::Classification, "classified segment " + std::to_string(i) + " " +
                                       node_list({a, c}) + " is not an edge of the mesh");
    if (m.edge_boundary_tris[size_t(e)][0] < 0)
      fail(Status::Classification, "classified segment " + std::to_string(i) + " " +
                                       node_list({a, c}) + " is not on the boundary");
    // A seam (the same surface on both sides: a cylinder's or a sphere's parametric cut) is
    // no feature of the domain: the field must not be fixed along it.
    if (!between_surfaces(m, size_t(e))) continue;
    const Index id = Index(std::lower_bound(tags.begin(), tags.end(), in.seg_tag[i]) - tags.begin());
    if (m.edge_curve[size_t(e)] >= 0 && m.edge_curve[size_t(e)] != id)
      fail(Status::Classification, "edge " + node_list({a, c}) + " is on two curves (tags " +
                                       std::to_string(tags[size_t(m.edge_curve[size_t(e)])]) +
                                       " and " + std::to_string(in.seg_tag[i]) + ")");
    m.edge_curve[size_t(e)] = id;
  }
  for (size_t e = 0; e < ne; ++e)
    if (between_surfaces(m, e) && m.edge_curve[e] < 0) {
      const auto &two = m.edge_boundary_tris[e];
      fail(Status::Classification,
           "boundary edge " + edge_name(m, Index(e)) + " separates surfaces " +
               std::to_string(m.surface_cad_tag[size_t(m.boundary_tri_surface[size_t(two[0])])]) + " and " +
               std::to_string(m.surface_cad_tag[size_t(m.boundary_tri_surface[size_t(two[1])])]) +
               " but is in no classified segment");
    }
}

// The classification has to agree with the mesh it claims to describe (valence: per node, its
// feature edges).
void check_classification(const TetMesh &m, const MeshInput &in, const std::vector<Index> &valence, bool cad_seg) {
  const size_t nn = m.points.size();
  std::vector<char> used(nn, 0);
  for (const auto &t : m.tets)
    for (Index v : t) used[size_t(v)] = 1;
  for (size_t v = 0; v < nn; ++v) {
    const int d = in.node_dim[v];
    const std::string node = "node " + std::to_string(v) + " (classified on dimension " +
                             std::to_string(d) + ", tag " + std::to_string(in.node_tag[v]) + ")";
    if (!used[v]) continue;
    if (node_on_boundary(m, v) && d == 3) fail(Status::Classification, node + " is on the boundary");
    if (!node_on_boundary(m, v) && d < 3) fail(Status::Classification, node + " is not on the boundary");
    if (!cad_seg) continue;
    if (d <= 1 && valence[v] == 0) continue;  // only on seams: a surface node for the field
    if (d == 2 && valence[v] > 0)
      fail(Status::Classification, node + " is an end of a classified segment");
    if (d == 1 && m.node_kind[v] != NodeKind::Curve)
      fail(Status::Classification, node + " has " + std::to_string(valence[v]) +
                                       " classified segments of one curve (expected 2)");
    if (d == 1 && m.curve_cad_tag[size_t(m.node_curve[v])] != in.node_tag[v])
      fail(Status::Classification, node + " is on the segments of curve " +
                                       std::to_string(m.curve_cad_tag[size_t(m.node_curve[v])]));
    if (d == 2 && !in.tri.empty() &&
        m.surface_cad_tag[size_t(m.node_surface[v])] != in.node_tag[v])
      fail(Status::Classification, node + " is on the triangles of surface " +
                                       std::to_string(m.surface_cad_tag[size_t(m.node_surface[v])]));
  }
}

}  // namespace

std::vector<int8_t> build_curves_and_kinds(TetMesh &m, const MeshInput &in) {
  const size_t nn = m.points.size(), ne = m.edges.size();
  const bool cad = in.has_classification();
  const bool cad_seg = cad && !in.seg.empty();
  CurveBuilder b{m, std::vector<char>(nn, 0), std::vector<int8_t>(ne, 0), std::vector<Index>(nn, 0)};
  m.edge_curve.assign(ne, -1);
  auto surface = [&](Index bt) { return m.boundary_tri_surface[size_t(bt)]; };
  auto on_boundary = [&](size_t v) { return node_on_boundary(m, v); };

  if (cad_seg) {
    label_cad_segments(m, in);
  } else {
    for (size_t e = 0; e < ne; ++e)
      if (between_surfaces(m, e)) m.edge_curve[e] = kUnlabelled;
  }

  // Corners: CAD points, and wherever the feature edges do not continue as one chain.
  for (size_t e = 0; e < ne; ++e)
    if (b.feature(Index(e))) {
      ++b.valence[size_t(m.edges[e][0])];
      ++b.valence[size_t(m.edges[e][1])];
    }
  for (size_t v = 0; v < nn; ++v) {
    if (b.valence[v] != 0 && b.valence[v] != 2) b.corner[v] = 1;
    // A CAD point is a corner only where it touches a feature edge (not a pole on a seam).
    // With segments, a CAD point inside one curve (a closed circle's start) is no corner either;
    // two different curves meeting are found below.
    if (cad && in.node_dim[v] == 0 && on_boundary(v) && b.valence[v] > 0 && !(cad_seg && b.valence[v] == 2))
      b.corner[v] = 1;
  }
  if (cad_seg)  // two CAD curves meeting at a node with no other edge
    for (size_t v = 0; v < nn; ++v)
      if (b.valence[v] == 2 && !b.corner[v]) {
        Index first = -2;
        for (Index k = m.node_edge_offsets[v]; k < m.node_edge_offsets[v + 1]; ++k) {
          const Index e = m.node_edges[size_t(k)];
          if (!b.feature(e)) continue;
          if (first == -2) first = m.edge_curve[size_t(e)];
          else if (first != m.edge_curve[size_t(e)]) b.corner[v] = 1;
        }
      }

  if (cad_seg) {
    b.walk_all([&](Index e) { return m.edge_curve[size_t(e)]; },
               [&](Index e) { return m.edge_curve[size_t(e)]; });
    m.num_curves = int(m.curve_cad_tag.size());
  } else {
    Index next = 0;
    b.walk_all([](Index) { return kUnlabelled; }, [&](Index) { return next++; });
    m.num_curves = int(next);
    m.curve_cad_tag.assign(size_t(next), -1);
    for (Index c = 0; c < next; ++c) m.curve_cad_tag[size_t(c)] = cad ? -1 : c;
  }

  // Node kinds (Corner > Curve > Surface > Inner), the node's curve and surface.
  m.node_kind.assign(nn, NodeKind::Inner);
  m.node_curve.assign(nn, -1);
  m.node_surface.assign(nn, -1);
  m.corner_nodes.clear();
  for (size_t v = 0; v < nn; ++v) {
    if (b.corner[v]) {
      m.node_kind[v] = NodeKind::Corner;
      m.corner_nodes.push_back(Index(v));
    } else if (b.valence[v] > 0) {
      m.node_kind[v] = NodeKind::Curve;
      for (Index k = m.node_edge_offsets[v]; k < m.node_edge_offsets[v + 1]; ++k)
        if (b.feature(m.node_edges[size_t(k)])) {
          m.node_curve[v] = m.edge_curve[size_t(m.node_edges[size_t(k)])];
          break;
        }
    } else if (on_boundary(v)) {
      m.node_kind[v] = NodeKind::Surface;
      const Index first = surface(m.node_btris[size_t(m.node_btri_offsets[v])]);
      for (Index k = m.node_btri_offsets[v]; k < m.node_btri_offsets[v + 1]; ++k)
        if (surface(m.node_btris[size_t(k)]) != first)  // only reachable with CAD tags
          fail(Status::Classification,
               "node " + std::to_string(v) + " touches surfaces " +
                   std::to_string(m.surface_cad_tag[size_t(first)]) + " and " +
                   std::to_string(m.surface_cad_tag[size_t(surface(m.node_btris[size_t(k)]))]) +
                   " but is on no classified curve");
      m.node_surface[v] = first;
    }
  }
  m.num_corners = int(m.corner_nodes.size());
  // A curve chain can pass through a node tagged as a CAD point with valence 2; the CAD wins.
  if (cad && !cad_seg)
    for (size_t v = 0; v < nn; ++v)
      if (m.node_kind[v] == NodeKind::Curve && in.node_dim[v] == 1 && m.node_curve[v] >= 0)
        m.curve_cad_tag[size_t(m.node_curve[v])] = in.node_tag[v];

  if (cad) check_classification(m, in, b.valence, cad_seg);
  return b.dir;
}

}  // namespace detail
}  // namespace hb
