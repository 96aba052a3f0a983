#include "blocks/hexing/structure_boundary.h"

#include <algorithm>
#include <map>
#include <set>

#include "blocks/hexing/structure_intervals.h"
#include "blocks/planar/arc_length.h"

namespace hb {

namespace {

std::array<Index, 2> edge_key(Index a, Index b) { return a < b ? std::array<Index, 2>{a, b} : std::array<Index, 2>{b, a}; }

Vec3 path_middle(const BlockStructure &s, const std::array<Index, 2> &key) { return by_arc_length(s.edge_path(key), 2)[1]; }

// The block faces (corners in cyclic order) that exactly one block has.
std::vector<std::array<Index, 4>> single_block_faces(const BlockStructure &s) {
  std::map<std::array<Index, 4>, std::pair<int, std::array<Index, 4>>> faces;
  for (const auto &b : s.blocks)
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        const std::array<Index, 4> c = block_face_corners(b, d, side);
        std::array<Index, 4> key = c;
        std::sort(key.begin(), key.end());
        auto &f = faces[key];
        if (f.first++ == 0) f.second = c;
      }
  std::vector<std::array<Index, 4>> out;
  for (const auto &kv : faces)
    if (kv.second.first == 1) out.push_back(kv.second.second);
  return out;
}

}  // namespace

void name_structure_boundary(const EntityFinder &find, double within, BlockStructure &s) {
  s.boundary_faces.clear(), s.boundary_edges.clear();
  s.corner_on.assign(s.corners.size(), EntityRef{});
  std::map<std::array<Index, 2>, std::set<Index>> edge_surfaces;
  for (const auto &c : single_block_faces(s)) {
    Vec3 centre = Vec3::Zero();
    for (size_t k = 0; k < 4; ++k)
      centre += path_middle(s, edge_key(c[k], c[(k + 1) % 4])) / 2.0 - s.corners[size_t(c[k])] / 4.0;
    const EntityRef on = find.surface_at(find.facets().onto_surface(centre));
    std::array<Index, 4> key = c;
    std::sort(key.begin(), key.end());
    s.boundary_faces[key] = on;
    for (size_t k = 0; k < 4; ++k) edge_surfaces[edge_key(c[k], c[(k + 1) % 4])].insert(on.id);
  }
  std::vector<std::set<Index>> corner_curves(s.corners.size());
  std::vector<EntityRef> corner_surface(s.corners.size());
  for (const auto &[key, surfaces] : edge_surfaces) {
    const EntityRef on = surfaces.size() > 1 ? find.curve_at(path_middle(s, key)) : EntityRef{NodeKind::Surface, *surfaces.begin()};
    s.boundary_edges[key] = on;
    for (Index c : key) {
      if (on.kind == NodeKind::Curve) corner_curves[size_t(c)].insert(on.id);
      else corner_surface[size_t(c)] = on;
    }
  }
  for (size_t c = 0; c < s.corners.size(); ++c) {
    if (corner_curves[c].size() > 1) s.corner_on[c] = find.corner_at(s.corners[c], within);
    if (s.corner_on[c].kind == NodeKind::Corner) continue;
    if (!corner_curves[c].empty()) s.corner_on[c] = {NodeKind::Curve, *corner_curves[c].begin()};
    else s.corner_on[c] = corner_surface[c];
  }
}

}  // namespace hb
