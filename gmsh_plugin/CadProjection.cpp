// See CadProjection.h.
#include "CadProjection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GPoint.h"
#include "GVertex.h"
#include "HexBlocksAbi.h"
#include "SPoint3.h"
#include "discreteEdge.h"
#include "discreteFace.h"
#include "discreteVertex.h"

bool exactGeometry(GEntity *e)
{
  switch(e->geomType()) {
  case GEntity::DiscreteCurve:
  case GEntity::DiscreteSurface:
  case GEntity::DiscreteDiskSurface:
  case GEntity::BoundaryLayerPoint:
  case GEntity::BoundaryLayerCurve:
  case GEntity::BoundaryLayerSurface:
  case GEntity::PartitionPoint:
  case GEntity::PartitionCurve:
  case GEntity::PartitionSurface:
  case GEntity::GhostCurve:
  case GEntity::GhostSurface: return false;
  default: break;
  }
  return !dynamic_cast<discreteVertex *>(e) && !dynamic_cast<discreteEdge *>(e) &&
         !dynamic_cast<discreteFace *>(e);
}

const int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                              {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

double distance(const double *a, const double *b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

namespace {

// The projection of p onto the entity of a node of class cls; false when Gmsh's own
// projection failed or gave a non-finite point.
bool project(GModel *m, int cls, int tag, const double *p, GEntity *&entity, double q[3],
             double uv[2], CadProjectionStats &stats)
{
  GPoint gp;
  const SPoint3 sp(p[0], p[1], p[2]);
  if(cls == HB_HEX_NODE_SURFACE) {
    GFace *gf = m->getFaceByTag(tag);
    entity = gf;
    if(!gf || !exactGeometry(gf)) { stats.notCad++; return false; }
    // OCC projects on its own (GeomAPI_ProjectPointOnSurf); the guess only seeds Gmsh's generic
    // search for built-in surfaces, which samples the parameter range anyway.
    const double guess[2] = {0., 0.};
    gp = gf->closestPoint(sp, guess);
    uv[0] = gp.u();
    uv[1] = gp.v();
  }
  else if(cls == HB_HEX_NODE_CURVE) {
    GEdge *ge = m->getEdgeByTag(tag);
    entity = ge;
    if(!ge || !exactGeometry(ge)) { stats.notCad++; return false; }
    double t = 0.;
    gp = ge->closestPoint(sp, t);
    uv[0] = gp.u();  // OCCEdge returns the parameter in the point, not in t
    uv[1] = 0.;
  }
  else {
    GVertex *gv = m->getVertexByTag(tag);
    entity = gv;
    if(!gv || !exactGeometry(gv)) { stats.notCad++; return false; }
    gp = GPoint(gv->x(), gv->y(), gv->z(), gv);
    uv[0] = uv[1] = 0.;
  }
  q[0] = gp.x();
  q[1] = gp.y();
  q[2] = gp.z();
  if(!gp.succeeded() || !std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]) ||
     !std::isfinite(uv[0]) || !std::isfinite(uv[1])) {
    stats.failed++;
    return false;
  }
  return true;
}

}  // namespace

double hexScaledJacobian(const double *xyz, const int64_t *hex)
{
  // Gmsh (= Verdict) order: the three neighbours of each corner, right-handed.
  static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                               {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double worst = std::numeric_limits<double>::infinity();
  for(int c = 0; c < 8; c++) {
    const double *o = xyz + 3 * hex[c];
    double e[3][3];
    for(int k = 0; k < 3; k++) {
      const double *p = xyz + 3 * hex[nb[c][k]];
      const double l = distance(o, p);
      if(!(l > 0.)) return -1.;
      for(int i = 0; i < 3; i++) e[k][i] = (p[i] - o[i]) / l;
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    worst = std::min(worst, det);
  }
  return worst;
}

CadProjectionStats projectOnCad(GModel *m, std::vector<double> &xyz, const std::vector<int64_t> &hexes,
                                const std::vector<int32_t> &nodeClass,
                                const std::vector<int32_t> &entityTag, std::vector<CadNode> &out)
{
  CadProjectionStats stats;
  const std::size_t n = xyz.size() / 3, h = hexes.size() / 8;
  out.assign(n, CadNode());
  if(nodeClass.size() != n || entityTag.size() != n || !m) return stats;

  // Per node: the shortest hex edge (the tolerance's scale) and its hexes (CSR).
  std::vector<double> shortest(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> start(n + 1, 0), around(8 * h);
  std::vector<double> jac(h);
  for(std::size_t e = 0; e < h; e++) {
    const int64_t *hx = &hexes[8 * e];
    for(const auto &ed : kHexEdges) {
      const double l = distance(&xyz[3 * hx[ed[0]]], &xyz[3 * hx[ed[1]]]);
      shortest[hx[ed[0]]] = std::min(shortest[hx[ed[0]]], l);
      shortest[hx[ed[1]]] = std::min(shortest[hx[ed[1]]], l);
    }
    for(int k = 0; k < 8; k++) start[hx[k] + 1]++;
    jac[e] = hexScaledJacobian(xyz.data(), hx);
  }
  for(std::size_t i = 0; i < n; i++) start[i + 1] += start[i];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for(std::size_t e = 0; e < h; e++)
    for(int k = 0; k < 8; k++) around[fill[hexes[8 * e + k]]++] = e;
  stats.minJacobianBefore = h ? *std::min_element(jac.begin(), jac.end()) : 0.;

  const std::vector<double> original(xyz);
  std::vector<double> moved(n, -1.);  // distance moved, -1 where not moved
  for(std::size_t i = 0; i < n; i++) {
    const int cls = nodeClass[i];
    if(cls != HB_HEX_NODE_SURFACE && cls != HB_HEX_NODE_CURVE && cls != HB_HEX_NODE_CORNER) continue;
    if(entityTag[i] < 0) continue;
    stats.candidates++;
    GEntity *entity = nullptr;
    double q[3], uv[2];
    if(!project(m, cls, entityTag[i], &xyz[3 * i], entity, q, uv, stats)) continue;
    const double d = distance(q, &xyz[3 * i]);
    if(!(d <= kCadProjectionTolerance * shortest[i])) {
      stats.tooFar++;
      continue;
    }
    std::copy(q, q + 3, &xyz[3 * i]);
    out[i] = {entity, uv[0], uv[1]};
    moved[i] = d;
  }

  // Quality: a hex around a moved node must stay valid and not fall below the old minimum;
  // otherwise its moved nodes go back, and the hexes around those are checked again.
  std::vector<std::size_t> check;
  std::vector<char> queued(h, 0);
  auto queueAround = [&](std::size_t i) {
    for(std::size_t k = start[i]; k < start[i + 1]; k++)
      if(!queued[around[k]]) {
        queued[around[k]] = 1;
        check.push_back(around[k]);
      }
  };
  for(std::size_t i = 0; i < n; i++)
    if(moved[i] >= 0.) queueAround(i);
  while(!check.empty()) {
    std::vector<std::size_t> now;
    now.swap(check);
    for(std::size_t e : now) queued[e] = 0;
    for(std::size_t e : now) {
      jac[e] = hexScaledJacobian(xyz.data(), &hexes[8 * e]);
      if(jac[e] > 0. && jac[e] >= stats.minJacobianBefore) continue;
      for(int k = 0; k < 8; k++) {
        const std::size_t i = (std::size_t)hexes[8 * e + k];
        if(moved[i] < 0.) continue;
        std::copy(&original[3 * i], &original[3 * i] + 3, &xyz[3 * i]);
        out[i] = CadNode();
        moved[i] = -1.;
        stats.reverted++;
        queueAround(i);
      }
    }
  }
  for(std::size_t i = 0; i < n; i++)
    if(moved[i] >= 0.) {
      stats.projected++;
      stats.maxDistance = std::max(stats.maxDistance, moved[i]);
    }
  stats.minJacobianAfter = h ? *std::min_element(jac.begin(), jac.end()) : 0.;
  return stats;
}
