#include "blocks/methods/polycube/param_untangle.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "blocks/methods/polycube/foldover_free_map.h"

namespace hb {

namespace {

double param_volume(const std::vector<Vec3> &uvw, const std::array<Index, 4> &t) {
  Mat3 j;
  for (int c = 0; c < 3; ++c) j.col(c) = uvw[size_t(t[size_t(c + 1)])] - uvw[size_t(t[0])];
  return j.determinant() / 6.0;
}

}  // namespace

Index untangle_param_map(const TetMesh &mesh, const std::vector<int> &tri_axis, std::vector<Vec3> &uvw,
                         int max_rounds) {
  const size_t n = size_t(mesh.num_nodes()), nt = mesh.tets.size();
  std::vector<double> target(nt), volume(nt);
  for (size_t t = 0; t < nt; ++t) {
    Mat3 j;
    for (int c = 0; c < 3; ++c) j.col(c) = mesh.points[size_t(mesh.tets[t][size_t(c + 1)])] - mesh.points[size_t(mesh.tets[t][0])];
    volume[t] = j.determinant() / 6.0;
    target[t] = 0.02 * volume[t];
  }
  auto folded = [&](size_t t) { return !(param_volume(uvw, mesh.tets[t]) > 1e-8 * volume[t]); };

  // free[v][d]: v may move along axis d, which no chart at v is flattened along.
  const std::vector<std::array<char, 3>> free = polycube_free_coordinates(mesh, tri_axis);
  std::vector<std::vector<Index>> node_tets(n);
  for (size_t t = 0; t < nt; ++t)
    for (Index v : mesh.tets[t]) node_tets[size_t(v)].push_back(Index(t));

  // The untangling function at node v: sum over its tets of max(0, target - volume). Each
  // volume is linear in v's position, so the function is convex and piecewise linear in it.
  auto shortfall = [&](size_t v) {
    double f = 0;
    for (Index t : node_tets[v]) f += std::max(0.0, target[size_t(t)] - param_volume(uvw, mesh.tets[size_t(t)]));
    return f;
  };

  std::vector<char> region(n, 0);
  Index bad = 0;
  for (int round = 0; round <= max_rounds; ++round) {
    bad = 0;
    std::vector<char> seed(n, 0);
    for (size_t t = 0; t < nt; ++t)
      if (folded(t)) {
        ++bad;
        for (Index v : mesh.tets[t]) seed[size_t(v)] = 1;
      }
    if (bad == 0 || round == max_rounds) break;
    for (size_t v = 0; v < n; ++v) region[v] |= seed[v];
    if (round % 2 == 1) {  // widen by one ring of tets: a node may be boxed in by its neighbours
      std::vector<char> wider = region;
      for (size_t t = 0; t < nt; ++t) {
        bool touches = false;
        for (Index v : mesh.tets[t]) touches = touches || region[size_t(v)];
        if (touches)
          for (Index v : mesh.tets[t]) wider[size_t(v)] = 1;
      }
      region.swap(wider);
    }
    for (size_t v = 0; v < n; ++v) {
      if (!region[v] || !(free[v][0] || free[v][1] || free[v][2]) || node_tets[v].empty()) continue;
      double reach = 0;
      int edges = 0;
      for (Index t : node_tets[v])
        for (Index w : mesh.tets[size_t(t)])
          if (size_t(w) != v) reach += (uvw[size_t(w)] - uvw[v]).norm(), ++edges;
      double step = 0.5 * reach / std::max(1, edges);
      const double last = step / 256;
      double f = shortfall(v);
      while (f > 0 && step >= last) {
        // The function is not smooth: along the axes alone the search stalls at a kink, so
        // the 26 directions to the neighbours of a cube cell, and the steepest descent of the
        // tets that fall short, are tried too; all restricted to the node's free axes.
        std::vector<Vec3> dirs;
        Vec3 descent = Vec3::Zero();
        for (Index t : node_tets[v]) {
          const auto &tet = mesh.tets[size_t(t)];
          if (!(param_volume(uvw, tet) < target[size_t(t)])) continue;
          // The volume is linear in the node's position: its gradient by exact differences.
          const Vec3 keep = uvw[v];
          const double v0 = param_volume(uvw, tet);
          Vec3 g;
          for (int k = 0; k < 3; ++k) {
            uvw[v][k] += step;
            g[k] = (param_volume(uvw, tet) - v0) / step;
            uvw[v] = keep;
          }
          descent += g;
        }
        for (int d = 0; d < 3; ++d)
          if (!free[v][size_t(d)]) descent[d] = 0;
        if (descent.norm() > 0) dirs.push_back(descent.normalized());
        for (int i = 0; i < 27; ++i) {
          const Vec3 d(i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
          bool ok = d.squaredNorm() > 0;
          for (int k = 0; k < 3; ++k) ok = ok && (free[v][size_t(k)] || d[k] == 0);
          if (ok) dirs.push_back(d.normalized());
        }
        bool moved = false, changed = false;
        for (const Vec3 &d : dirs) {
          const Vec3 keep = uvw[v];
          uvw[v] += step * d;
          changed = changed || uvw[v] != keep;
          const double g = shortfall(v);
          if (g < f) {
            f = g;
            moved = true;
            break;
          }
          uvw[v] = keep;
        }
        // A step that moves the node nowhere (0 when its neighbours share its position, or
        // below the spacing of doubles there) stays so when halved: the search ends.
        if (!changed) break;
        if (!moved) step /= 2;
      }
    }
  }
  return bad;
}

}  // namespace hb
