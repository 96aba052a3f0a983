#include "blocks/hexing/faceting_gap.h"

#include <algorithm>
#include <map>

#include "blocks/structure/hex_topology.h"

namespace hb {

double faceting_gap_volume(const std::vector<Vec3> &x, const std::vector<HexNodeClass> &node_class,
                           const std::vector<std::array<Index, 8>> &hexes, const SideProjector &surface) {
  auto on_boundary = [&](Index v) { return int(node_class[size_t(v)]) >= int(HexNodeClass::Surface); };
  // Each face by its sorted nodes: how many hexes have it, and one hex and face that do.
  std::map<std::array<Index, 4>, std::pair<int, std::pair<size_t, int>>> faces;
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> key;
      for (int k = 0; k < 4; ++k) key[size_t(k)] = hexes[h][size_t(kHexFaces[f][k])];
      std::sort(key.begin(), key.end());
      auto &e = faces[key];
      if (e.first++ == 0) e.second = {h, f};
    }
  double gap = 0;
  for (const auto &kv : faces) {
    if (kv.second.first != 1) continue;
    const auto &hx = hexes[kv.second.second.first];
    const int *f = kHexFaces[kv.second.second.second];
    if (!std::all_of(f, f + 4, [&](int k) { return on_boundary(hx[size_t(k)]); })) continue;
    const Vec3 &a = x[size_t(hx[size_t(f[0])])], &b = x[size_t(hx[size_t(f[1])])], &c = x[size_t(hx[size_t(f[2])])],
               &d = x[size_t(hx[size_t(f[3])])];
    Vec3 area = 0.5 * (c - a).cross(d - b);  // counter-clockwise seen from outside the hex
    Vec3 hex_centre = Vec3::Zero();
    for (Index v : hx) hex_centre += x[size_t(v)] / 8.0;
    const Vec3 centre = (a + b + c + d) / 4.0;
    if (area.dot(centre - hex_centre) < 0) area = -area;  // outward whatever the hex's orientation
    gap += 2.0 / 3.0 * area.dot(surface.onto_surface(centre) - centre);
  }
  return gap;
}

}  // namespace hb
