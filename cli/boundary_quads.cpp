#include "boundary_quads.h"

#include <hexblocks/hexblocks.h>

#include <algorithm>
#include <limits>
#include <map>

namespace hbcli {
namespace {

// A hex's faces in Gmsh node order, each seen from outside a positive hex.
const int kHexFaces[6][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}};

// The surface of the triangle (tris, 3 node ids each, of in) whose centroid is nearest to p;
// 1 without triangles.
int32_t nearest_surface(const TetInput &in, const std::vector<int64_t> &tris, const std::vector<int32_t> &surface,
                        const double p[3]) {
  double best = std::numeric_limits<double>::max();
  int32_t tag = 1;
  for (size_t t = 0; t < surface.size(); ++t) {
    double d2 = 0;
    for (int j = 0; j < 3; ++j) {
      double c = 0;
      for (int i = 0; i < 3; ++i) c += in.xyz[size_t(3 * tris[3 * t + size_t(i)] + j)] / 3.0;
      d2 += (c - p[j]) * (c - p[j]);
    }
    if (d2 < best) {
      best = d2;
      tag = surface[t];
    }
  }
  return tag;
}

void centroid(const double *hex_xyz, const std::array<int64_t, 4> &q, double c[3]) {
  c[0] = c[1] = c[2] = 0;
  for (int64_t v : q)
    for (int j = 0; j < 3; ++j) c[j] += hex_xyz[3 * v + j] / 4.0;
}

struct HexFace {
  int count = 0;
  std::array<int64_t, 4> q;  // in the outward order of the hex of the smaller volume tag
  int32_t volume = 0, other = 0;
};

}  // namespace

SurfaceQuads boundary_quads(const double *hex_xyz, const int64_t *hexes, int64_t num_hexes,
                            const int32_t *node_class, const int32_t *node_entity, const int32_t *hex_volume,
                            const TetInput &input) {
  // Every hex face once, with how many hexes have it and their volumes.
  std::map<std::array<int64_t, 4>, HexFace> faces;
  for (int64_t h = 0; h < num_hexes; ++h)
    for (const auto &f : kHexFaces) {
      std::array<int64_t, 4> q;
      for (int i = 0; i < 4; ++i) q[size_t(i)] = hexes[8 * h + f[i]];
      std::array<int64_t, 4> key = q;
      std::sort(key.begin(), key.end());
      const int32_t volume = hex_volume ? hex_volume[h] : 0;
      HexFace &face = faces[key];
      if (face.count++ == 0) face.q = q, face.volume = face.other = volume;
      else if (volume < face.volume) face.q = q, face.other = face.volume, face.volume = volume;
      else face.other = volume;
    }
  SurfaceQuads out;
  for (const auto &f : faces) {
    if (f.second.count == 2 && f.second.volume != f.second.other) {
      double c[3];
      centroid(hex_xyz, f.second.q, c);
      out.quads.push_back(f.second.q);
      out.surface.push_back(nearest_surface(input, input.inner_tris, input.inner_tri_surface, c));
    }
    if (f.second.count != 1) continue;
    const std::array<int64_t, 4> &q = f.second.q;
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
      double c[3];
      centroid(hex_xyz, q, c);
      surface = nearest_surface(input, input.tris, input.tri_surface, c);
    }
    out.quads.push_back(q);
    out.surface.push_back(surface);
  }
  return out;
}

}  // namespace hbcli
