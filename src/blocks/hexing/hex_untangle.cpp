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

}  // namespace

UntangleReport untangle_hex_mesh(BlockMeshResult &out, int max_rounds) {
  UntangleReport report;
  const size_t nn = out.nodes.size(), nh = out.hexes.size();
  auto sj = [&](size_t h) {
    std::array<Vec3, 8> x;
    for (int c = 0; c < 8; ++c) x[size_t(c)] = out.nodes[size_t(out.hexes[h][size_t(c)])];
    return hex_scaled_jacobian(x);
  };
  // The hexes inverted at the start (they seed the nodes to move) and the worst one.
  std::vector<char> bad(nh, 0);
  double min_before = std::numeric_limits<double>::max();
  for (size_t h = 0; h < nh; ++h) {
    const double q = sj(h);
    bad[h] = q <= 0.0;
    report.inverted_before += bad[h];
    min_before = std::min(min_before, q);
  }
  report.inverted_after = report.inverted_before;
  if (report.inverted_before == 0) return report;

  const NodeHexes incidence(nn, out.hexes);
  const std::vector<Index> &start = incidence.start, &hexes_of = incidence.hexes;
  auto local_min = [&](size_t v) {
    double mn = std::numeric_limits<double>::max();
    for (Index k = start[v]; k < start[v + 1]; ++k) mn = std::min(mn, sj(size_t(hexes_of[size_t(k)])));
    return mn;
  };
  // Shortest hex edge at v and its edge neighbours' mean (the Laplacian direction).
  auto edges_at = [&](size_t v, double &shortest, Vec3 &mean) {
    shortest = std::numeric_limits<double>::max();
    mean = Vec3::Zero();
    int count = 0;
    for (Index k = start[v]; k < start[v + 1]; ++k) {
      const auto &hx = out.hexes[size_t(hexes_of[size_t(k)])];
      for (const auto &e : kHexEdges) {
        Index w = -1;
        if (size_t(hx[size_t(e[0])]) == v) w = hx[size_t(e[1])];
        if (size_t(hx[size_t(e[1])]) == v) w = hx[size_t(e[0])];
        if (w < 0) continue;
        const double len = (out.nodes[size_t(w)] - out.nodes[v]).norm();
        if (len > 0) shortest = std::min(shortest, len);
        mean += out.nodes[size_t(w)];
        ++count;
      }
    }
    if (count) mean /= double(count);
  };

  // The nodes to move: those of inverted hexes; each round that leaves hexes inverted widens
  // the set by one ring of hexes (a node of an inverted hex may be boxed in by its neighbours).
  std::vector<char> active(nn, 0);
  for (size_t h = 0; h < nh; ++h)
    if (bad[h])
      for (Index v : out.hexes[h]) active[size_t(v)] = 1;
  std::vector<char> moved_ever(nn, 0);
  const std::vector<Vec3> original = out.nodes;
  const Vec3 axes[6] = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  // Compass search on node v for the lowest `cost`, along the axes and `descent(v)`.
  auto search = [&](size_t v, double shortest, const auto &cost, const auto &descent) {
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
          const Vec3 old = out.nodes[v];
          out.nodes[v] = old + step * d;
          const double q = cost(v);
          if (q < best - 1e-12 * std::abs(best) - 1e-300) {
            best = q;
            improved = true;
            moved_ever[v] = 1;
          } else {
            out.nodes[v] = old;
          }
        }
      }
    }
  };
  // Untangling cost (Knupp's untangling function): per corner of v's hexes, how far its
  // Jacobian determinant (the volume spanned by its three edges) falls short of beta, a tenth
  // of a cube of v's shortest edge. Linear in v's position for each corner, so the sum is
  // convex in it: a compass search along its descent direction does not stall in a local
  // minimum, as the scaled Jacobian's minimum (not convex, flat once the worst corner moves
  // elsewhere) does.
  double beta = 0;
  auto for_corners = [&](size_t v, const auto &f) {
    for (Index k = start[v]; k < start[v + 1]; ++k) {
      const auto &hx = out.hexes[size_t(hexes_of[size_t(k)])];
      for (int c = 0; c < 8; ++c) {
        const Index q[4] = {hx[size_t(c)], hx[size_t(kHexNeighbour[c][0])], hx[size_t(kHexNeighbour[c][1])],
                            hx[size_t(kHexNeighbour[c][2])]};
        const Vec3 &p0 = out.nodes[size_t(q[0])];
        const Vec3 e1 = out.nodes[size_t(q[1])] - p0, e2 = out.nodes[size_t(q[2])] - p0, e3 = out.nodes[size_t(q[3])] - p0;
        f(q, e1, e2, e3, e1.dot(e2.cross(e3)));
      }
    }
  };
  auto shortfall = [&](size_t v) {
    double f = 0;
    for_corners(v, [&](const Index *, const Vec3 &, const Vec3 &, const Vec3 &, double det) {
      f += std::max(0.0, beta - det);
    });
    return f;
  };
  auto shortfall_descent = [&](size_t v) {
    Vec3 g = Vec3::Zero();  // sum of d(det)/d(x_v) over the corners short of beta
    for_corners(v, [&](const Index *q, const Vec3 &e1, const Vec3 &e2, const Vec3 &e3, double det) {
      if (det >= beta) return;
      const Vec3 d1 = e2.cross(e3), d2 = e3.cross(e1), d3 = e1.cross(e2);
      if (size_t(q[0]) == v) g -= d1 + d2 + d3;
      if (size_t(q[1]) == v) g += d1;
      if (size_t(q[2]) == v) g += d2;
      if (size_t(q[3]) == v) g += d3;
    });
    return g;
  };
  auto worst = [&](size_t v) { return -local_min(v); };  // the polish: raise the worst hex
  auto to_mean = [&](size_t v) {
    double shortest = 0;
    Vec3 mean;
    edges_at(v, shortest, mean);
    return Vec3(mean - out.nodes[v]);
  };

  for (int round = 0; round < max_rounds; ++round) {
    for (size_t v = 0; v < nn; ++v) {
      if (!active[v] || !movable(out.node_class[v])) continue;
      double shortest = 0;
      Vec3 mean;
      edges_at(v, shortest, mean);
      if (!(shortest < std::numeric_limits<double>::max())) continue;
      beta = 0.1 * shortest * shortest * shortest;
      search(v, shortest, shortfall, shortfall_descent);
    }
    int inverted = 0;
    for (size_t h = 0; h < nh; ++h) inverted += sj(h) <= 0.0;
    report.inverted_after = inverted;
    if (inverted == 0) break;
    std::vector<char> next = active;
    for (size_t h = 0; h < nh; ++h) {
      bool touches = false;
      for (Index v : out.hexes[h]) touches = touches || active[size_t(v)];
      if (touches)
        for (Index v : out.hexes[h]) next[size_t(v)] = 1;
    }
    active.swap(next);
  }
  if (report.inverted_after > 0) {
    // Still tangled: whatever moved is undone unless the worst hex got better.
    double mn = std::numeric_limits<double>::max();
    for (size_t h = 0; h < nh; ++h) mn = std::min(mn, sj(h));
    if (!(mn > min_before)) {
      out.nodes = original;
      report.inverted_after = report.inverted_before;
      std::fill(moved_ever.begin(), moved_ever.end(), 0);
    }
  } else {
    // Untangled: the nodes that moved, and their neighbours, raise their worst hex (each move
    // kept only when it does: the minimum, positive now, never falls).
    for (int pass = 0; pass < 2; ++pass)
      for (size_t v = 0; v < nn; ++v) {
        if (!active[v] || !movable(out.node_class[v])) continue;
        double shortest = 0;
        Vec3 mean;
        edges_at(v, shortest, mean);
        if (shortest < std::numeric_limits<double>::max()) search(v, shortest, worst, to_mean);
      }
  }
  for (char m : moved_ever) report.nodes_moved += m;
  return report;
}

double measure_and_untangle(BlockMeshResult &out, const char *what) {
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  const double before = out.min_scaled_jacobian;
  if (before > 0) return before;
  const UntangleReport r = untangle_hex_mesh(out);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  if (std::getenv("HB_DEBUG"))
    std::fprintf(stderr, "untangle %s: %d inverted hexes -> %d, %d nodes moved, SJ min %.4f -> %.4f\n", what,
                 r.inverted_before, r.inverted_after, r.nodes_moved, before, out.min_scaled_jacobian);
  return before;
}

}  // namespace hb
