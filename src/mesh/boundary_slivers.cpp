// Gmsh leaves zero-volume tets whose four nodes lie on one planar boundary patch: two of their
// faces are boundary triangles, the other two are the same patch split along the other diagonal.
// Removing such a tet changes no volume and leaves the boundary a manifold as long as that other
// diagonal is not a boundary edge already; the boundary then runs along the faces it exposed.
#include <algorithm>
#include <map>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {
namespace {

using Tri = std::array<Index, 3>;
using Pair = std::array<Index, 2>;

Tri sorted(Index a, Index b, Index c) {
  Tri t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

Pair sorted(Index a, Index b) { return a < b ? Pair{a, b} : Pair{b, a}; }

// Face k of a tet: the one opposite its node k.
Tri face(const std::array<Index, 4> &q, int k) {
  Index v[3];
  int n = 0;
  for (int i = 0; i < 4; ++i)
    if (i != k) v[n++] = q[size_t(i)];
  return sorted(v[0], v[1], v[2]);
}

struct Counts {
  std::map<Tri, int> tets_of_face;           // only the faces of tets near the flat ones
  std::map<Pair, int> boundary_faces_of_edge;
  int on(const Tri &f) const {
    auto it = tets_of_face.find(f);
    return it == tets_of_face.end() ? 0 : it->second;
  }
  void edges(const Tri &f, int by) {
    for (const Pair &e : {sorted(f[0], f[1]), sorted(f[0], f[2]), sorted(f[1], f[2])})
      boundary_faces_of_edge[e] += by;
  }
};

// The face counts of every tet sharing a node with a flat one, and the boundary faces of the
// edges there: enough to judge each removal.
Counts count_near(const TetMesh &m, const std::vector<Index> &flat) {
  std::vector<char> near(m.points.size(), 0);
  for (Index t : flat)
    for (Index v : m.tets[size_t(t)]) near[size_t(v)] = 1;
  Counts c;
  for (const auto &q : m.tets)
    if (near[size_t(q[0])] || near[size_t(q[1])] || near[size_t(q[2])] || near[size_t(q[3])])
      for (int k = 0; k < 4; ++k) ++c.tets_of_face[face(q, k)];
  for (const auto &fc : c.tets_of_face)
    if (fc.second == 1) c.edges(fc.first, 1);
  return c;
}

}  // namespace

void remove_boundary_slivers(TetMesh &m, const std::vector<Index> &flat,
                             const std::function<std::string(Index)> &why_flat) {
  Counts c = count_near(m, flat);
  std::vector<char> removed(m.tets.size(), 0);
  std::vector<Index> pending(flat);
  for (bool progress = true; progress;) {  // a removal can turn a neighbour into a boundary sliver
    progress = false;
    std::vector<Index> still;
    for (Index t : pending) {
      const auto &q = m.tets[size_t(t)];
      int boundary[4], nb = 0, inner[4], ni = 0;
      for (int k = 0; k < 4; ++k) (c.on(face(q, k)) == 1 ? boundary[nb++] : inner[ni++]) = k;
      // The exposed faces (opposite the nodes inner[]) share the edge of the two nodes opposite
      // the boundary faces: on the boundary already, it would carry four boundary faces.
      if (nb != 2 || c.boundary_faces_of_edge[sorted(q[size_t(boundary[0])], q[size_t(boundary[1])])] != 0) {
        still.push_back(t);
        continue;
      }
      std::array<Tri, 4> faces{face(q, boundary[0]), face(q, boundary[1]), face(q, inner[0]), face(q, inner[1])};
      for (int k = 0; k < 2; ++k) c.edges(faces[size_t(k)], -1);
      for (const Tri &f : faces) --c.tets_of_face[f];
      for (int k = 2; k < 4; ++k) c.edges(faces[size_t(k)], 1);
      removed[size_t(t)] = 1;
      m.sliver_faces.push_back(faces);
      m.removed_tets.push_back(t);
      progress = true;
    }
    pending.swap(still);
  }
  if (!pending.empty())
    fail(Status::MeshDegenerate, why_flat(*std::min_element(pending.begin(), pending.end())) +
                                     ", and it is not a sliver between two boundary faces that can be removed");
  // Input order kept: the sliver records follow the tet numbers.
  std::vector<size_t> order(m.removed_tets.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return m.removed_tets[a] < m.removed_tets[b]; });
  std::vector<Index> ids;
  std::vector<std::array<Tri, 4>> faces;
  for (size_t i : order) {
    ids.push_back(m.removed_tets[i]);
    faces.push_back(m.sliver_faces[i]);
  }
  m.removed_tets.swap(ids);
  m.sliver_faces.swap(faces);
  size_t kept = 0;
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (!removed[t]) m.tets[kept++] = m.tets[t];
  m.tets.resize(kept);
}

Index sliver_with_face(const TetMesh &m, Index a, Index b, Index c, bool former) {
  const Tri f = sorted(a, b, c);
  for (size_t s = 0; s < m.sliver_faces.size(); ++s)
    for (size_t k = former ? 0 : 2; k < (former ? 2u : 4u); ++k)
      if (m.sliver_faces[s][k] == f) return Index(s);
  return -1;
}

}  // namespace detail
}  // namespace hb
