// The unique triangular faces of the tets, the 1 or 2 tets of each face, the faces of each tet
// and the edges of each face. Same scheme as build_edges.cpp: counting sort of the 4 faces of
// every tet by their smallest node, then small per-bucket sorts of the two other nodes, so the
// cost is O(n) plus sorts of ~20 entries, parallel over buckets and deterministic.
#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {

struct FaceRef {
  Index b, c;  // the two larger nodes of the face (b < c); the smallest is the bucket
  Index tet;
  Index local;  // local vertex of `tet` opposite the face
  bool same_face(const FaceRef &o) const { return b == o.b && c == o.c; }
  bool operator<(const FaceRef &o) const {
    if (b != o.b) return b < o.b;
    if (c != o.c) return c < o.c;
    if (tet != o.tet) return tet < o.tet;
    return local < o.local;
  }
};

std::array<Index, 3> sorted3(Index a, Index b, Index c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

std::array<Index, 3> opposite_face(const std::array<Index, 4> &t, int k) {
  std::array<Index, 3> f{};
  int n = 0;
  for (int i = 0; i < 4; ++i)
    if (i != k) f[size_t(n++)] = t[size_t(i)];
  return sorted3(f[0], f[1], f[2]);
}

}  // namespace

void build_faces(TetMesh &m, int threads) {
  const size_t nn = m.points.size();
  const size_t nt = m.tets.size();

  std::vector<size_t> start(nn + 1, 0);
  for (const auto &t : m.tets)
    for (int k = 0; k < 4; ++k) ++start[size_t(opposite_face(t, k)[0]) + 1];
  for (size_t v = 0; v < nn; ++v) start[v + 1] += start[v];
  std::vector<FaceRef> refs(start[nn]);
  {
    std::vector<size_t> cursor(start.begin(), start.end() - 1);
    for (size_t t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k) {
        const auto f = opposite_face(m.tets[t], k);
        refs[cursor[size_t(f[0])]++] = {f[1], f[2], Index(t), Index(k)};
      }
  }

  // Sort each bucket; count unique faces; flag a face in more than 2 tets (the first such
  // position per bucket, reported after the loop so the error does not leave an OpenMP region).
  const int64_t nn64 = int64_t(nn);
  std::vector<size_t> count(nn + 1, 0);
  std::vector<size_t> bad(nn, SIZE_MAX);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4096)
  for (int64_t v = 0; v < nn64; ++v) {
    const size_t s = start[size_t(v)], e = start[size_t(v) + 1];
    std::sort(refs.begin() + std::ptrdiff_t(s), refs.begin() + std::ptrdiff_t(e));
    size_t n = 0;
    for (size_t i = s; i < e;) {
      size_t j = i + 1;
      while (j < e && refs[j].same_face(refs[i])) ++j;
      if (j - i > 2 && bad[size_t(v)] == SIZE_MAX) bad[size_t(v)] = i;
      ++n;
      i = j;
    }
    count[size_t(v) + 1] = n;
  }
  for (size_t v = 0; v < nn; ++v)
    if (bad[v] != SIZE_MAX) {
      const size_t i = bad[v];
      std::string tets;
      for (size_t j = i; j < start[v + 1] && refs[j].same_face(refs[i]); ++j)
        tets += (j == i ? "" : ", ") + std::to_string(refs[j].tet);
      fail(Status::MeshNonManifold, "face " + node_list({Index(v), refs[i].b, refs[i].c}) +
                                        " is shared by more than two tetrahedra (" + tets + ")");
    }
  for (size_t v = 0; v < nn; ++v) count[v + 1] += count[v];
  if (count[nn] > size_t(std::numeric_limits<Index>::max()))
    fail(Status::InvalidArgument, "the mesh has more than 2^31-1 faces");

  const size_t nf = count[nn];
  m.faces.resize(nf);
  m.face_tets.assign(nf, {-1, -1});
  m.tet_faces.resize(nt);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4096)
  for (int64_t v = 0; v < nn64; ++v) {
    const size_t s = start[size_t(v)], e = start[size_t(v) + 1];
    size_t f = count[size_t(v)];
    for (size_t i = s; i < e; ++f) {
      m.faces[f] = {Index(v), refs[i].b, refs[i].c};
      size_t j = i, slot = 0;
      for (; j < e && refs[j].same_face(refs[i]); ++j, ++slot) {
        m.face_tets[f][slot] = refs[j].tet;
        // Each (tet, local) appears once overall: these scattered writes never collide.
        m.tet_faces[size_t(refs[j].tet)][size_t(refs[j].local)] = Index(f);
      }
      i = j;
    }
  }

  // Edges of every face: (a,b) and (a,c) live in a's edge list, (b,c) in b's.
  m.face_edges.resize(nf);
  const int64_t nf64 = int64_t(nf);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t f = 0; f < nf64; ++f) {
    const auto &t = m.faces[size_t(f)];
    m.face_edges[size_t(f)] = {m.find_edge(t[0], t[1]), m.find_edge(t[1], t[2]),
                               m.find_edge(t[0], t[2])};
  }
}

}  // namespace detail

Index TetMesh::find_face(Index a, Index b, Index c) const {
  const auto key = detail::sorted3(a, b, c);
  auto it = std::lower_bound(faces.begin(), faces.end(), key);
  return (it != faces.end() && *it == key) ? Index(it - faces.begin()) : -1;
}

}  // namespace hb
