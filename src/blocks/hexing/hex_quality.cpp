#include "blocks/hexing/hex_quality.h"

#include <algorithm>
#include <limits>

#include "blocks/structure/blocks_error.h"
#include "blocks/structure/hex_topology.h"
#include "blocks/hexing/hex_untangle.h"
#include "blocks/structure/node_hexes.h"
#include "core/error.h"

namespace hb {

double hex_scaled_jacobian(const std::array<Vec3, 8> &x) {
  double worst = std::numeric_limits<double>::max();
  for (int c = 0; c < 8; ++c) {
    Mat3 m;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = x[kHexNeighbour[c][k]] - x[c];
      const double len = e.norm();
      if (!(len > 0)) return -1.0;  // collapsed edge: as bad as it gets
      m.col(k) = e / len;
    }
    worst = std::min(worst, m.determinant());
  }
  return worst;
}

namespace {

std::array<Vec3, 8> corners(const BlockMeshResult &out, size_t h) {
  std::array<Vec3, 8> x;
  for (int c = 0; c < 8; ++c) x[c] = out.nodes[out.hexes[h][c]];
  return x;
}

}  // namespace

void hex_quality(const BlockMeshResult &out, double &min_sj, double &mean_sj) {
  min_sj = out.hexes.empty() ? 0.0 : std::numeric_limits<double>::max();
  double sum = 0;
  for (size_t h = 0; h < out.hexes.size(); ++h) {
    const double q = hex_scaled_jacobian(corners(out, h));
    min_sj = std::min(min_sj, q);
    sum += q;
  }
  mean_sj = out.hexes.empty() ? 0.0 : sum / double(out.hexes.size());
}

void smooth_hex_mesh(BlockMeshResult &out, int iterations, const BoundaryPull &pull) {
  const size_t nn = out.nodes.size();
  // Node -> hexes and node -> edge neighbours (from the hexes' 12 edges).
  const NodeHexes incidence(nn, out.hexes);
  const std::vector<Index> &start = incidence.start, &hexes_of = incidence.hexes;
  std::vector<std::vector<Index>> nbr(nn);
  for (const auto &h : out.hexes)
    for (const auto &e : kHexEdges) {
      nbr[size_t(h[e[0]])].push_back(h[e[1]]);
      nbr[size_t(h[e[1]])].push_back(h[e[0]]);
    }
  for (auto &l : nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  auto local = [&](size_t v, double &mn, double &sum) {
    mn = std::numeric_limits<double>::max();
    sum = 0;
    for (Index k = start[v]; k < start[v + 1]; ++k) {
      const double q = hex_scaled_jacobian(corners(out, size_t(hexes_of[size_t(k)])));
      mn = std::min(mn, q);
      sum += q;
    }
  };
  for (int it = 0; it < iterations; ++it) {
    size_t moved = 0;
    for (size_t v = 0; v < nn; ++v) {
      const HexNodeClass c = out.node_class[v];
      if (is_pinned(out, v)) continue;
      const bool inside = c == HexNodeClass::BlockInterior || c == HexNodeClass::BlockFace;
      if (!inside && !(pull && c == HexNodeClass::Surface)) continue;
      Vec3 target = Vec3::Zero();
      int count = 0;
      for (Index w : nbr[v])
        if (inside || int(out.node_class[size_t(w)]) >= int(HexNodeClass::Surface)) {
          target += out.nodes[size_t(w)];
          ++count;
        }
      target /= double(count);
      if (!inside && !pull(v, target)) continue;
      const Vec3 old = out.nodes[v];
      if ((target - old).squaredNorm() < 1e-24) continue;
      double mn0, s0, mn1, s1;
      local(v, mn0, s0);
      out.nodes[v] = target;
      local(v, mn1, s1);
      if (mn1 < mn0 || s1 < s0) out.nodes[v] = old;
      else ++moved;
    }
    if (moved == 0) break;
  }
}

void smooth_and_measure(BlockMeshResult &out, int iterations, const std::string &what, const BoundaryPull &pull) {
  out.min_scaled_jacobian_unsmoothed = measure_and_untangle(out);
  smooth_hex_mesh(out, iterations, pull);
  hex_quality(out, out.min_scaled_jacobian, out.mean_scaled_jacobian);
  if (!(out.min_scaled_jacobian > 0))
    reject_blocks("mesh_blocks: the " + what + " has inverted hexes (minimum scaled Jacobian " +
                      std::to_string(out.min_scaled_jacobian) + ")",
                  out);
}

}  // namespace hb
