#include "blocks/methods/graph_cells/graph_cell_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "blocks/hexing/faceting_gap.h"
#include "blocks/hexing/sweep_projector.h"
#include "blocks/structure/hex_topology.h"
#include "core/error.h"

namespace hb {

namespace {

// Volume of a hex with its faces split at their centres (24 triangles about the centroid).
double hex_volume(const std::vector<Vec3> &x, const std::array<Index, 8> &h) {
  Vec3 o = Vec3::Zero();
  for (Index v : h) o += x[size_t(v)] / 8.0;
  double vol = 0;
  for (const auto &f : kHexFaces) {
    Vec3 m = Vec3::Zero();
    for (int k = 0; k < 4; ++k) m += x[size_t(h[size_t(f[k])])] / 4.0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 a = x[size_t(h[size_t(f[k])])] - o, b = x[size_t(h[size_t(f[(k + 1) % 4])])] - o;
      vol += (m - o).dot(a.cross(b)) / 6.0;  // faces counter-clockwise seen from outside
    }
  }
  return vol;
}

// Area of the hex faces no other hex shares, each split along its 0-2 diagonal.
double boundary_quad_area(const BlockMeshResult &out) {
  std::map<std::array<Index, 4>, std::pair<int, std::array<Index, 4>>> faces;
  for (const auto &h : out.hexes)
    for (const auto &f : kHexFaces) {
      std::array<Index, 4> q{}, key{};
      for (size_t k = 0; k < 4; ++k) q[k] = key[k] = h[size_t(f[k])];
      std::sort(key.begin(), key.end());
      auto &e = faces[key];
      if (e.first++ == 0) e.second = q;
    }
  double area = 0;
  for (const auto &kv : faces) {
    if (kv.second.first != 1) continue;
    const auto &q = kv.second.second;
    const auto x = [&](size_t k) { return out.nodes[size_t(q[k])]; };
    area += 0.5 * ((x(1) - x(0)).cross(x(2) - x(0)).norm() + (x(2) - x(0)).cross(x(3) - x(0)).norm());
  }
  return area;
}

}  // namespace

void graph_cells_not_implemented(const std::string &why) {
  fail(Status::NotImplemented, "blocks from the singularity graph's cells: " + why);
}

// The faceting of curved boundaries by the quads is added back to the hexes' volume
// (faceting_gap.h): without the curvature bound (intervals_per_turn 0) and with a coarse hex
// size it exceeds any fixed share (6.7% on the sphere at hex size R / 2.5). The bound leaves
// room for what that estimate misses (2.5% on the sphere at h = R / 5 without it, falling as
// h^2).
void check_cells_are_domain(const TetMesh &mesh, const BlockMeshResult &out) {
  double boundary_area = 0;
  for (const auto &t : mesh.boundary_tris)
    boundary_area += 0.5 * (mesh.points[size_t(t[1])] - mesh.points[size_t(t[0])])
                               .cross(mesh.points[size_t(t[2])] - mesh.points[size_t(t[0])])
                               .norm();
  const double quad_area = boundary_quad_area(out);
  if (!(std::abs(quad_area - boundary_area) < 0.05 * boundary_area))
    graph_cells_not_implemented("the " + std::to_string(out.num_boundary_block_faces) + " boundary 4-cycles cover " +
                                std::to_string(quad_area) + " of the boundary's area " + std::to_string(boundary_area));
  double tet_volume = 0, hex_vol = 0;
  for (const auto &t : mesh.tets) {
    const Vec3 &o = mesh.points[size_t(t[0])];
    tet_volume +=
        (mesh.points[size_t(t[1])] - o).cross(mesh.points[size_t(t[2])] - o).dot(mesh.points[size_t(t[3])] - o) / 6.0;
  }
  for (const auto &h : out.hexes) hex_vol += hex_volume(out.nodes, h);
  std::vector<Index> all_tris(mesh.boundary_tris.size());
  std::iota(all_tris.begin(), all_tris.end(), 0);
  hex_vol += faceting_gap_volume(out.nodes, out.node_class, out.hexes, SideProjector(mesh, all_tris));
  if (!(std::abs(hex_vol - tet_volume) < 0.05 * tet_volume))
    graph_cells_not_implemented("the " + std::to_string(out.num_blocks) + " cells hold " + std::to_string(hex_vol) +
                                " of the domain's volume " + std::to_string(tet_volume));
}

}  // namespace hb
