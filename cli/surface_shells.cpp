// Cavities of a closed surface: its shells (triangles connected through edges) nested inside
// others. TetGen fills every closed region unless given a point inside it (a hole): a box with an
// inner shell would otherwise come out solid. Nesting, not orientation, decides (an inner shell
// facing the wrong way is still a cavity); the orientation only says on which side of a
// triangle the shell's inside is.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "surface.h"

namespace hbcli {
namespace {

using P3 = std::array<double, 3>;

P3 at(const Surface &s, int64_t v) { return {s.xyz[size_t(3 * v)], s.xyz[size_t(3 * v + 1)], s.xyz[size_t(3 * v + 2)]}; }
P3 sub(const P3 &a, const P3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 cross(const P3 &a, const P3 &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const P3 &a, const P3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Shell id per triangle (edge-connected components), ids 0..n-1 in order of first triangle.
std::vector<int> shells(const Surface &s, int &count) {
  const size_t nt = size_t(s.num_triangles());
  std::vector<size_t> parent(nt);
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto root = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<int64_t, int64_t>, size_t> first;
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int64_t a = s.tris[3 * t + size_t(k)], b = s.tris[3 * t + size_t((k + 1) % 3)];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = first.emplace(key, t).first;
      const size_t ra = root(it->second), rb = root(t);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  std::vector<int> id(nt, -1), of_root(nt, -1);
  count = 0;
  for (size_t t = 0; t < nt; ++t) {
    const size_t r = root(t);
    if (of_root[r] < 0) of_root[r] = count++;
    id[t] = of_root[r];
  }
  return id;
}

// Parity of the crossings of a ray from p with the shell's triangles (a direction no axis-aligned
// model meets edge-on).
bool inside(const Surface &s, const std::vector<int> &shell, int which, const P3 &p) {
  const P3 d = {0.5773502691896258, 0.5773502691896258 * 1.0000001, 0.5773502691896258 * 0.9999998};
  bool in = false;
  for (size_t t = 0; t < shell.size(); ++t) {
    if (shell[t] != which) continue;
    const P3 a = at(s, s.tris[3 * t]), b = at(s, s.tris[3 * t + 1]), c = at(s, s.tris[3 * t + 2]);
    const P3 e1 = sub(b, a), e2 = sub(c, a), q = cross(d, e2);
    const double det = dot(e1, q);
    if (std::fabs(det) < 1e-300) continue;
    const P3 r = sub(p, a);
    const double u = dot(r, q) / det;
    if (u < 0 || u > 1) continue;
    const P3 w = cross(r, e1);
    const double v = dot(d, w) / det;
    if (v < 0 || u + v > 1) continue;
    if (dot(e2, w) / det > 0) in = !in;
  }
  return in;
}

}  // namespace

int find_cavities(Surface &s) {
  int n = 0;
  const std::vector<int> shell = shells(s, n);
  if (n < 2) return 0;
  std::vector<size_t> largest(size_t(n), 0);  // per shell, its largest triangle
  std::vector<double> area(size_t(n), -1);
  for (size_t t = 0; t < shell.size(); ++t) {
    const P3 a = at(s, s.tris[3 * t]);
    const P3 nrm = cross(sub(at(s, s.tris[3 * t + 1]), a), sub(at(s, s.tris[3 * t + 2]), a));
    const double ar = 0.5 * std::sqrt(dot(nrm, nrm));
    if (ar > area[size_t(shell[t])]) area[size_t(shell[t])] = ar, largest[size_t(shell[t])] = t;
  }
  int cavities = 0;
  for (int i = 0; i < n; ++i) {
    const size_t t = largest[size_t(i)];
    const P3 a = at(s, s.tris[3 * t]), b = at(s, s.tris[3 * t + 1]), c = at(s, s.tris[3 * t + 2]);
    int depth = 0;
    for (int j = 0; j < n; ++j) depth += j != i && inside(s, shell, j, a);
    if (depth % 2 == 0) continue;
    // A point just off the largest triangle's centroid, on the side inside this shell.
    const P3 g = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    P3 nrm = cross(sub(b, a), sub(c, a));
    const double len = std::sqrt(dot(nrm, nrm)), step = 1e-3 * std::sqrt(area[size_t(i)]);
    for (double side : {1.0, -1.0}) {
      const P3 p = {g[0] + side * step * nrm[0] / len, g[1] + side * step * nrm[1] / len, g[2] + side * step * nrm[2] / len};
      if (!inside(s, shell, i, p)) continue;
      s.holes.insert(s.holes.end(), p.begin(), p.end());
      ++cavities;
      break;
    }
  }
  return cavities;
}

}  // namespace hbcli
