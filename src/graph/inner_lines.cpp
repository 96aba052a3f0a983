#include "graph/inner_lines.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace hb {

namespace {

bool singular(const FaceSingularities &fs, Index f) { return fs.type[f] != FaceType::Regular; }

// A face decides its line's valence when its quarter-turn axis crosses it at more than 10
// degrees from its plane (face_axis_alignment >= sin 10 degrees). Below, the line runs almost
// inside the face and the side the axis points to is decided by round-off: those faces take
// the valence of their stretch of line.
constexpr double kDecidedAlignment = 0.17364817766693033;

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

  // Singular points: clusters of face-adjacent tets with 3 or 4 singular faces, grown across
  // their improper faces. An improper face is no line's crossing (that is a quarter turn): next
  // to a point it is crossed by two of the point's lines at once, where they have not yet
  // separated, and the tet beyond it belongs to the point too.
  std::vector<char> in_point(nt, 0);
  std::vector<Index> grow;
  for (Index t = 0; t < nt; ++t)
    if (count[t] >= 3) in_point[t] = 1, grow.push_back(t);
  while (!grow.empty()) {
    const Index t = grow.back();
    grow.pop_back();
    for (Index f : mesh.tet_faces[t]) {
      if (fs.type[f] != FaceType::Improper) continue;
      for (Index u : mesh.face_tets[f])
        if (u >= 0 && !in_point[u]) in_point[u] = 1, grow.push_back(u);
    }
  }
  std::vector<Index> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (Index t = 0; t < nt; ++t) {
    if (!in_point[t]) continue;
    for (Index f : mesh.tet_faces[t])
      for (Index u : mesh.face_tets[f])
        if (u >= 0 && u != t && in_point[u]) parent[find_root(parent, t)] = find_root(parent, u);
  }
  std::map<Index, int64_t> cluster_point;  // cluster root -> graph point (ordered: deterministic)
  std::map<Index, int> cluster_size;
  for (Index t = 0; t < nt; ++t)
    if (in_point[t]) ++cluster_size[find_root(parent, t)];
  {
    std::map<Index, Vec3> sum;
    for (Index t = 0; t < nt; ++t)
      if (in_point[t]) {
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
    return t < 0 || in_point[t] || count[t] != 2;
  };
  // Faces inside a point (both tets in it) are no line's: the point stands for them.
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Index t0 = mesh.face_tets[f][0], t1 = mesh.face_tets[f][1];
    if (!singular(fs, f) || t0 < 0 || t1 < 0 || !in_point[t0] || !in_point[t1]) continue;
    visited[f] = 1;
    ++graph.num_faces_in_points;
    if (fs.type[f] == FaceType::Improper) ++graph.num_improper_faces_in_points;
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (fs.type[f] != FaceType::Improper || visited[f]) continue;
    ++graph.num_improper_faces;
    const auto &v = mesh.faces[f];
    graph.improper_face_centroids.push_back((mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]]) / 3.0);
  }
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
    if (in_point[t]) return cluster_point[find_root(parent, t)];
    graph.dangling_ends.push_back(tet_centroid(mesh, t));
    return -1;
  };
  auto trace = [&](Index start, int start_side, bool closed) {
    Index f = start;
    int side = 1 - start_side;  // leave through the side opposite to the chain's start
    std::vector<Index> chain;
    for (;;) {
      visited[f] = 1;
      chain.push_back(f);
      if (side_is_end(f, side)) break;
      const Index t = mesh.face_tets[f][side];
      const Index g = other_face(t, f);
      if (g < 0 || visited[g]) break;  // closed loop back to its start
      side = mesh.face_tets[g][0] == t ? 1 : 0;
      f = g;
    }
    const size_t n = chain.size();
    std::vector<Vec3> cross(n);
    std::vector<double> align(n);
    for (size_t i = 0; i < n; ++i) {
      cross[i] = face_crossing_point(mesh, field, fs, chain[i]);
      align[i] = face_axis_alignment(mesh, field, fs, chain[i]);
    }
    auto decided = [&](size_t i) { return align[i] >= kDecidedAlignment; };
    auto label = [&](size_t i) { return fs.type[chain[i]] == FaceType::Valence3 ? 3 : 5; };
    // The turn between decided faces a < b of different valence: the segment before ends at
    // face last, the one after starts at face first, the turning point between them is the
    // crossing point of the face in (a, b) whose axis is closest to its plane (where the line's
    // tangent crosses the axis), or the midpoint of a's and b's crossing points when adjacent.
    struct Turn {
      size_t last, first;
      Vec3 at;
    };
    auto make_turn = [&](size_t a, size_t b) {
      if (b == a + 1) return Turn{a, b, 0.5 * (cross[a] + cross[b])};
      size_t k = a + 1;
      for (size_t i = a + 2; i < b; ++i)
        if (align[i] < align[k]) k = i;
      return Turn{k - 1, k + 1, cross[k]};
    };
    int64_t closing_point = -1;  // a closed chain that turns: opened at one of its turns
    if (closed) {
      size_t a = n;
      for (size_t i = 0; i < n; ++i) {
        if (!decided(i)) continue;
        if (a < n && label(i) != label(a)) {
          const Turn turn = make_turn(a, i);
          std::vector<Index> r;
          std::vector<Vec3> rc;
          std::vector<double> ra;
          for (size_t m = 0; m < n; ++m) {
            const size_t q = (turn.first + m) % n;
            if (m > 0 && q == (turn.last + 1) % n) break;  // back at the turn (face k dropped)
            r.push_back(chain[q]), rc.push_back(cross[q]), ra.push_back(align[q]);
          }
          chain.swap(r), cross.swap(rc), align.swap(ra);
          graph.points.push_back({turn.at, PointKind::Inner, -1, 0});
          ++graph.num_inner_points;
          ++graph.num_turning_points;
          closing_point = int64_t(graph.points.size()) - 1;
          break;
        }
        a = i;
      }
      closed = closing_point < 0;
    }
    const size_t m = chain.size();
    std::vector<Turn> turns;
    for (size_t i = 0, a = m; i < m; ++i) {
      if (!decided(i)) continue;
      if (a < m && label(i) != label(a)) turns.push_back(make_turn(a, i));
      a = i;
    }
    // Two turns closer than the mesh resolves (one mean edge length) are the line wiggling
    // across its axis inside one layer of tets: they cancel, and their stretch joins its
    // neighbours. (A stretch at a chain's end stays: a boundary point's valence is its face's.)
    for (size_t k = 1; k < turns.size();) {
      if ((turns[k].at - turns[k - 1].at).norm() < mesh.mean_edge_length) {
        turns.erase(turns.begin() + long(k - 1), turns.begin() + long(k + 1));
        k = 1;
      } else {
        ++k;
      }
    }
    // One line per stretch of constant valence (its decided faces' majority once wiggles are
    // cancelled), joined at the turning points.
    int64_t prev_end = closing_point;
    if (!closed && closing_point < 0) prev_end = end_point(start, start_side, cross.front());
    size_t begin = 0;
    for (size_t s = 0; s <= turns.size(); ++s) {
      const size_t stop = s < turns.size() ? turns[s].last + 1 : m;
      GraphLine line;
      line.kind = LineKind::Inner;
      int votes3 = 0, votes5 = 0, decided3 = 0, decided5 = 0;
      for (size_t i = begin; i < stop; ++i) {
        line.polyline.push_back(cross[i]);
        const FaceType t = fs.type[chain[i]];
        votes3 += t == FaceType::Valence3, votes5 += t == FaceType::Valence5;
        if (decided(i)) decided3 += t == FaceType::Valence3, decided5 += t == FaceType::Valence5;
      }
      if (decided3 + decided5 > 0) line.valence = decided3 >= decided5 ? 3 : 5;
      else line.valence = votes3 + votes5 == 0 ? 0 : votes3 >= votes5 ? 3 : 5;
      if (closed) {
        line.closed = true;
      } else {
        line.end[0] = prev_end;
        if (s < turns.size()) {
          graph.points.push_back({turns[s].at, PointKind::Inner, -1, 0});
          ++graph.num_inner_points;
          ++graph.num_turning_points;
          line.end[1] = int64_t(graph.points.size()) - 1;
        } else {
          line.end[1] = closing_point >= 0 ? closing_point : end_point(chain.back(), side, cross.back());
        }
        prev_end = line.end[1];
        if (line.end[0] >= 0 && graph.points[line.end[0]].kind == PointKind::Inner)
          line.polyline.insert(line.polyline.begin(), graph.points[line.end[0]].position);
        if (line.end[1] >= 0 && graph.points[line.end[1]].kind == PointKind::Inner)
          line.polyline.push_back(graph.points[line.end[1]].position);
      }
      graph.lines.push_back(std::move(line));
      if (s < turns.size()) begin = turns[s].first;
    }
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
