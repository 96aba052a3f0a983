// The boundary surface: faces with one tet, oriented outward, their adjacency, and the check
// that the surface is a 2-manifold. The later stages walk around boundary edges and boundary
// vertices (feature chains, normals, the frame field's boundary constraints); a boundary edge
// with 4 triangles (two solids touching along an edge) or a vertex whose triangles form two
// disks (two solids touching at a point) has no well-defined normal and is rejected here.
#include <algorithm>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {
// Faces of a positively oriented tet (v0..v3), opposite local vertex k, ordered so that the
// right-hand normal points out of the tet.
constexpr int kOutwardFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
}  // namespace

void build_boundary(TetMesh &m) {
  const size_t nf = m.faces.size();
  m.boundary_faces.clear();
  for (size_t f = 0; f < nf; ++f)
    if (m.face_tets[f][1] < 0) m.boundary_faces.push_back(Index(f));
  const size_t nb = m.boundary_faces.size();
  m.boundary_tris.resize(nb);
  for (size_t i = 0; i < nb; ++i) {
    const Index f = m.boundary_faces[i];
    const Index t = m.face_tets[size_t(f)][0];
    int k = 0;
    while (m.tet_faces[size_t(t)][size_t(k)] != f) ++k;
    const auto &q = m.tets[size_t(t)];
    m.boundary_tris[i] = {q[size_t(kOutwardFace[k][0])], q[size_t(kOutwardFace[k][1])],
                          q[size_t(kOutwardFace[k][2])]};
  }

  // Boundary edges: the boundary of a tet complex is closed, so every boundary edge has an even
  // number of boundary triangles; anything but 2 is a non-manifold edge.
  const size_t ne = m.edges.size();
  std::vector<Index> count(ne, 0);
  for (size_t i = 0; i < nb; ++i)
    for (Index e : m.face_edges[size_t(m.boundary_faces[i])]) ++count[size_t(e)];
  for (size_t e = 0; e < ne; ++e)
    if (count[e] != 0 && count[e] != 2)
      fail(Status::MeshNonManifold, "boundary edge " + node_list({m.edges[e][0], m.edges[e][1]}) +
                                        " has " + std::to_string(count[e]) +
                                        " boundary triangles (a manifold boundary has 2)");
  m.edge_boundary_tris.assign(ne, {-1, -1});
  for (size_t i = 0; i < nb; ++i)
    for (Index e : m.face_edges[size_t(m.boundary_faces[i])]) {
      auto &slot = m.edge_boundary_tris[size_t(e)];
      slot[slot[0] < 0 ? 0 : 1] = Index(i);
    }

  // Node -> boundary triangles (ascending: filled in triangle order).
  const size_t nn = m.points.size();
  m.node_btri_offsets.assign(nn + 1, 0);
  for (const auto &t : m.boundary_tris)
    for (Index v : t) ++m.node_btri_offsets[size_t(v) + 1];
  for (size_t v = 0; v < nn; ++v) m.node_btri_offsets[v + 1] += m.node_btri_offsets[v];
  m.node_btris.resize(3 * nb);
  {
    std::vector<Index> cursor(m.node_btri_offsets.begin(), m.node_btri_offsets.end() - 1);
    for (size_t i = 0; i < nb; ++i)
      for (Index v : m.boundary_tris[i]) m.node_btris[size_t(cursor[size_t(v)]++)] = Index(i);
  }

  // Boundary vertices: walking across the edges around v from one triangle must reach all of
  // v's triangles (a single disk); otherwise v joins several sheets of boundary.
  for (size_t v = 0; v < nn; ++v) {
    const Index b = m.node_btri_offsets[v], e = m.node_btri_offsets[v + 1];
    if (b == e) continue;
    const Index first = m.node_btris[size_t(b)];
    Index tri = first;
    // the node of `tri` after v: the edge (v, w) to cross next
    auto after_v = [&](Index t, Index not_this) {
      for (Index w : m.boundary_tris[size_t(t)])
        if (w != Index(v) && w != not_this) return w;
      return Index(-1);
    };
    Index w = after_v(tri, -1);
    Index steps = 0;
    do {
      const Index edge = m.find_edge(Index(v), w);
      const auto &two = m.edge_boundary_tris[size_t(edge)];
      const Index next = two[0] == tri ? two[1] : two[0];
      const Index w_next = after_v(next, w);
      tri = next;
      w = w_next;
      ++steps;
    } while (tri != first && steps <= e - b);
    if (steps != e - b)
      fail(Status::MeshNonManifold,
           "boundary node " + std::to_string(v) + " joins several sheets of boundary (" +
               std::to_string(e - b) + " boundary triangles, " + std::to_string(steps) +
               " around one disk); two parts touch at this node");
  }
}

}  // namespace detail
}  // namespace hb
