// See PointSnap.h.
#include "PointSnap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "CadProjection.h"
#include "GEdge.h"
#include "GRegion.h"
#include "GVertex.h"

namespace hbgmsh {

namespace {

// The smallest scaled Jacobian of the hexes around node v, and its shortest hex edge.
void around(const Results &r, const std::vector<std::vector<std::size_t> > &hexesOf, int64_t v,
            double &minSJ, double &shortest)
{
  minSJ = 1.;
  shortest = std::numeric_limits<double>::max();
  for(std::size_t k : hexesOf[v]) {
    const int64_t *h = &r.hexes[8 * k];
    minSJ = std::min(minSJ, hexScaledJacobian(r.hexXyz.data(), h));
    for(const auto &e : kHexEdges)
      if(h[e[0]] == v || h[e[1]] == v)
        shortest = std::min(shortest, distance(&r.hexXyz[3 * h[e[0]]], &r.hexXyz[3 * h[e[1]]]));
  }
}

}  // namespace

PointSnapStats snapNodesToPoints(const std::vector<GRegion *> &regions, Results &r)
{
  PointSnapStats s;
  if(r.hexEntity.empty()) return s;
  const std::size_t nv = r.hexXyz.size() / 3, nh = r.hexes.size() / 8;
  std::set<int> pointsWithNode;
  for(std::size_t i = 0; i < nv; i++)
    if(r.hexClass[i] == HB_HEX_NODE_CORNER) pointsWithNode.insert(r.hexEntity[i]);
  std::vector<std::vector<std::size_t> > hexesOf(nv);
  double globalMin = 1.;
  for(std::size_t k = 0; k < nh; k++) {
    for(int j = 0; j < 8; j++) hexesOf[r.hexes[8 * k + j]].push_back(k);
    globalMin = std::min(globalMin, hexScaledJacobian(r.hexXyz.data(), &r.hexes[8 * k]));
  }
  if(r.hexOnCad.size() < nv) r.hexOnCad.resize(nv);
  std::vector<GVertex *> vertices;  // of every volume in order, a point two volumes share once
  for(GRegion *gr : regions)
    for(GVertex *gv : gr->vertices())
      if(std::find(vertices.begin(), vertices.end(), gv) == vertices.end()) vertices.push_back(gv);
  for(GVertex *gv : vertices) {
    if(pointsWithNode.count(gv->tag())) continue;
    s.points++;
    std::set<int> curves;
    for(GEdge *ge : gv->edges()) curves.insert(ge->tag());
    const double p[3] = {gv->x(), gv->y(), gv->z()};
    int64_t best = -1;
    double bestDist = std::numeric_limits<double>::max();
    for(std::size_t i = 0; i < nv; i++)
      if(r.hexClass[i] == HB_HEX_NODE_CURVE && curves.count(r.hexEntity[i]) &&
         distance(&r.hexXyz[3 * i], p) < bestDist) {
        bestDist = distance(&r.hexXyz[3 * i], p);
        best = (int64_t)i;
      }
    if(best < 0) continue;
    double sjBefore = 0., shortest = 0., sjAfter = 0., unused = 0.;
    around(r, hexesOf, best, sjBefore, shortest);
    double *x = &r.hexXyz[3 * best];
    const double old[3] = {x[0], x[1], x[2]};
    std::copy(p, p + 3, x);
    around(r, hexesOf, best, sjAfter, unused);
    if(bestDist > 0.5 * shortest || sjAfter <= 0. || sjAfter < std::min(globalMin, sjBefore)) {
      std::copy(old, old + 3, x);
      s.refused++;
      continue;
    }
    r.hexClass[best] = HB_HEX_NODE_CORNER;
    r.hexEntity[best] = gv->tag();
    r.hexOnCad[best] = CadNode();
    r.hexOnCad[best].entity = gv;
    s.snapped++;
  }
  return s;
}

}  // namespace hbgmsh
