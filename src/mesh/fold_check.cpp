// The check that the tets, once reoriented, tile the domain once: a folded mesh (a node pushed
// across the boundary, a region of inverted tets) passes every per-tet test after reorientation
// but covers part of the domain twice and sticks out of it elsewhere; the later stages then
// fail far from the cause (the blocks cover the wrong parameter volume). Two symptoms, each
// exact for a mesh that does not fold:
//  - an inner face whose two tets lie on the same side of it;
//  - a total tet volume that differs from the volume the boundary surface encloses.
// Near-flat tets (whose side of a face is round-off) are left to the zero-volume rules of
// validate_input.cpp; they are skipped here, and the volume sum covers what they hide.
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

namespace {

// Below this |6V| / (longest edge)^3 the side of a face a tet lies on is not decided.
constexpr double kUndecidedSide = 1e-10;
// Volumes agree to this fraction of the total (sums of ~n round-off errors of ~1e-16).
constexpr double kVolumeTolerance = 1e-8;

// +1 / -1: the side of plane (a, b, c) that p lies on; 0: too close to decide.
int side_of(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &p) {
  const Vec3 u = b - a, v = c - a, w = p - a;
  const double six_v = u.dot(v.cross(w));
  const double l2 = std::max({u.squaredNorm(), v.squaredNorm(), w.squaredNorm(), (c - b).squaredNorm(),
                              (p - b).squaredNorm(), (p - c).squaredNorm()});
  if (!(std::abs(six_v) > kUndecidedSide * l2 * std::sqrt(l2))) return 0;
  return six_v > 0 ? 1 : -1;
}

Index apex(const std::array<Index, 4> &tet, const std::array<Index, 3> &face) {
  for (Index v : tet)
    if (v != face[0] && v != face[1] && v != face[2]) return v;
  return tet[0];
}

[[noreturn]] void fail_fold(const std::string &what, const Vec3 &where) {
  std::ostringstream s;
  s << "the mesh folds over itself: " << what << ", near (" << where.x() << ", " << where.y() << ", " << where.z()
    << "); some tets are inverted (a node moved across a face), so the tets cover part of the domain twice";
  fail(Status::MeshDegenerate, s.str());
}

}  // namespace

void check_folds(const TetMesh &m) {
  const auto &P = m.points;
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const auto &ft = m.face_tets[f];
    if (ft[1] < 0) continue;
    const auto &q = m.faces[f];
    const Vec3 &a = P[size_t(q[0])], &b = P[size_t(q[1])], &c = P[size_t(q[2])];
    const int s0 = side_of(a, b, c, P[size_t(apex(m.tets[size_t(ft[0])], q))]);
    const int s1 = side_of(a, b, c, P[size_t(apex(m.tets[size_t(ft[1])], q))]);
    if (s0 != 0 && s0 == s1)
      fail_fold("tetrahedra " + std::to_string(ft[0]) + " and " + std::to_string(ft[1]) +
                    " lie on the same side of their common face " + node_list({q[0], q[1], q[2]}),
                (a + b + c) / 3.0);
  }
  // Volumes about the first node, which keeps the boundary sum's cancellation small.
  const Vec3 o = P[0];
  double tets = 0, enclosed = 0;
  for (const auto &t : m.tets)
    tets += std::abs((P[size_t(t[1])] - P[size_t(t[0])]).dot((P[size_t(t[2])] - P[size_t(t[0])]).cross(P[size_t(t[3])] - P[size_t(t[0])])));
  for (const auto &t : m.boundary_tris)
    enclosed += (P[size_t(t[0])] - o).dot((P[size_t(t[1])] - o).cross(P[size_t(t[2])] - o));
  if (!(std::abs(tets - enclosed) <= kVolumeTolerance * tets)) {
    std::ostringstream s;
    s << "the tets' volume " << tets / 6 << " differs from the " << enclosed / 6 << " their boundary encloses";
    fail_fold(s.str(), o);
  }
}

}  // namespace detail
}  // namespace hb
