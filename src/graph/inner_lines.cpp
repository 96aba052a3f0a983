#include "graph/inner_lines.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace hb {

namespace {

bool singular(const FaceSingularities &fs, Index f) { return fs.type[f] != FaceType::Regular; }

Vec3 tet_centroid(const TetMesh &mesh, Index t) {
  Vec3 c = Vec3::Zero();
  for (Index v : mesh.tets[t]) c += mesh.points[v];
  return c / 4.0;
}

Index find_root(std::vector<Index> &parent, Index x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

void build_inner_lines(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs,
                       SingularityGraph &graph, const Progress &progress) {
  const Index nt = mesh.num_tets();
  std::vector<int8_t> count(nt, 0);
  for (Index t = 0; t < nt; ++t)
    for (Index f : mesh.tet_faces[t]) count[t] = int8_t(count[t] + (singular(fs, f) ? 1 : 0));
  for (Index t = 0; t < nt; ++t)
    if (count[t] > 0) graph.singular_tets.push_back(t);
  progress.report(0.3, "singular tets");

  // Singular points: clusters of face-adjacent tets with 3 or 4 singular faces.
  std::vector<Index> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (Index t = 0; t < nt; ++t) {
    if (count[t] < 3) continue;
    for (Index f : mesh.tet_faces[t])
      for (Index u : mesh.face_tets[f])
        if (u >= 0 && u != t && count[u] >= 3) parent[find_root(parent, t)] = find_root(parent, u);
  }
  std::map<Index, int64_t> cluster_point;  // cluster root -> graph point (ordered: deterministic)
  std::map<Index, int> cluster_size;
  for (Index t = 0; t < nt; ++t)
    if (count[t] >= 3) ++cluster_size[find_root(parent, t)];
  {
    std::map<Index, Vec3> sum;
    for (Index t = 0; t < nt; ++t)
      if (count[t] >= 3) {
        const Index r = find_root(parent, t);
        auto it = sum.find(r);
        if (it == sum.end()) sum[r] = tet_centroid(mesh, t);
        else it->second += tet_centroid(mesh, t);
      }
    for (const auto &kv : sum) {
      cluster_point[kv.first] = int64_t(graph.points.size());
      graph.points.push_back({kv.second / cluster_size[kv.first], PointKind::Inner, -1, 0});
      ++graph.num_inner_points;
    }
  }

  // Chain singular faces. From face f through tet t: the other singular face of t when t has
  // exactly two; otherwise the chain ends there.
  std::vector<char> visited(mesh.num_faces(), 0);
  auto other_face = [&](Index t, Index f) -> Index {
    for (Index g : mesh.tet_faces[t])
      if (g != f && singular(fs, g)) return g;
    return -1;
  };
  auto side_is_end = [&](Index f, int side) {
    const Index t = mesh.face_tets[f][side];
    return t < 0 || count[t] != 2;
  };
  // Closes a chain end at the far side of face f (side s): a boundary point, a singular point,
  // or a dangling end.
  auto end_point = [&](Index f, int side, const Vec3 &at) -> int64_t {
    const Index t = mesh.face_tets[f][side];
    if (t < 0) {
      const int valence = fs.type[f] == FaceType::Valence3 ? 3 : fs.type[f] == FaceType::Valence5 ? 5 : 0;
      graph.points.push_back({at, PointKind::Boundary, f, valence});
      ++graph.num_boundary_points;
      return int64_t(graph.points.size()) - 1;
    }
    if (count[t] >= 3) return cluster_point[find_root(parent, t)];
    graph.dangling_ends.push_back(tet_centroid(mesh, t));
    return -1;
  };
  auto trace = [&](Index start, int start_side, bool closed) {
    GraphLine line;
    int votes3 = 0, votes5 = 0;
    Index f = start;
    int side = 1 - start_side;  // leave through the side opposite to the chain's start
    std::vector<Index> chain;
    for (;;) {
      visited[f] = 1;
      chain.push_back(f);
      if (fs.type[f] == FaceType::Valence3) ++votes3;
      if (fs.type[f] == FaceType::Valence5) ++votes5;
      if (side_is_end(f, side)) break;
      const Index t = mesh.face_tets[f][side];
      const Index g = other_face(t, f);
      if (g < 0 || visited[g]) break;  // closed loop back to its start
      side = mesh.face_tets[g][0] == t ? 1 : 0;
      f = g;
    }
    for (Index c : chain) line.polyline.push_back(face_crossing_point(mesh, field, fs, c));
    line.valence = votes3 >= votes5 ? 3 : 5;
    if (votes3 == 0 && votes5 == 0) line.valence = 0;
    line.kind = LineKind::Inner;
    if (closed) {
      line.closed = true;
    } else {
      line.end[0] = end_point(start, start_side, line.polyline.front());
      line.end[1] = end_point(chain.back(), side, line.polyline.back());
      if (line.end[0] >= 0 && graph.points[line.end[0]].kind == PointKind::Inner)
        line.polyline.insert(line.polyline.begin(), graph.points[line.end[0]].position);
      if (line.end[1] >= 0 && graph.points[line.end[1]].kind == PointKind::Inner)
        line.polyline.push_back(graph.points[line.end[1]].position);
    }
    graph.lines.push_back(std::move(line));
  };
  // Open chains first (from each end), then what is left is closed loops.
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (!singular(fs, f) || visited[f]) continue;
    if (side_is_end(f, 0)) trace(f, 0, false);
    else if (side_is_end(f, 1)) trace(f, 1, false);
  }
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (singular(fs, f) && !visited[f]) trace(f, 0, true);
  progress.report(0.7, "singular lines");
}

void smooth_polylines(SingularityGraph &graph, int iterations) {
  for (auto &line : graph.lines) {
    auto &p = line.polyline;
    const size_t n = p.size();
    if (n < 3) continue;
    std::vector<Vec3> next(p);
    for (int it = 0; it < iterations; ++it) {
      for (size_t i = 1; i + 1 < n; ++i) next[i] = 0.5 * p[i] + 0.25 * (p[i - 1] + p[i + 1]);
      if (line.closed) {
        next[0] = 0.5 * p[0] + 0.25 * (p[n - 1] + p[1]);
        next[n - 1] = 0.5 * p[n - 1] + 0.25 * (p[n - 2] + p[0]);
      }
      std::swap(p, next);
    }
  }
}

}  // namespace hb
