#include "blocks/hexing/raise_worst_hexes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "blocks/structure/hex_topology.h"
#include "blocks/structure/node_hexes.h"

namespace hb {

namespace {

// The compass of the search: the 6 axis directions and the 8 cube diagonals, so that a node
// boxed in along the axes (a corner of its worst hex pinned between two others) still finds
// the way out between them.
const double kDiag = 1.0 / std::sqrt(3.0);
const Vec3 kCompass[14] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ(),
                           kDiag * Vec3(1, 1, 1), kDiag * Vec3(1, 1, -1), kDiag * Vec3(1, -1, 1), kDiag * Vec3(1, -1, -1),
                           kDiag * Vec3(-1, 1, 1), kDiag * Vec3(-1, 1, -1), kDiag * Vec3(-1, -1, 1), kDiag * Vec3(-1, -1, -1)};

class WorstHexRaiser {
 public:
  WorstHexRaiser(BlockMeshResult &out, const BoundaryPull &pull)
      : out_(out), pull_(pull), incidence_(out.nodes.size(), out.hexes) {}

  double sj(size_t h) const {
    std::array<Vec3, 8> x;
    for (size_t c = 0; c < 8; ++c) x[c] = out_.nodes[size_t(out_.hexes[h][c])];
    return hex_scaled_jacobian(x);
  }

  double local_min(size_t v) const {
    double mn = std::numeric_limits<double>::max();
    for (Index k = incidence_.start[v]; k < incidence_.start[v + 1]; ++k)
      mn = std::min(mn, sj(size_t(incidence_.hexes[size_t(k)])));
    return mn;
  }

  bool movable(size_t v) const {
    const HexNodeClass c = out_.node_class[v];
    if (is_pinned(out_, v)) return false;
    if (c == HexNodeClass::BlockInterior || c == HexNodeClass::BlockFace) return true;
    Vec3 probe = out_.nodes[v];
    return (c == HexNodeClass::Surface || c == HexNodeClass::Curve) && pull_ && pull_(v, probe);
  }

  // Shortest edge at v and the mean of its edge neighbours.
  void edges_at(size_t v, double &shortest, Vec3 &mean) const {
    shortest = std::numeric_limits<double>::max();
    mean = Vec3::Zero();
    int count = 0;
    for (Index k = incidence_.start[v]; k < incidence_.start[v + 1]; ++k) {
      const auto &hx = out_.hexes[size_t(incidence_.hexes[size_t(k)])];
      for (const auto &e : kHexEdges) {
        const bool first = size_t(hx[size_t(e[0])]) == v, second = size_t(hx[size_t(e[1])]) == v;
        if (!first && !second) continue;
        const Vec3 &w = out_.nodes[size_t(hx[size_t(first ? e[1] : e[0])])];
        shortest = std::min(shortest, (w - out_.nodes[v]).norm());
        mean += w;
        ++count;
      }
    }
    if (count) mean /= double(count);
  }

  // Moves v by step * d when that raises its worst hex above best (updated); false otherwise.
  bool try_move(size_t v, const Vec3 &d, double step, bool on_boundary, double &best) {
    if (d.squaredNorm() == 0) return false;
    const Vec3 old = out_.nodes[v];
    Vec3 candidate = old + step * d;
    if (on_boundary && !pull_(v, candidate)) return false;
    out_.nodes[v] = candidate;
    const double q = local_min(v);
    if (q > best + 1e-9) {
      best = q;
      return true;
    }
    out_.nodes[v] = old;
    return false;
  }

  // Compass search on v's worst hex; true when v moved. The diagonals are tried at a step only
  // when neither an axis nor the way to the neighbours' mean helps: they cost as much again.
  bool search(size_t v) {
    double shortest;
    Vec3 mean;
    edges_at(v, shortest, mean);
    if (!(shortest > 0) || !(shortest < std::numeric_limits<double>::max())) return false;
    const bool on_boundary = out_.node_class[v] == HexNodeClass::Surface || out_.node_class[v] == HexNodeClass::Curve;
    double best = local_min(v);
    bool moved = false;
    for (double step = 0.25 * shortest; step >= shortest / 32.0; step *= 0.5) {
      for (bool improved = true; improved;) {
        improved = false;
        const Vec3 to_mean = mean - out_.nodes[v];
        for (int k = 0; k < 6; ++k) improved |= try_move(v, kCompass[k], step, on_boundary, best);
        if (to_mean.norm() > 0) improved |= try_move(v, to_mean.normalized(), step, on_boundary, best);
        for (int k = 6; k < 14 && !improved; ++k) improved |= try_move(v, kCompass[k], step, on_boundary, best);
        moved |= improved;
      }
    }
    return moved;
  }

  // Whether a node of v's hexes (v too) moved since v was last searched: otherwise the search,
  // which depends on nothing else, would find again that no move raises v's worst hex.
  bool changed_since_searched(size_t v) const {
    if (searched_at_[v] < 0) return true;
    for (Index k = incidence_.start[v]; k < incidence_.start[v + 1]; ++k)
      for (Index u : out_.hexes[size_t(incidence_.hexes[size_t(k)])])
        if (moved_at_[size_t(u)] > searched_at_[v]) return true;
    return false;
  }

  // Passes until one leaves the worst hex below the threshold and the number below it as they
  // were: around a node no move can raise (a cusp of the CAD) the passes stop early.
  int run(double threshold, int passes) {
    moved_at_.assign(out_.nodes.size(), -1);
    searched_at_.assign(out_.nodes.size(), -1);
    int moved = 0;
    double last_min = -1;
    size_t last_below = 0;
    for (int pass = 0; pass < passes; ++pass) {
      std::vector<char> active(out_.nodes.size(), 0);
      double worst = std::numeric_limits<double>::max();
      size_t below = 0;
      for (size_t h = 0; h < out_.hexes.size(); ++h) {
        const double q = sj(h);
        worst = std::min(worst, q);
        if (q >= threshold) continue;
        ++below;
        for (Index v : out_.hexes[h]) active[size_t(v)] = 1;
      }
      if (below == 0 || (pass > 0 && worst < last_min + 1e-4 && below >= last_below)) break;
      last_min = worst, last_below = below;
      int moved_now = 0;
      for (size_t v = 0; v < out_.nodes.size(); ++v) {
        if (!active[v] || !changed_since_searched(v) || !movable(v)) continue;
        searched_at_[v] = clock_++;
        if (search(v)) ++moved_now, moved_at_[v] = clock_++;
      }
      moved += moved_now;
      if (moved_now == 0) break;
    }
    return moved;
  }

 private:
  BlockMeshResult &out_;
  const BoundaryPull &pull_;
  const NodeHexes incidence_;
  long long clock_ = 0;                 // counts searches and moves, in order
  std::vector<long long> moved_at_;     // per node, the clock at its last move (-1: never)
  std::vector<long long> searched_at_;  // per node, the clock at its last search (-1: never)
};

}  // namespace

int raise_worst_hexes(BlockMeshResult &out, double threshold, int passes, const BoundaryPull &pull) {
  return WorstHexRaiser(out, pull).run(threshold, passes);
}

}  // namespace hb
