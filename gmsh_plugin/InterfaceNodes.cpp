// See InterfaceNodes.h.
#include "InterfaceNodes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "CadProjection.h"
#include "HexBoundary.h"

namespace hbgmsh {

namespace {

// The interface nodes by position, to find the node the engine put at a vertex or a segment's
// middle: positions are compared on a grid of cells of `tol`, the node's cell and its neighbours.
class NodeFinder {
public:
  NodeFinder(const Results &r, const std::vector<int64_t> &nodes, double tol) : _r(r), _tol(tol)
  {
    for(int64_t v : nodes) _cells[cell(&r.hexXyz[3 * v])].push_back(v);
  }

  // The node within tol of p, or -1.
  int64_t find(const double *p) const
  {
    const std::array<int64_t, 3> c = cell(p);
    for(int dx = -1; dx <= 1; dx++)
      for(int dy = -1; dy <= 1; dy++)
        for(int dz = -1; dz <= 1; dz++) {
          auto it = _cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if(it == _cells.end()) continue;
          for(int64_t v : it->second) {
            const double *x = &_r.hexXyz[3 * v];
            if(std::abs(x[0] - p[0]) <= _tol && std::abs(x[1] - p[1]) <= _tol &&
               std::abs(x[2] - p[2]) <= _tol)
              return v;
          }
        }
    return -1;
  }

private:
  std::array<int64_t, 3> cell(const double *p) const
  {
    return {(int64_t)std::floor(p[0] / _tol), (int64_t)std::floor(p[1] / _tol),
            (int64_t)std::floor(p[2] / _tol)};
  }
  const Results &_r;
  double _tol;
  std::map<std::array<int64_t, 3>, std::vector<int64_t> > _cells;
};

bool blockNode(int c) { return c == HB_HEX_NODE_BLOCK_INTERIOR || c == HB_HEX_NODE_BLOCK_FACE; }

// A tolerance far below any edge and far above round-off: 1e-9 of the mesh's extent.
double positionTolerance(const MeshData &d)
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(std::size_t i = 0; i < d.xyz.size(); i++) {
    lo[i % 3] = std::min(lo[i % 3], d.xyz[i]);
    hi[i % 3] = std::max(hi[i % 3], d.xyz[i]);
  }
  return 1e-9 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
}

// The hex edges between interface nodes, per node.
using Neighbours = std::map<int64_t, std::vector<int64_t> >;

Neighbours interfaceNeighbours(const Results &r, const std::vector<int64_t> &nodes)
{
  Neighbours out;
  for(std::size_t k = 0; k < r.hexes.size() / 8; k++)
    for(const auto &e : kHexEdges) {
      const int64_t a = r.hexes[8 * k + e[0]], b = r.hexes[8 * k + e[1]];
      if(!std::binary_search(nodes.begin(), nodes.end(), a) ||
         !std::binary_search(nodes.begin(), nodes.end(), b))
        continue;
      out[a].push_back(b);
      out[b].push_back(a);
    }
  return out;
}

// The node the tet split put on segment a-b: the one interface node joined by hex edges to both
// ends' nodes (the segment's midpoint corner, which the engine may have moved off the chord onto
// the smooth interface); -1 when there is not exactly one.
int64_t segmentMiddle(const Neighbours &nb, int64_t va, int64_t vb)
{
  const auto ia = nb.find(va), ib = nb.find(vb);
  if(va < 0 || vb < 0 || ia == nb.end() || ib == nb.end()) return -1;
  int64_t found = -1;
  for(int64_t w : ia->second)
    if(std::count(ib->second.begin(), ib->second.end(), w)) {
      if(found >= 0 && found != w) return -1;
      found = w;
    }
  return found;
}

// A node at a vertex or the middle of an inner curve's segment goes onto the curve, except where
// another curve or a point has it (a point two curves end at); a node at an inner point onto it.
void classifyCurvesAndPoints(const MeshData &d, const NodeFinder &finder, const Neighbours &nb,
                             Results &r)
{
  for(std::size_t k = 0; k < d.innerSegTag.size(); k++) {
    const double *a = &d.xyz[3 * d.innerSeg[2 * k]], *b = &d.xyz[3 * d.innerSeg[2 * k + 1]];
    const int64_t va = finder.find(a), vb = finder.find(b);
    for(const int64_t v : {va, segmentMiddle(nb, va, vb), vb}) {
      if(v < 0 || r.hexClass[v] == HB_HEX_NODE_CORNER ||
         (r.hexClass[v] == HB_HEX_NODE_CURVE && r.hexEntity[v] != d.innerSegTag[k]))
        continue;
      r.hexClass[v] = HB_HEX_NODE_CURVE;
      r.hexEntity[v] = d.innerSegTag[k];
    }
  }
  for(std::size_t k = 0; k < d.innerPointTag.size(); k++) {
    const int64_t v = finder.find(&d.xyz[3 * d.innerPoint[k]]);
    if(v < 0) continue;
    r.hexClass[v] = HB_HEX_NODE_CORNER;
    r.hexEntity[v] = d.innerPointTag[k];
  }
}

}  // namespace

InterfaceNodeStats classifyInterfaceNodes(GModel *m, const MeshData &d, Results &r)
{
  InterfaceNodeStats s;
  if(r.hexVolume.empty() || r.hexEntity.empty() || !d.classified || d.regions.size() < 2)
    return s;
  std::vector<int64_t> nodes, changed;  // the nodes of the quads between volumes; their block nodes
  for(const BoundaryQuad &q : interfaceQuads(m, d, r))
    for(int64_t v : q.v) {
      nodes.push_back(v);
      if(q.surface < 0 || !blockNode(r.hexClass[v])) continue;
      r.hexClass[v] = HB_HEX_NODE_SURFACE;
      r.hexEntity[v] = q.surface;
      changed.push_back(v);
    }
  for(std::vector<int64_t> *list : {&nodes, &changed}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  const NodeFinder finder(r, nodes, positionTolerance(d));
  classifyCurvesAndPoints(d, finder, interfaceNeighbours(r, nodes), r);
  for(int64_t v : changed) {
    s.onSurfaces += r.hexClass[v] == HB_HEX_NODE_SURFACE;
    s.onCurves += r.hexClass[v] == HB_HEX_NODE_CURVE;
    s.onPoints += r.hexClass[v] == HB_HEX_NODE_CORNER;
  }
  return s;
}

}  // namespace hbgmsh
