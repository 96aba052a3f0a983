#include "hex_quality.h"

#include <cmath>

namespace hbcli {
namespace {

struct V3 { double x, y, z; };
V3 at(const double *xyz, int64_t i) { return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; }
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double det(V3 a, V3 b, V3 c) { return dot(a, cross(b, c)); }

}  // namespace

double hex_scaled_jacobian(const double *xyz, const int64_t *hex) {
  // For each corner, its three neighbours in right-handed order.
  static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                               {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double worst = 1.0;
  for (int c = 0; c < 8; ++c) {
    const V3 p = at(xyz, hex[c]);
    V3 e[3];
    double len[3];
    for (int k = 0; k < 3; ++k) {
      e[k] = sub(at(xyz, hex[nb[c][k]]), p);
      len[k] = std::sqrt(dot(e[k], e[k]));
    }
    const double l = len[0] * len[1] * len[2];
    const double sj = l > 0 ? det(e[0], e[1], e[2]) / l : -1.0;  // a collapsed edge counts as invalid
    if (sj < worst) worst = sj;
  }
  return worst;
}

double hex_volume(const double *xyz, const int64_t *hex) {
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};  // outward
  double v = 0;
  for (const auto &f : faces) {
    V3 q[4], m{0, 0, 0};
    for (int k = 0; k < 4; ++k) {
      q[k] = at(xyz, hex[f[k]]);
      m = {m.x + q[k].x / 4, m.y + q[k].y / 4, m.z + q[k].z / 4};
    }
    for (int k = 0; k < 4; ++k) v += det(m, q[k], q[(k + 1) % 4]);
  }
  return v / 6.0;
}

double tet_volume(const double *xyz, const int64_t *t) {
  const V3 a = at(xyz, t[0]);
  return det(sub(at(xyz, t[1]), a), sub(at(xyz, t[2]), a), sub(at(xyz, t[3]), a)) / 6.0;
}

}  // namespace hbcli
