#include "cad_fit.h"

#include <gmsh.h>
#include <hexblocks/hexblocks.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "gmsh_sizes.h"
#include "hex_quality.h"
#include "isolated.h"

namespace hbcli {
namespace {

const int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                              {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

double distance(const double *a, const double *b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

int entity_dim(int32_t cls) {
  return cls == HB_HEX_NODE_SURFACE ? 2 : cls == HB_HEX_NODE_CURVE ? 1 : cls == HB_HEX_NODE_CORNER ? 0 : -1;
}

// In the child: the closest point of every candidate on its entity (NaN where Gmsh has none),
// then the CAD volume.
void closest_points(const std::string &path, const std::vector<double> &xyz, const std::vector<int64_t> &nodes,
                    const int32_t *node_class, const int32_t *node_entity, std::string &out) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(path);
  std::map<std::pair<int, int>, std::vector<size_t>> by_entity;  // (dim, tag) -> candidates
  for (size_t i = 0; i < nodes.size(); ++i)
    by_entity[{entity_dim(node_class[nodes[i]]), node_entity[nodes[i]]}].push_back(i);
  std::vector<double> q(3 * nodes.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto &e : by_entity) {
    std::vector<double> coord, closest, param;
    for (size_t i : e.second) coord.insert(coord.end(), &xyz[size_t(3 * nodes[i])], &xyz[size_t(3 * nodes[i])] + 3);
    try {
      if (e.first.first == 0) {
        gmsh::model::getValue(0, e.first.second, {}, closest);
        for (size_t k = 1; k < e.second.size(); ++k) closest.insert(closest.end(), closest.begin(), closest.begin() + 3);
      } else {
        gmsh::model::getClosestPoint(e.first.first, e.first.second, coord, closest, param);
      }
    } catch (...) {
      continue;  // no such entity: those nodes stay
    }
    if (closest.size() != coord.size()) continue;
    for (size_t k = 0; k < e.second.size(); ++k) std::copy(&closest[3 * k], &closest[3 * k] + 3, &q[3 * e.second[k]]);
  }
  const double volume = gmsh_occ_volume();
  gmsh::finalize();
  Packer p(out);
  p.put(q);
  p.put(volume);
}

}  // namespace

CadFit fit_on_cad(const std::string &cad_path, std::vector<double> &xyz, const int64_t *hexes, int64_t num_hexes,
                  const int32_t *node_class, const int32_t *node_entity) {
  CadFit fit;
  const size_t n = xyz.size() / 3, h = size_t(num_hexes);
  std::vector<int64_t> nodes;
  for (size_t i = 0; i < n; ++i)
    if (entity_dim(node_class[i]) >= 0 && node_entity[i] >= 0) nodes.push_back(int64_t(i));
  fit.candidates = int64_t(nodes.size());
  std::vector<double> q;
  try {
    Unpacker u(run_isolated("projecting onto '" + cad_path + "'", "Gmsh", true, [&](std::string &out) {
      closest_points(cad_path, xyz, nodes, node_class, node_entity, out);
    }));
    u.get(q);
    u.get(fit.cad_volume);
  } catch (const InputError &) {
    fit.refused = fit.candidates;
    return fit;
  }
  if (q.size() != 3 * nodes.size()) return fit;

  // Per node: the shortest hex edge (the tolerance's scale) and its hexes.
  std::vector<double> shortest(n, std::numeric_limits<double>::infinity());
  std::vector<std::vector<size_t>> around(n);
  std::vector<double> jac(h);
  for (size_t e = 0; e < h; ++e) {
    const int64_t *hx = &hexes[8 * e];
    for (const auto &ed : kHexEdges) {
      const double l = distance(&xyz[size_t(3 * hx[ed[0]])], &xyz[size_t(3 * hx[ed[1]])]);
      for (int k : ed) shortest[size_t(hx[k])] = std::min(shortest[size_t(hx[k])], l);
    }
    for (int k = 0; k < 8; ++k) around[size_t(hx[k])].push_back(e);
    jac[e] = hex_scaled_jacobian(xyz.data(), hx);
  }
  const double min_before = h ? *std::min_element(jac.begin(), jac.end()) : 0;
  const std::vector<double> original(xyz);
  std::vector<char> moved(n, 0);
  for (size_t k = 0; k < nodes.size(); ++k) {
    const size_t i = size_t(nodes[k]);
    const double *p = &q[3 * k];
    const double d = distance(p, &xyz[3 * i]);
    if (!std::isfinite(d)) continue;
    if (!(d <= kCadFitTolerance * shortest[i])) {
      ++fit.too_far;
      continue;
    }
    std::copy(p, p + 3, &xyz[3 * i]);
    moved[i] = 1;
  }
  // A hex around a moved node must stay valid and keep kCadFitQualityShare of the old minimum;
  // otherwise its moved nodes go back, and the hexes around those are checked again.
  std::vector<size_t> check;
  for (size_t i = 0; i < n; ++i)
    if (moved[i]) check.insert(check.end(), around[i].begin(), around[i].end());
  while (!check.empty()) {
    std::sort(check.begin(), check.end());
    check.erase(std::unique(check.begin(), check.end()), check.end());
    std::vector<size_t> again;
    for (size_t e : check) {
      const double sj = hex_scaled_jacobian(xyz.data(), &hexes[8 * e]);
      if (sj > 0 && sj >= kCadFitQualityShare * min_before) continue;
      for (int k = 0; k < 8; ++k) {
        const size_t i = size_t(hexes[8 * e + k]);
        if (!moved[i]) continue;
        std::copy(&original[3 * i], &original[3 * i] + 3, &xyz[3 * i]);
        moved[i] = 0;
        again.insert(again.end(), around[i].begin(), around[i].end());
      }
    }
    check.swap(again);
  }
  for (size_t i = 0; i < n; ++i)
    if (moved[i]) {
      ++fit.projected;
      fit.max_move = std::max(fit.max_move, distance(&xyz[3 * i], &original[3 * i]));
    }
  fit.refused = fit.candidates - fit.projected;
  return fit;
}

}  // namespace hbcli
