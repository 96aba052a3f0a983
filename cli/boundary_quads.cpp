#include "boundary_quads.h"

#include <hexblocks/hexblocks.h>

#include <algorithm>
#include <limits>
#include <map>

namespace hbcli {
namespace {

// A hex's faces in Gmsh node order, each seen from outside a positive hex.
const int kHexFaces[6][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}};

// The input surface whose boundary triangle has its centroid nearest to p; 1 without triangles.
int32_t nearest_surface(const TetInput &in, const double p[3]) {
  double best = std::numeric_limits<double>::max();
  int32_t tag = 1;
  for (size_t t = 0; t < in.tri_surface.size(); ++t) {
    double d2 = 0;
    for (int j = 0; j < 3; ++j) {
      double c = 0;
      for (int i = 0; i < 3; ++i) c += in.xyz[size_t(3 * in.tris[3 * t + size_t(i)] + j)] / 3.0;
      d2 += (c - p[j]) * (c - p[j]);
    }
    if (d2 < best) {
      best = d2;
      tag = in.tri_surface[t];
    }
  }
  return tag;
}

}  // namespace

SurfaceQuads boundary_quads(const double *hex_xyz, const int64_t *hexes, int64_t num_hexes,
                            const int32_t *node_class, const int32_t *node_entity, const TetInput &input) {
  // Faces of exactly one hex, in that hex's outward order.
  std::map<std::array<int64_t, 4>, std::pair<int, std::array<int64_t, 4>>> faces;
  for (int64_t h = 0; h < num_hexes; ++h)
    for (const auto &f : kHexFaces) {
      std::array<int64_t, 4> q;
      for (int i = 0; i < 4; ++i) q[size_t(i)] = hexes[8 * h + f[i]];
      std::array<int64_t, 4> key = q;
      std::sort(key.begin(), key.end());
      auto ins = faces.emplace(key, std::make_pair(0, q));
      ins.first->second.first++;
    }
  SurfaceQuads out;
  for (const auto &f : faces) {
    if (f.second.first != 1) continue;
    const std::array<int64_t, 4> &q = f.second.second;
    std::map<int32_t, int> votes;
    if (node_class && node_entity)
      for (int64_t v : q)
        if (node_class[v] == HB_HEX_NODE_SURFACE && node_entity[v] > 0) votes[node_entity[v]]++;
    int32_t surface = 0;
    int most = 0;
    bool tie = false;
    for (const auto &t : votes) {
      if (t.second > most) {
        most = t.second;
        surface = t.first;
        tie = false;
      } else if (t.second == most) {
        tie = true;
      }
    }
    if (surface == 0 || tie) {
      double c[3] = {0, 0, 0};
      for (int64_t v : q)
        for (int j = 0; j < 3; ++j) c[j] += hex_xyz[3 * v + j] / 4.0;
      surface = nearest_surface(input, c);
    }
    out.quads.push_back(q);
    out.surface.push_back(surface);
  }
  return out;
}

}  // namespace hbcli
