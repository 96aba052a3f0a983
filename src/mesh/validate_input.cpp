// First step of build_tet_mesh(): reject what later steps cannot handle, with the offending
// element in the message (the user has to find it in their own mesh), and copy the input into
// the TetMesh geometry with every tet positively oriented.
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

std::string node_list(std::initializer_list<Index> nodes) {
  std::ostringstream s;
  s << '(';
  bool first = true;
  for (Index v : nodes) {
    s << (first ? "" : ", ") << v;
    first = false;
  }
  s << ')';
  return s.str();
}

namespace {

// A tet is degenerate when |6V| is below this fraction of (longest edge)^3. Relative to the
// tet's own size so that the test is scale-invariant (meshes in metres, micrometres or
// light-years behave alike); 1e-12 leaves ~4 digits above double rounding of the determinant.
constexpr double kDegenerateRelativeVolume = 1e-12;

enum : int8_t { kPositive = 1, kNegative = -1, kFlat = 0 };

int8_t orientation(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &d, double *rel) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double six_v = u.dot(v.cross(w));
  double l2 = std::max({u.squaredNorm(), v.squaredNorm(), w.squaredNorm(), (c - b).squaredNorm(),
                        (d - b).squaredNorm(), (d - c).squaredNorm()});
  const double l3 = l2 * std::sqrt(l2);
  *rel = l3 > 0 ? std::abs(six_v) / l3 : 0.0;
  if (!(l3 > 0) || !(std::abs(six_v) > kDegenerateRelativeVolume * l3)) return kFlat;
  return six_v > 0 ? kPositive : kNegative;
}

}  // namespace

void validate_and_copy(const MeshInput &in, TetMesh &m, int threads) {
  if (in.xyz.size() % 3 != 0)
    fail(Status::InvalidArgument,
         "node coordinates: " + std::to_string(in.xyz.size()) + " values, not a multiple of 3");
  if (in.tets.size() % 4 != 0)
    fail(Status::InvalidArgument,
         "tetrahedra: " + std::to_string(in.tets.size()) + " node indices, not a multiple of 4");
  const int64_t nn = in.num_nodes(), nt = in.num_tets();
  if (nn == 0 || nt == 0)
    fail(Status::MeshEmpty, "the mesh has " + std::to_string(nn) + " nodes and " +
                                std::to_string(nt) + " tetrahedra");
  constexpr int64_t kMax = std::numeric_limits<Index>::max();
  if (nn > kMax) fail(Status::InvalidArgument, std::to_string(nn) + " nodes: more than 2^31-1");
  if (nt > kMax) fail(Status::InvalidArgument, std::to_string(nt) + " tetrahedra: more than 2^31-1");

  m.points.resize(size_t(nn));
  for (int64_t i = 0; i < nn; ++i) {
    const double *p = &in.xyz[size_t(3 * i)];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      std::ostringstream s;
      s << "node " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", " << p[2]
        << ")";
      fail(Status::MeshNonFinite, s.str());
    }
    m.points[size_t(i)] = Vec3(p[0], p[1], p[2]);
  }

  m.tets.resize(size_t(nt));
  std::vector<char> used(size_t(nn), 0);
  for (int64_t t = 0; t < nt; ++t) {
    std::array<Index, 4> tet;
    for (int k = 0; k < 4; ++k) {
      const int64_t v = in.tets[size_t(4 * t + k)];
      if (v < 0 || v >= nn)
        fail(Status::MeshIndex, "tetrahedron " + std::to_string(t) + " refers to node " +
                                    std::to_string(v) + " (valid: 0.." + std::to_string(nn - 1) +
                                    ")");
      tet[size_t(k)] = Index(v);
    }
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (tet[size_t(a)] == tet[size_t(b)])
          fail(Status::MeshDegenerate, "tetrahedron " + std::to_string(t) + " " +
                                           node_list({tet[0], tet[1], tet[2], tet[3]}) +
                                           " repeats node " + std::to_string(tet[size_t(a)]));
    for (Index v : tet) used[size_t(v)] = 1;
    m.tets[size_t(t)] = tet;
  }
  Index unused = 0;
  for (char u : used) unused += u ? 0 : 1;
  m.num_unused_nodes = unused;

  // The orientation test is the only per-tet floating-point work here: parallel, then a serial
  // scan so that the reported tet is the first bad one whatever the thread count.
  std::vector<int8_t> sign(static_cast<size_t>(nt));
  std::vector<double> rel(static_cast<size_t>(nt));
  const auto &P = m.points;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t t = 0; t < nt; ++t) {
    const auto &q = m.tets[size_t(t)];
    sign[size_t(t)] = orientation(P[q[0]], P[q[1]], P[q[2]], P[q[3]], &rel[size_t(t)]);
  }
  Index reoriented = 0;
  std::vector<Index> flat;
  for (int64_t t = 0; t < nt; ++t) {
    auto &q = m.tets[size_t(t)];
    if (sign[size_t(t)] == kFlat) flat.push_back(Index(t));
    if (sign[size_t(t)] == kNegative) {
      std::swap(q[0], q[1]);  // an odd permutation flips the sign of the volume
      ++reoriented;
    }
  }
  m.num_reoriented = reoriented;
  if (!flat.empty())
    remove_boundary_slivers(m, flat, [&](Index t) {
      const auto &q = m.tets[size_t(t)];
      std::ostringstream s;
      s << "tetrahedron " << t << " " << node_list({q[0], q[1], q[2], q[3]})
        << " has zero volume (|6V| / longest edge^3 = " << rel[size_t(t)] << ")";
      return s.str();
    });
}

}  // namespace detail
}  // namespace hb
