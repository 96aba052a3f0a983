// The chords a curve node's hex edges make along its curve, and the test that keeps a slide
// along the curve from moving them away from it. Between two curve nodes the hex edge is a
// chord of the curve, whose gap to the curve grows with the chord's length squared (c^2 / 8R
// on an arc of radius R): a slide that shortens one chord lengthens the other, harmless on a
// straight curve, but on a tight arc it takes the hex edges off the curve. A slide is kept when
// every chord of v stays within `tolerance` times its length of the curve (measured at its
// midpoint), or when the largest gap does not grow.
#pragma once
#include <functional>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/structure/block_structure.h"

namespace hb {

class CurveChords {
 public:
  // Moves x onto curve node v's curve.
  using CurvePoint = std::function<void(size_t v, Vec3 &x)>;

  // node_entity: per hex node of out the entity it lies on. A chord joins curve node v to an
  // edge neighbour on the same curve or on a corner.
  CurveChords(const BlockMeshResult &out, const std::vector<EntityRef> &node_entity, CurvePoint onto_curve,
              double tolerance);

  // Whether moving curve node v from `from` to `to` keeps its chords close to the curve.
  bool keeps_close(size_t v, const Vec3 &from, const Vec3 &to) const;

 private:
  struct Gap {
    double absolute = 0, relative = 0;  // the largest gap, and the largest gap over its chord's length
  };
  Gap largest_gap(size_t v, const Vec3 &at) const;

  const std::vector<Vec3> &nodes_;
  std::vector<std::vector<Index>> ends_;  // per curve node, the other ends of its chords
  CurvePoint onto_curve_;
  double tolerance_;
};

}  // namespace hb
