// A polyline cut in two at a point on it: the stepped layouts cut an outline curve where a
// ray from a corner ends on it, or where another outline's corner sits on it (a T-junction).
#pragma once
#include <cstddef>
#include <vector>

#include "blocks/planar/sweep_extrusion.h"  // Vec2

namespace hb {

struct PolylineCut {
  std::vector<Vec2> head;  // from the polyline's first node to the cut point
  std::vector<Vec2> tail;  // from the cut point to its last node
};

// Polyline c cut at p, a point on its segment seg (node seg to seg + 1). The nodes within tol
// of p, or of the node kept before them on the tail, are dropped: no sliver segment next to
// the cut. c's own ends stay its ends (the tail always ends at c's last node).
inline PolylineCut cut_polyline(const std::vector<Vec2> &c, size_t seg, const Vec2 &p, double tol) {
  PolylineCut cut{std::vector<Vec2>(c.begin(), c.begin() + long(seg) + 1), {p}};
  if ((cut.head.back() - p).norm() < tol) cut.head.pop_back();
  cut.head.push_back(p);
  for (size_t j = seg + 1; j < c.size(); ++j)
    if ((c[j] - cut.tail.back()).norm() >= tol || j + 1 == c.size()) cut.tail.push_back(c[j]);
  return cut;
}

}  // namespace hb
