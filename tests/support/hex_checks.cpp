#include "hex_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace hbtest {

int gmsh_corner(int a, int b, int c) {
  static const int bottom[2][2] = {{0, 3}, {1, 2}};  // [a][b]
  return bottom[a][b] + 4 * c;
}

double scaled_jacobian(const std::vector<Vec3> &x, const std::array<Index, 8> &h) {
  double worst = 1e300;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const Vec3 &o = x[h[gmsh_corner(a, b, c)]];
        const Vec3 eu = (x[h[gmsh_corner(1 - a, b, c)]] - o) * (a ? -1.0 : 1.0);
        const Vec3 ev = (x[h[gmsh_corner(a, 1 - b, c)]] - o) * (b ? -1.0 : 1.0);
        const Vec3 ew = (x[h[gmsh_corner(a, b, 1 - c)]] - o) * (c ? -1.0 : 1.0);
        const double d = eu.normalized().dot(ev.normalized().cross(ew.normalized()));
        worst = std::min(worst, d);
      }
  return worst;
}

const int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::array<Index, 4> face_key(const std::array<Index, 8> &h, int f) {
  std::array<Index, 4> k{{h[kHexFaces[f][0]], h[kHexFaces[f][1]], h[kHexFaces[f][2]], h[kHexFaces[f][3]]}};
  std::sort(k.begin(), k.end());
  return k;
}

// Hex volume: 24 tets (centroid, face centre, edge), exact for planar faces, and the same
// face split seen from both sides of an inner face.
double hex_volume(const std::vector<Vec3> &x, const std::array<Index, 8> &h) {
  Vec3 c = Vec3::Zero();
  for (Index v : h) c += x[v];
  c /= 8.0;
  double vol = 0;
  for (const auto &f : kHexFaces) {
    // kHexFaces go clockwise seen from outside: orient each tet positively.
    const Vec3 fc = (x[h[f[0]]] + x[h[f[1]]] + x[h[f[2]]] + x[h[f[3]]]) / 4.0;
    for (int e = 0; e < 4; ++e) {
      const Vec3 &p = x[h[f[e]]], &q = x[h[f[(e + 1) % 4]]];
      vol += (p - c).dot((q - c).cross(fc - c)) / 6.0;
    }
  }
  return vol;
}

double point_triangle_distance(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double den = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * den) + ac * (vc * den))).norm();
}

double relative_volume_error(const std::vector<Vec3> &x, const std::vector<std::array<Index, 8>> &hexes,
                             const hb::TetMesh &mesh) {
  double hex_vol = 0, tet_vol = 0;
  for (const auto &h : hexes) hex_vol += hex_volume(x, h);
  const auto &p = mesh.points;
  for (const auto &t : mesh.tets) tet_vol += (p[t[1]] - p[t[0]]).dot((p[t[2]] - p[t[0]]).cross(p[t[3]] - p[t[0]])) / 6.0;
  return std::abs(hex_vol - tet_vol) / tet_vol;
}

double max_boundary_distance(const std::vector<Vec3> &x, const std::vector<char> &on_boundary,
                             const hb::TetMesh &mesh) {
  double worst = 0;
  for (size_t v = 0; v < x.size(); ++v) {
    if (!on_boundary[v]) continue;
    double d = 1e300;
    for (const auto &t : mesh.boundary_tris)
      d = std::min(d, point_triangle_distance(x[v], mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]));
    worst = std::max(worst, d / mesh.bbox_diagonal);
  }
  return worst;
}

std::string check_block_corners(const std::vector<std::array<Index, 8>> &hexes, const std::vector<int32_t> &hex_block,
                                const std::vector<std::array<Index, 8>> &block_corners) {
  const size_t nb = block_corners.size();
  std::vector<std::map<Index, int>> uses(nb);
  std::vector<std::array<bool, 8>> at_position(nb, std::array<bool, 8>{});
  for (size_t h = 0; h < hexes.size(); ++h) {
    const int32_t b = hex_block[h];
    if (b < 0 || size_t(b) >= nb) return "hex " + std::to_string(h) + " has block id " + std::to_string(b);
    for (int p = 0; p < 8; ++p) {
      ++uses[size_t(b)][hexes[h][size_t(p)]];
      if (hexes[h][size_t(p)] == block_corners[size_t(b)][size_t(p)]) at_position[size_t(b)][size_t(p)] = true;
    }
  }
  for (size_t b = 0; b < nb; ++b) {
    std::vector<Index> once, corners(block_corners[b].begin(), block_corners[b].end());
    for (const auto &kv : uses[b])
      if (kv.second == 1) once.push_back(kv.first);
    std::sort(corners.begin(), corners.end());
    if (once != corners) return "block " + std::to_string(b) + ": its corners are not the nodes of one hex only";
    for (int p = 0; p < 8; ++p)
      if (!at_position[b][size_t(p)])
        return "block " + std::to_string(b) + ": corner " + std::to_string(p) + " is at that position in none of its hexes";
  }
  return "";
}

std::string check_blocks(const std::vector<std::array<Index, 8>> &hexes, const std::vector<int32_t> &hex_block,
                         int num_blocks, const std::vector<std::array<Index, 8>> &block_corners) {
  if (hex_block.size() != hexes.size()) return "one block id per hex expected";
  std::vector<int> per_block(size_t(std::max(num_blocks, 0)), 0);
  for (int32_t b : hex_block) {
    if (b < 0 || b >= num_blocks) return "block id " + std::to_string(b) + " out of range";
    ++per_block[size_t(b)];
  }
  for (size_t b = 0; b < per_block.size(); ++b)
    if (per_block[b] == 0) return "block " + std::to_string(b) + " has no hex";
  if (block_corners.size() != size_t(num_blocks)) return "not one corner set per block";
  return check_block_corners(hexes, hex_block, block_corners);
}

std::string check_conformity(const std::vector<std::array<Index, 8>> &hexes, size_t num_nodes,
                             std::vector<char> &on_boundary) {
  std::map<std::array<Index, 4>, std::vector<std::pair<size_t, int>>> quads;  // (hex, face)
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) quads[face_key(hexes[h], f)].push_back({h, f});
  std::map<std::pair<Index, Index>, int> boundary_edges;
  on_boundary.assign(num_nodes, 0);
  for (const auto &kv : quads) {
    if (kv.second.size() > 2) return "a quad is in " + std::to_string(kv.second.size()) + " hexes";
    if (kv.second.size() == 2) continue;
    const auto &h = hexes[kv.second[0].first];
    const int f = kv.second[0].second;
    for (int e = 0; e < 4; ++e) {
      const Index p = h[size_t(kHexFaces[f][e])], q = h[size_t(kHexFaces[f][(e + 1) % 4])];
      on_boundary[size_t(p)] = 1;
      ++boundary_edges[{std::min(p, q), std::max(p, q)}];
    }
  }
  for (const auto &kv : boundary_edges)
    if (kv.second != 2)
      return "boundary edge (" + std::to_string(kv.first.first) + ", " + std::to_string(kv.first.second) + ") in " +
             std::to_string(kv.second) + " boundary quads";
  return "";
}

HexMeshReport check_hex_mesh(const hb::BlockMeshResult &b, const hb::TetMesh &mesh) {
  HexMeshReport r;
  r.min_sj = b.hexes.empty() ? 0.0 : 1e300;
  for (const auto &hx : b.hexes) {
    const double q = scaled_jacobian(b.nodes, hx);
    r.min_sj = std::min(r.min_sj, q);
    r.mean_sj += q / double(b.hexes.size());
  }
  std::vector<char> on_boundary;
  r.conformity = check_conformity(b.hexes, b.nodes.size(), on_boundary);
  r.blocks = check_blocks(b.hexes, b.hex_block, b.num_blocks, b.block_corners);
  for (size_t v = 0; v < b.nodes.size() && v < b.node_class.size(); ++v)
    if ((on_boundary[v] != 0) != (int(b.node_class[v]) >= int(hb::HexNodeClass::Surface))) ++r.class_mismatches;
  r.volume_error = relative_volume_error(b.nodes, b.hexes, mesh);
  r.boundary_distance = max_boundary_distance(b.nodes, on_boundary, mesh);
  return r;
}

}  // namespace hbtest
