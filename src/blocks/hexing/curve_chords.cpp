#include "blocks/hexing/curve_chords.h"

#include <algorithm>
#include <utility>

#include "blocks/structure/hex_topology.h"

namespace hb {

CurveChords::CurveChords(const BlockMeshResult &out, const std::vector<EntityRef> &node_entity, CurvePoint onto_curve,
                         double tolerance)
    : nodes_(out.nodes), ends_(out.nodes.size()), onto_curve_(std::move(onto_curve)), tolerance_(tolerance) {
  const auto on_chord = [&](Index a, Index b) {
    const EntityRef &ea = node_entity[size_t(a)], &eb = node_entity[size_t(b)];
    return ea.kind == NodeKind::Curve && (eb == ea || eb.kind == NodeKind::Corner);
  };
  for (const auto &hex : out.hexes)
    for (const auto &e : kHexEdges) {
      const Index a = hex[size_t(e[0])], b = hex[size_t(e[1])];
      if (on_chord(a, b)) ends_[size_t(a)].push_back(b);
      if (on_chord(b, a)) ends_[size_t(b)].push_back(a);
    }
  for (auto &ends : ends_) {
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  }
}

CurveChords::Gap CurveChords::largest_gap(size_t v, const Vec3 &at) const {
  Gap largest;
  for (Index u : ends_[v]) {
    const Vec3 mid = 0.5 * (at + nodes_[size_t(u)]);
    Vec3 on_curve = mid;
    onto_curve_(v, on_curve);
    const double gap = (on_curve - mid).norm(), length = (nodes_[size_t(u)] - at).norm();
    largest.absolute = std::max(largest.absolute, gap);
    if (length > 0) largest.relative = std::max(largest.relative, gap / length);
  }
  return largest;
}

bool CurveChords::keeps_close(size_t v, const Vec3 &from, const Vec3 &to) const {
  const Gap after = largest_gap(v, to);
  return after.relative <= tolerance_ || after.absolute <= largest_gap(v, from).absolute;
}

}  // namespace hb
