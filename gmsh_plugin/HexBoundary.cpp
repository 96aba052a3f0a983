// See HexBoundary.h.
#include "HexBoundary.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GRegion.h"
#include "GVertex.h"

namespace hbgmsh {

namespace {

// MHexahedron's faces in Gmsh node order, each seen from outside a positive hex.
const int kHexFaces[6][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}};

using TagSet = std::set<int>;

// The faces of the hexes that belong to one hex only, in the hex's outward order.
std::vector<BoundaryQuad> boundaryFaces(const std::vector<int64_t> &hexes)
{
  std::map<std::array<int64_t, 4>, std::pair<int, BoundaryQuad> > faces;
  for(std::size_t k = 0; k < hexes.size() / 8; k++)
    for(const auto &f : kHexFaces) {
      BoundaryQuad q;
      for(int i = 0; i < 4; i++) q.v[i] = hexes[8 * k + f[i]];
      q.surface = -1;
      std::array<int64_t, 4> key = q.v;
      std::sort(key.begin(), key.end());
      auto ins = faces.emplace(key, std::make_pair(0, q));
      ins.first->second.first++;
    }
  std::vector<BoundaryQuad> out;
  for(const auto &f : faces)
    if(f.second.first == 1) out.push_back(f.second.second);
  return out;
}

// The faces two hexes of different volumes share, in the outward order of the hex of the
// smaller volume tag, with the two volume tags.
struct InterfaceQuad {
  BoundaryQuad q;
  int lower, upper;  // volume tags
};

std::vector<InterfaceQuad> interfaceFaces(const std::vector<int64_t> &hexes,
                                          const std::vector<int32_t> &volume)
{
  std::vector<InterfaceQuad> out;
  if(volume.empty()) return out;
  std::map<std::array<int64_t, 4>, InterfaceQuad> open;
  for(std::size_t k = 0; k < hexes.size() / 8; k++)
    for(const auto &f : kHexFaces) {
      InterfaceQuad iq;
      for(int i = 0; i < 4; i++) iq.q.v[i] = hexes[8 * k + f[i]];
      iq.q.surface = -1;
      iq.lower = iq.upper = volume[k];
      std::array<int64_t, 4> key = iq.q.v;
      std::sort(key.begin(), key.end());
      auto ins = open.emplace(key, iq);
      if(ins.second) continue;
      InterfaceQuad &first = ins.first->second;
      if(first.lower != volume[k]) {
        if(volume[k] < first.lower) first.q = iq.q;
        first.upper = std::max(first.lower, volume[k]);
        first.lower = std::min(first.lower, volume[k]);
        out.push_back(first);
      }
      open.erase(ins.first);
    }
  return out;
}

// The surface an interface quad lies on: the one surface both volumes bound, or of several the
// one with the interface triangle nearest to the quad's centroid; -1 when there is none.
int interfaceSurface(GModel *m, const MeshData &d, const Results &r, const InterfaceQuad &iq)
{
  GRegion *a = m->getRegionByTag(iq.lower), *b = m->getRegionByTag(iq.upper);
  if(!a || !b) return -1;
  TagSet shared;
  for(GFace *gf : a->faces())
    for(GRegion *other : gf->regions())
      if(other == b) shared.insert(gf->tag());
  if(shared.size() <= 1) return shared.empty() ? -1 : *shared.begin();
  std::array<double, 3> c = {0., 0., 0.};
  for(int64_t v : iq.q.v)
    for(int j = 0; j < 3; j++) c[j] += r.hexXyz[3 * v + j] / 4.;
  double best = std::numeric_limits<double>::max();
  int tag = -1;
  for(std::size_t t = 0; t < d.innerTriTag.size(); t++) {
    if(!shared.count(d.innerTriTag[t])) continue;
    double d2 = 0.;
    for(int j = 0; j < 3; j++) {
      double x = 0.;
      for(int i = 0; i < 3; i++) x += d.xyz[3 * d.innerTri[3 * t + i] + j] / 3.;
      d2 += (x - c[j]) * (x - c[j]);
    }
    if(d2 < best) best = d2, tag = d.innerTriTag[t];
  }
  return tag;
}

class SurfaceChooser {
public:
  SurfaceChooser(GModel *m, const MeshData &d, const Results &r) : _m(m), _r(r)
  {
    for(std::size_t t = 0; t < d.triTag.size(); t++) {
      std::array<double, 3> c = {0., 0., 0.};
      for(int i = 0; i < 3; i++)
        for(int j = 0; j < 3; j++) c[j] += d.xyz[3 * d.tri[3 * t + i] + j] / 3.;
      _triangles[d.triTag[t]].push_back(c);
    }
  }

  // The surface of q, and which rule decided it (1 majority, 2 topology, 3 distance, 0 none).
  std::pair<int, int> choose(const BoundaryQuad &q) const
  {
    std::map<int, int> votes;
    for(int64_t v : q.v)
      if(nodeClass(v) == HB_HEX_NODE_SURFACE && _m->getFaceByTag(entity(v))) votes[entity(v)]++;
    if(!votes.empty()) {
      int best = 0;
      for(const auto &t : votes) best = std::max(best, t.second);
      TagSet tied;
      for(const auto &t : votes)
        if(t.second == best) tied.insert(t.first);
      if(tied.size() == 1) return {*tied.begin(), 1};
      return {nearest(q, tied), 3};
    }
    TagSet common;
    bool first = true;
    for(int64_t v : q.v) {
      TagSet touched;
      if(!adjacentSurfaces(v, touched)) continue;  // no entity: it constrains nothing
      if(first) common = touched;
      else {
        TagSet both;
        std::set_intersection(common.begin(), common.end(), touched.begin(), touched.end(),
                              std::inserter(both, both.begin()));
        common.swap(both);
      }
      first = false;
    }
    if(common.size() == 1) return {*common.begin(), 2};
    if(common.empty())
      for(const auto &t : _triangles) common.insert(t.first);
    const int s = nearest(q, common);
    return {s, s < 0 ? 0 : 3};
  }

private:
  int nodeClass(int64_t v) const { return _r.hexClass[v]; }
  int entity(int64_t v) const { return _r.hexEntity.empty() ? -1 : _r.hexEntity[v]; }

  // The surfaces that the curve or point of a node bounds; false when the node has no entity.
  bool adjacentSurfaces(int64_t v, TagSet &out) const
  {
    std::vector<GFace *> faces;
    if(nodeClass(v) == HB_HEX_NODE_CURVE) {
      GEdge *ge = _m->getEdgeByTag(entity(v));
      if(!ge) return false;
      faces = ge->faces();
    }
    else if(nodeClass(v) == HB_HEX_NODE_CORNER) {
      GVertex *gv = _m->getVertexByTag(entity(v));
      if(!gv) return false;
      faces = gv->faces();
    }
    else
      return false;
    for(GFace *gf : faces)
      if(_triangles.count(gf->tag())) out.insert(gf->tag());
    return true;
  }

  // The candidate whose nearest boundary triangle (by centroid) is nearest to q's centroid.
  int nearest(const BoundaryQuad &q, const TagSet &candidates) const
  {
    std::array<double, 3> c = {0., 0., 0.};
    for(int64_t v : q.v)
      for(int j = 0; j < 3; j++) c[j] += _r.hexXyz[3 * v + j] / 4.;
    double best = std::numeric_limits<double>::max();
    int tag = -1;
    for(int s : candidates) {
      auto it = _triangles.find(s);
      if(it == _triangles.end()) continue;
      for(const auto &t : it->second) {
        const double dx = t[0] - c[0], dy = t[1] - c[1], dz = t[2] - c[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if(d2 < best) {
          best = d2;
          tag = s;
        }
      }
    }
    return tag;
  }

  GModel *_m;
  const Results &_r;
  std::map<int, std::vector<std::array<double, 3> > > _triangles;  // centroids per surface
};

// The curves a node can lie on: its own, or every curve ending at its point.
TagSet nodeCurves(GModel *m, const Results &r, int64_t v)
{
  TagSet out;
  const int e = r.hexEntity.empty() ? -1 : r.hexEntity[v];
  if(r.hexClass[v] == HB_HEX_NODE_CURVE && m->getEdgeByTag(e)) out.insert(e);
  else if(r.hexClass[v] == HB_HEX_NODE_CORNER)
    if(GVertex *gv = m->getVertexByTag(e))
      for(GEdge *ge : gv->edges()) out.insert(ge->tag());
  return out;
}

// Of several curves an edge could lie on (two corners both ends of several curves), the one
// with the feature segment nearest to the edge's midpoint.
int nearestCurve(const MeshData &d, const Results &r, int64_t a, int64_t b, const TagSet &curves)
{
  double best = std::numeric_limits<double>::max();
  int tag = *curves.begin();
  for(std::size_t s = 0; s < d.segTag.size(); s++) {
    if(!curves.count(d.segTag[s])) continue;
    double d2 = 0.;
    for(int j = 0; j < 3; j++) {
      const double mid = (r.hexXyz[3 * a + j] + r.hexXyz[3 * b + j]) / 2.;
      const double seg = (d.xyz[3 * d.seg[2 * s] + j] + d.xyz[3 * d.seg[2 * s + 1] + j]) / 2.;
      d2 += (mid - seg) * (mid - seg);
    }
    if(d2 < best) {
      best = d2;
      tag = d.segTag[s];
    }
  }
  return tag;
}

void findCurveEdges(GModel *m, const MeshData &d, const Results &r, HexBoundary &b)
{
  std::set<std::pair<int64_t, int64_t> > seen;
  for(const BoundaryQuad &q : b.quads)
    for(int i = 0; i < 4; i++) {
      int64_t a = q.v[i], c = q.v[(i + 1) % 4];
      if(a > c) std::swap(a, c);
      if(!seen.insert({a, c}).second) continue;
      const TagSet ca = nodeCurves(m, r, a), cc = nodeCurves(m, r, c);
      TagSet both;
      std::set_intersection(ca.begin(), ca.end(), cc.begin(), cc.end(),
                            std::inserter(both, both.begin()));
      if(both.empty()) continue;
      b.edges.push_back({a, c, both.size() == 1 ? *both.begin() : nearestCurve(d, r, a, c, both)});
    }
}

}  // namespace

std::vector<BoundaryQuad> interfaceQuads(GModel *m, const MeshData &d, const Results &r)
{
  std::vector<BoundaryQuad> out;
  for(const InterfaceQuad &iq : interfaceFaces(r.hexes, r.hexVolume)) {
    out.push_back(iq.q);
    out.back().surface = interfaceSurface(m, d, r, iq);
  }
  return out;
}

HexBoundary findHexBoundary(GModel *m, const MeshData &d, const Results &r)
{
  HexBoundary b;
  b.quads = boundaryFaces(r.hexes);
  const SurfaceChooser chooser(m, d, r);
  for(BoundaryQuad &q : b.quads) {
    const auto s = chooser.choose(q);
    q.surface = s.first;
    b.byMajority += s.second == 1;
    b.byTopology += s.second == 2;
    b.byDistance += s.second == 3;
    b.undecided += s.second == 0;
  }
  for(const BoundaryQuad &q : interfaceQuads(m, d, r)) {
    b.quads.push_back(q);
    b.onInterfaces++;
  }
  findCurveEdges(m, d, r, b);
  std::set<int64_t> corners;
  for(const BoundaryQuad &q : b.quads)
    for(int64_t v : q.v)
      if(r.hexClass[v] == HB_HEX_NODE_CORNER && !r.hexEntity.empty() &&
         m->getVertexByTag(r.hexEntity[v]) && corners.insert(v).second)
        b.points.push_back({v, r.hexEntity[v]});
  return b;
}

}  // namespace hbgmsh
