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

// What the steps of build_inner_lines share: the per-tet singular face counts, the tets in
// singular points and their clusters, the faces already on a line.
struct InnerLines {
  const TetMesh &mesh;
  const FrameField &field;
  const FaceSingularities &fs;
  SingularityGraph &graph;
  std::vector<int8_t> count;
  std::vector<char> in_point, visited;
  std::vector<Index> parent;
  std::map<Index, int64_t> cluster_point;  // cluster root -> graph point (ordered: deterministic)

  // From face f through tet t: the other singular face of t, or -1.
  Index other_face(Index t, Index f) const {
    for (Index g : mesh.tet_faces[t])
      if (g != f && singular(fs, g)) return g;
    return -1;
  }
  bool side_is_end(Index f, int side) const {
    const Index t = mesh.face_tets[f][side];
    return t < 0 || in_point[t] || count[t] != 2;
  }
};

// Singular points: clusters of face-adjacent tets with 3 or 4 singular faces, grown across
// their improper faces. An improper face is no line's crossing (that is a quarter turn): next
// to a point it is crossed by two of the point's lines at once, where they have not yet
// separated, and the tet beyond it belongs to the point too.
void find_singular_points(InnerLines &il) {
  const TetMesh &mesh = il.mesh;
  const Index nt = mesh.num_tets();
  il.in_point.assign(size_t(nt), 0);
  std::vector<Index> grow;
  for (Index t = 0; t < nt; ++t)
    if (il.count[t] >= 3) il.in_point[t] = 1, grow.push_back(t);
  while (!grow.empty()) {
    const Index t = grow.back();
    grow.pop_back();
    for (Index f : mesh.tet_faces[t]) {
      if (il.fs.type[f] != FaceType::Improper) continue;
      for (Index u : mesh.face_tets[f])
        if (u >= 0 && !il.in_point[u]) il.in_point[u] = 1, grow.push_back(u);
    }
  }
  il.parent.resize(size_t(nt));
  std::iota(il.parent.begin(), il.parent.end(), 0);
  for (Index t = 0; t < nt; ++t) {
    if (!il.in_point[t]) continue;
    for (Index f : mesh.tet_faces[t])
      for (Index u : mesh.face_tets[f])
        if (u >= 0 && u != t && il.in_point[u]) il.parent[find_root(il.parent, t)] = find_root(il.parent, u);
  }
  std::map<Index, int> cluster_size;
  for (Index t = 0; t < nt; ++t)
    if (il.in_point[t]) ++cluster_size[find_root(il.parent, t)];
  std::map<Index, Vec3> sum;
  for (Index t = 0; t < nt; ++t)
    if (il.in_point[t]) {
      const Index r = find_root(il.parent, t);
      auto it = sum.find(r);
      if (it == sum.end()) sum[r] = tet_centroid(mesh, t);
      else it->second += tet_centroid(mesh, t);
    }
  for (const auto &kv : sum) {
    il.cluster_point[kv.first] = int64_t(il.graph.points.size());
    il.graph.points.push_back({kv.second / cluster_size[kv.first], PointKind::Inner, -1, 0});
    ++il.graph.num_inner_points;
  }
}

// Faces inside a point (both tets in it) are no line's: the point stands for them. The other
// improper faces are counted and kept (their centroids) for the diagnostics.
void mark_point_faces(InnerLines &il) {
  const TetMesh &mesh = il.mesh;
  SingularityGraph &graph = il.graph;
  il.visited.assign(size_t(mesh.num_faces()), 0);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Index t0 = mesh.face_tets[f][0], t1 = mesh.face_tets[f][1];
    if (!singular(il.fs, f) || t0 < 0 || t1 < 0 || !il.in_point[t0] || !il.in_point[t1]) continue;
    il.visited[f] = 1;
    ++graph.num_faces_in_points;
    if (il.fs.type[f] == FaceType::Improper) ++graph.num_improper_faces_in_points;
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (il.fs.type[f] != FaceType::Improper || il.visited[f]) continue;
    ++graph.num_improper_faces;
    const auto &v = mesh.faces[f];
    graph.improper_face_centroids.push_back((mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]]) / 3.0);
  }
}

// Closes a chain end at the far side of face f (side s): a boundary point, a singular point,
// or a dangling end.
int64_t end_point(InnerLines &il, Index f, int side, const Vec3 &at) {
  const Index t = il.mesh.face_tets[f][side];
  if (t < 0) {
    const int valence = il.fs.type[f] == FaceType::Valence3 ? 3 : il.fs.type[f] == FaceType::Valence5 ? 5 : 0;
    il.graph.points.push_back({at, PointKind::Boundary, f, valence});
    ++il.graph.num_boundary_points;
    return int64_t(il.graph.points.size()) - 1;
  }
  if (il.in_point[t]) return il.cluster_point[find_root(il.parent, t)];
  il.graph.dangling_ends.push_back(tet_centroid(il.mesh, t));
  return -1;
}

// One chain of singular faces, its crossing points and axis alignments. side: the side it left
// the last face through.
struct Chain {
  std::vector<Index> faces;
  std::vector<Vec3> cross;
  std::vector<double> align;
  int side = 0;
  bool decided(size_t i) const { return align[i] >= kDecidedAlignment; }
};

// The turn between decided faces a < b of different valence: the segment before ends at face
// last, the one after starts at face first, the turning point between them is the crossing
// point of the face in (a, b) whose axis is closest to its plane (where the line's tangent
// crosses the axis), or the midpoint of a's and b's crossing points when adjacent.
struct Turn {
  size_t last, first;
  Vec3 at;
};
Turn make_turn(const Chain &c, size_t a, size_t b) {
  if (b == a + 1) return Turn{a, b, 0.5 * (c.cross[a] + c.cross[b])};
  size_t k = a + 1;
  for (size_t i = a + 2; i < b; ++i)
    if (c.align[i] < c.align[k]) k = i;
  return Turn{k - 1, k + 1, c.cross[k]};
}

int valence_label(const InnerLines &il, const Chain &c, size_t i) {
  return il.fs.type[c.faces[i]] == FaceType::Valence3 ? 3 : 5;
}

// From face start, leaving through the side opposite to start_side, through tets with two
// singular faces until an end or back at the start.
Chain follow_chain(InnerLines &il, Index start, int start_side) {
  Chain c;
  Index f = start;
  int side = 1 - start_side;
  for (;;) {
    il.visited[f] = 1;
    c.faces.push_back(f);
    if (il.side_is_end(f, side)) break;
    const Index t = il.mesh.face_tets[f][side];
    const Index g = il.other_face(t, f);
    if (g < 0 || il.visited[g]) break;  // closed loop back to its start
    side = il.mesh.face_tets[g][0] == t ? 1 : 0;
    f = g;
  }
  c.side = side;
  for (Index face : c.faces) {
    c.cross.push_back(face_crossing_point(il.mesh, il.field, il.fs, face));
    c.align.push_back(face_axis_alignment(il.mesh, il.field, il.fs, face));
  }
  return c;
}

// A closed chain that turns is opened at its first turn, whose point closes it at both ends;
// returns that point, or -1 (a closed chain of one valence).
int64_t open_at_turn(InnerLines &il, Chain &c) {
  const size_t n = c.faces.size();
  size_t a = n;
  for (size_t i = 0; i < n; ++i) {
    if (!c.decided(i)) continue;
    if (a < n && valence_label(il, c, i) != valence_label(il, c, a)) {
      const Turn turn = make_turn(c, a, i);
      Chain r;
      r.side = c.side;
      for (size_t m = 0; m < n; ++m) {
        const size_t q = (turn.first + m) % n;
        if (m > 0 && q == (turn.last + 1) % n) break;  // back at the turn (face k dropped)
        r.faces.push_back(c.faces[q]), r.cross.push_back(c.cross[q]), r.align.push_back(c.align[q]);
      }
      c = std::move(r);
      il.graph.points.push_back({turn.at, PointKind::Inner, -1, 0});
      ++il.graph.num_inner_points;
      ++il.graph.num_turning_points;
      return int64_t(il.graph.points.size()) - 1;
    }
    a = i;
  }
  return -1;
}

// The chain's turns. Two turns closer than the mesh resolves (one mean edge length) are the
// line wiggling across its axis inside one layer of tets: they cancel, and their stretch joins
// its neighbours. (A stretch at a chain's end stays: a boundary point's valence is its face's.)
std::vector<Turn> chain_turns(const InnerLines &il, const Chain &c) {
  const size_t m = c.faces.size();
  std::vector<Turn> turns;
  for (size_t i = 0, a = m; i < m; ++i) {
    if (!c.decided(i)) continue;
    if (a < m && valence_label(il, c, i) != valence_label(il, c, a)) turns.push_back(make_turn(c, a, i));
    a = i;
  }
  for (size_t k = 1; k < turns.size();) {
    if ((turns[k].at - turns[k - 1].at).norm() < il.mesh.mean_edge_length) {
      turns.erase(turns.begin() + long(k - 1), turns.begin() + long(k + 1));
      k = 1;
    } else {
      ++k;
    }
  }
  return turns;
}

// The valence of faces [begin, stop): its decided faces' majority, else all faces'.
int stretch_valence(const InnerLines &il, const Chain &c, size_t begin, size_t stop) {
  int votes3 = 0, votes5 = 0, decided3 = 0, decided5 = 0;
  for (size_t i = begin; i < stop; ++i) {
    const FaceType t = il.fs.type[c.faces[i]];
    votes3 += t == FaceType::Valence3, votes5 += t == FaceType::Valence5;
    if (c.decided(i)) decided3 += t == FaceType::Valence3, decided5 += t == FaceType::Valence5;
  }
  if (decided3 + decided5 > 0) return decided3 >= decided5 ? 3 : 5;
  return votes3 + votes5 == 0 ? 0 : votes3 >= votes5 ? 3 : 5;
}

// One line per stretch of constant valence (its decided faces' majority once wiggles are
// cancelled), joined at the turning points.
void trace(InnerLines &il, Index start, int start_side, bool closed) {
  SingularityGraph &graph = il.graph;
  Chain c = follow_chain(il, start, start_side);
  const int64_t closing_point = closed ? open_at_turn(il, c) : -1;
  closed = closed && closing_point < 0;
  const size_t m = c.faces.size();
  const std::vector<Turn> turns = chain_turns(il, c);
  int64_t prev_end = closing_point;
  if (!closed && closing_point < 0) prev_end = end_point(il, start, start_side, c.cross.front());
  size_t begin = 0;
  for (size_t s = 0; s <= turns.size(); ++s) {
    const size_t stop = s < turns.size() ? turns[s].last + 1 : m;
    GraphLine line;
    line.kind = LineKind::Inner;
    for (size_t i = begin; i < stop; ++i) line.polyline.push_back(c.cross[i]);
    line.valence = stretch_valence(il, c, begin, stop);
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
        line.end[1] = closing_point >= 0 ? closing_point : end_point(il, c.faces.back(), c.side, c.cross.back());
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
}

}  // namespace

void build_inner_lines(const TetMesh &mesh, const FrameField &field, const FaceSingularities &fs,
                       SingularityGraph &graph, const Progress &progress) {
  const Index nt = mesh.num_tets();
  InnerLines il{mesh, field, fs, graph, std::vector<int8_t>(size_t(nt), 0), {}, {}, {}, {}};
  for (Index t = 0; t < nt; ++t)
    for (Index f : mesh.tet_faces[t]) il.count[t] = int8_t(il.count[t] + (singular(fs, f) ? 1 : 0));
  for (Index t = 0; t < nt; ++t)
    if (il.count[t] > 0) graph.singular_tets.push_back(t);
  progress.report(0.3, "singular tets");
  find_singular_points(il);
  mark_point_faces(il);
  // Open chains first (from each end), then what is left is closed loops.
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (!singular(fs, f) || il.visited[f]) continue;
    if (il.side_is_end(f, 0)) trace(il, f, 0, false);
    else if (il.side_is_end(f, 1)) trace(il, f, 1, false);
  }
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (singular(fs, f) && !il.visited[f]) trace(il, f, 0, true);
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
