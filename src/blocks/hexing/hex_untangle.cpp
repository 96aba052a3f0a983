#include "blocks/hexing/hex_untangle.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "blocks/hexing/hex_quality.h"
#include "blocks/structure/hex_topology.h"
#include "blocks/structure/node_hexes.h"

namespace hb {

namespace {

bool movable(HexNodeClass c) { return c == HexNodeClass::BlockInterior || c == HexNodeClass::BlockFace; }

// The state of one untangling: the mesh, its hexes around each node, the nodes to move, which
// moved, and beta of the untangling cost.
struct Untangler {
  BlockMeshResult &out;
  NodeHexes incidence;
  std::vector<char> active, moved_ever;
  double beta = 0;

  explicit Untangler(BlockMeshResult &mesh) : out(mesh), incidence(mesh.nodes.size(), mesh.hexes) {}
};

double hex_sj(const BlockMeshResult &out, size_t h) {
  std::array<Vec3, 8> x;
  for (int c = 0; c < 8; ++c) x[size_t(c)] = out.nodes[size_t(out.hexes[h][size_t(c)])];
  return hex_scaled_jacobian(x);
}

double local_min(const Untangler &u, size_t v) {
  double mn = std::numeric_limits<double>::max();
  for (Index k = u.incidence.start[v]; k < u.incidence.start[v + 1]; ++k)
    mn = std::min(mn, hex_sj(u.out, size_t(u.incidence.hexes[size_t(k)])));
  return mn;
}

// Shortest hex edge at v and its edge neighbours' mean (the Laplacian direction).
void edges_at(const Untangler &u, size_t v, double &shortest, Vec3 &mean) {
  shortest = std::numeric_limits<double>::max();
  mean = Vec3::Zero();
  int count = 0;
  for (Index k = u.incidence.start[v]; k < u.incidence.start[v + 1]; ++k) {
    const auto &hx = u.out.hexes[size_t(u.incidence.hexes[size_t(k)])];
    for (const auto &e : kHexEdges) {
      Index w = -1;
      if (size_t(hx[size_t(e[0])]) == v) w = hx[size_t(e[1])];
      if (size_t(hx[size_t(e[1])]) == v) w = hx[size_t(e[0])];
      if (w < 0) continue;
      const double len = (u.out.nodes[size_t(w)] - u.out.nodes[v]).norm();
      if (len > 0) shortest = std::min(shortest, len);
      mean += u.out.nodes[size_t(w)];
      ++count;
    }
  }
  if (count) mean /= double(count);
}

// Compass search on node v for the lowest `cost`, along the axes and `descent(v)`.
template <class Cost, class Descent>
void compass_search(Untangler &u, size_t v, double shortest, const Cost &cost, const Descent &descent) {
  static const Vec3 axes[6] = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  double best = cost(v);
  for (double step = 0.25 * shortest; step >= shortest / 64.0; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      const Vec3 g = descent(v);
      Vec3 dirs[7];
      for (int d = 0; d < 6; ++d) dirs[d] = axes[d];
      dirs[6] = g.norm() > 0 ? Vec3(g.normalized()) : Vec3::Zero();
      for (const Vec3 &d : dirs) {
        if (d.squaredNorm() == 0) continue;
        const Vec3 old = u.out.nodes[v];
        u.out.nodes[v] = old + step * d;
        const double q = cost(v);
        if (q < best - 1e-12 * std::abs(best) - 1e-300) {
          best = q;
          improved = true;
          u.moved_ever[v] = 1;
        } else {
          u.out.nodes[v] = old;
        }
      }
    }
  }
}

// Untangling cost (Knupp's untangling function): per corner of v's hexes, how far its Jacobian
// determinant (the volume spanned by its three edges) falls short of beta, a tenth of a cube of
// v's shortest edge. Linear in v's position for each corner, so the sum is convex in it: a
// compass search along its descent direction does not stall in a local minimum, as the scaled
// Jacobian's minimum (not convex, flat once the worst corner moves elsewhere) does.
template <class F>
void for_corners(const Untangler &u, size_t v, const F &f) {
  for (Index k = u.incidence.start[v]; k < u.incidence.start[v + 1]; ++k) {
    const auto &hx = u.out.hexes[size_t(u.incidence.hexes[size_t(k)])];
    for (int c = 0; c < 8; ++c) {
      const Index q[4] = {hx[size_t(c)], hx[size_t(kHexNeighbour[c][0])], hx[size_t(kHexNeighbour[c][1])],
                          hx[size_t(kHexNeighbour[c][2])]};
      const Vec3 &p0 = u.out.nodes[size_t(q[0])];
      const Vec3 e1 = u.out.nodes[size_t(q[1])] - p0, e2 = u.out.nodes[size_t(q[2])] - p0,
                 e3 = u.out.nodes[size_t(q[3])] - p0;
      f(q, e1, e2, e3, e1.dot(e2.cross(e3)));
    }
  }
}

double shortfall(const Untangler &u, size_t v) {
  double f = 0;
  for_corners(u, v, [&](const Index *, const Vec3 &, const Vec3 &, const Vec3 &, double det) {
    f += std::max(0.0, u.beta - det);
  });
  return f;
}

Vec3 shortfall_descent(const Untangler &u, size_t v) {
  Vec3 g = Vec3::Zero();  // sum of d(det)/d(x_v) over the corners short of beta
  for_corners(u, v, [&](const Index *q, const Vec3 &e1, const Vec3 &e2, const Vec3 &e3, double det) {
    if (det >= u.beta) return;
    const Vec3 d1 = e2.cross(e3), d2 = e3.cross(e1), d3 = e1.cross(e2);
    if (size_t(q[0]) == v) g -= d1 + d2 + d3;
    if (size_t(q[1]) == v) g += d1;
    if (size_t(q[2]) == v) g += d2;
    if (size_t(q[3]) == v) g += d3;
  });
  return g;
}

int count_inverted(const BlockMeshResult &out) {
  int inverted = 0;
  for (size_t h = 0; h < out.hexes.size(); ++h) inverted += hex_sj(out, h) <= 0.0;
  return inverted;
}

// Rounds of the untangling cost's search over the active nodes; each round that leaves hexes
// inverted widens the set by one ring of hexes (a node of an inverted hex may be boxed in by
// its neighbours). Returns the hexes still inverted.
int untangle_rounds(Untangler &u, int max_rounds, int inverted) {
  BlockMeshResult &out = u.out;
  for (int round = 0; round < max_rounds; ++round) {
    for (size_t v = 0; v < out.nodes.size(); ++v) {
      if (!u.active[v] || !movable(out.node_class[v]) || is_pinned(out, v)) continue;
      double shortest = 0;
      Vec3 mean;
      edges_at(u, v, shortest, mean);
      if (!(shortest < std::numeric_limits<double>::max())) continue;
      u.beta = 0.1 * shortest * shortest * shortest;
      compass_search(u, v, shortest, [&](size_t w) { return shortfall(u, w); },
                     [&](size_t w) { return shortfall_descent(u, w); });
    }
    inverted = count_inverted(out);
    if (inverted == 0) break;
    std::vector<char> next = u.active;
    for (const auto &hex : out.hexes) {
      bool touches = false;
      for (Index v : hex) touches = touches || u.active[size_t(v)];
      if (touches)
        for (Index v : hex) next[size_t(v)] = 1;
    }
    u.active.swap(next);
  }
  return inverted;
}

// Untangled: the nodes that moved, and their neighbours, raise their worst hex (each move kept
// only when it does: the minimum, positive now, never falls).
void polish(Untangler &u) {
  auto worst = [&](size_t v) { return -local_min(u, v); };
  auto to_mean = [&](size_t v) {
    double shortest = 0;
    Vec3 mean;
    edges_at(u, v, shortest, mean);
    return Vec3(mean - u.out.nodes[v]);
  };
  for (int pass = 0; pass < 2; ++pass)
    for (size_t v = 0; v < u.out.nodes.size(); ++v) {
      if (!u.active[v] || !movable(u.out.node_class[v]) || is_pinned(u.out, v)) continue;
      double shortest = 0;
      Vec3 mean;
      edges_at(u, v, shortest, mean);
      if (shortest < std::numeric_limits<double>::max()) compass_search(u, v, shortest, worst, to_mean);
    }
}

}  // namespace

UntangleReport untangle_hex_mesh(BlockMeshResult &out, int max_rounds) {
  UntangleReport report;
  const size_t nn = out.nodes.size(), nh = out.hexes.size();
  // The hexes inverted at the start (they seed the nodes to move) and the worst one.
  std::vector<char> bad(nh, 0);
  double min_before = std::numeric_limits<double>::max();
  for (size_t h = 0; h < nh; ++h) {
    const double q = hex_sj(out, h);
    bad[h] = q <= 0.0;
    report.inverted_before += bad[h];
    min_before = std::min(min_before, q);
  }
  report.inverted_after = report.inverted_before;
  if (report.inverted_before == 0) return report;

  Untangler u(out);
  u.active.assign(nn, 0);
  for (size_t h = 0; h < nh; ++h)
    if (bad[h])
      for (Index v : out.hexes[h]) u.active[size_t(v)] = 1;
  u.moved_ever.assign(nn, 0);
  const std::vector<Vec3> original = out.nodes;
  report.inverted_after = untangle_rounds(u, max_rounds, report.inverted_after);
  if (report.inverted_after > 0) {
    // Still tangled: whatever moved is undone unless the worst hex got better.
    double mn = std::numeric_limits<double>::max();
    for (size_t h = 0; h < nh; ++h) mn = std::min(mn, hex_sj(out, h));
    if (!(mn > min_before)) {
      out.nodes = original;
      report.inverted_after = report.inverted_before;
      std::fill(u.moved_ever.begin(), u.moved_ever.end(), 0);
    }
  } else {
    polish(u);
  }
  for (char m : u.moved_ever) report.nodes_moved += m;
  return report;
}

double measure_and_untangle(BlockMeshResult &out) {
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  const double before = out.min_scaled_jacobian;
  if (before > 0) return before;
  (void)untangle_hex_mesh(out);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  return before;
}

}  // namespace hb
