#include "blocks/methods/tet_split/interface_points.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace hb {

namespace {

using Sheet = std::pair<int32_t, int32_t>;  // the two volumes' tags, the smaller first

// The interface faces with their sheet, and per (node, sheet) the area-weighted normal, oriented
// out of the tet of the smaller tag (the sign cancels in the Hermite midpoint; a common
// orientation keeps the sums from cancelling).
struct Sheets {
  std::vector<std::pair<Index, Sheet>> faces;
  std::map<Index, Vec3> face_normal;                 // unit, per interface face
  std::map<std::pair<Index, Sheet>, Vec3> normal_sum;
  std::map<Index, std::vector<Sheet>> edge_sheets;
  std::map<Index, std::vector<Index>> edge_faces;    // the interface faces at each edge
};

// Interface faces meeting at more than this angle meet at a crease (a box inside a box), which
// the smooth surface must not round off: the engine's default feature angle.
const double kCreaseCos = std::cos(30.0 * M_PI / 180.0);

Sheets find_sheets(const TetMesh &mesh) {
  Sheets s;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const auto &ft = mesh.face_tets[size_t(f)];
    if (ft[0] < 0 || ft[1] < 0) continue;
    const int32_t v0 = mesh.tet_volume[size_t(ft[0])], v1 = mesh.tet_volume[size_t(ft[1])];
    if (v0 == v1) continue;
    const Sheet sheet{std::min(v0, v1), std::max(v0, v1)};
    const Index low = v0 < v1 ? ft[0] : ft[1];
    const auto &abc = mesh.faces[size_t(f)];
    const Vec3 &a = mesh.points[size_t(abc[0])], &b = mesh.points[size_t(abc[1])], &c = mesh.points[size_t(abc[2])];
    Vec3 n = (b - a).cross(c - a);  // twice the area
    Vec3 tet_centre = Vec3::Zero();
    for (Index v : mesh.tets[size_t(low)]) tet_centre += mesh.points[size_t(v)] / 4.0;
    if (n.dot((a + b + c) / 3.0 - tet_centre) < 0) n = -n;
    s.faces.push_back({f, sheet});
    s.face_normal[f] = n.normalized();
    for (Index v : abc) s.normal_sum.emplace(std::make_pair(v, sheet), Vec3::Zero()).first->second += n;
    for (Index e : mesh.face_edges[size_t(f)]) {
      auto &sheets = s.edge_sheets[e];
      if (std::find(sheets.begin(), sheets.end(), sheet) == sheets.end()) sheets.push_back(sheet);
      s.edge_faces[e].push_back(f);
    }
  }
  return s;
}

Vec3 unit_normal(const Sheets &s, Index v, const Sheet &sheet) {
  const auto it = s.normal_sum.find({v, sheet});
  const double len = it == s.normal_sum.end() ? 0.0 : it->second.norm();
  return len > 0 ? Vec3(it->second / len) : Vec3::Zero();
}

// Whether the interface is smooth along edge e with the node normals na, nb: its faces there
// meet within the crease angle, and each end's normal is within it of every one of them (an end
// on a crease or a corner has a normal between its sides').
bool smooth_along(const Sheets &s, Index e, const Vec3 &na, const Vec3 &nb) {
  const std::vector<Index> &faces = s.edge_faces.at(e);
  for (size_t i = 0; i < faces.size(); ++i) {
    const Vec3 &n = s.face_normal.at(faces[i]);
    if (std::abs(n.dot(na)) < kCreaseCos || std::abs(n.dot(nb)) < kCreaseCos) return false;
    for (size_t j = i + 1; j < faces.size(); ++j)
      if (std::abs(n.dot(s.face_normal.at(faces[j]))) < kCreaseCos) return false;
  }
  return true;
}

}  // namespace

InterfacePoints interface_points(const TetMesh &mesh, const std::function<bool(Index)> &lifted) {
  InterfacePoints out;
  if (mesh.num_volumes < 2 || mesh.tet_volume.size() != size_t(mesh.num_tets())) return out;
  const Sheets s = find_sheets(mesh);
  std::map<Index, Vec3> lift;  // per lifted edge, its midpoint's move off the chord
  for (const auto &es : s.edge_sheets) {
    const Index e = es.first;
    const Index a = mesh.edges[size_t(e)][0], b = mesh.edges[size_t(e)][1];
    // On the boundary the boundary's lift rules; where sheets meet there is no one surface.
    if (es.second.size() != 1 || mesh.edge_boundary_tris[size_t(e)][0] >= 0 || !lifted(a) || !lifted(b)) continue;
    const Vec3 &pa = mesh.points[size_t(a)], &pb = mesh.points[size_t(b)], ab = pb - pa;
    const Vec3 na = unit_normal(s, a, es.second[0]), nb = unit_normal(s, b, es.second[0]);
    if (!smooth_along(s, e, na, nb)) continue;
    lift[e] = (-ab.dot(na) * na + ab.dot(nb) * nb) / 8.0;
    out.edges.push_back(e);
    out.edge_point.push_back(0.5 * (pa + pb) + lift[e]);
  }
  for (const auto &fs : s.faces) {
    const Index f = fs.first;
    const auto &abc = mesh.faces[size_t(f)];
    if (!lifted(abc[0]) || !lifted(abc[1]) || !lifted(abc[2])) continue;
    Vec3 mean_lift = Vec3::Zero();
    for (Index e : mesh.face_edges[size_t(f)]) {
      const auto it = lift.find(e);
      if (it != lift.end()) mean_lift += it->second / 3.0;
    }
    out.faces.push_back(f);
    out.face_point.push_back((mesh.points[size_t(abc[0])] + mesh.points[size_t(abc[1])] + mesh.points[size_t(abc[2])]) /
                                 3.0 +
                             (4.0 / 3.0) * mean_lift);
  }
  return out;
}

}  // namespace hb
