// See VolumeReplace.h.
#include "VolumeReplace.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "CadProjection.h"
#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GRegion.h"
#include "GVertex.h"
#include "MHexahedron.h"
#include "MLine.h"
#include "MPoint.h"
#include "MQuadrangle.h"
#include "MVertex.h"
#include "PluginError.h"

namespace hbgmsh {

namespace {

// Entities of one dimension in tag order, so that the checks below name the same entity on
// every run (pointers order differently from run to run).
struct ByTag {
  bool operator()(const GEntity *a, const GEntity *b) const { return a->tag() < b->tag(); }
};

// The volume's surfaces, their curves and the curves' points: what its mesh lies on.
struct Closure {
  std::set<GFace *, ByTag> faces;
  std::set<GEdge *, ByTag> edges;
  std::set<GVertex *, ByTag> vertices;
  bool has(GEntity *e) const
  {
    switch(e->dim()) {
    case 2: return faces.count(static_cast<GFace *>(e)) > 0;
    case 1: return edges.count(static_cast<GEdge *>(e)) > 0;
    case 0: return vertices.count(static_cast<GVertex *>(e)) > 0;
    default: return false;
    }
  }
};

// The closure of the volumes together; a surface between two of them is in it once.
Closure closureOf(const std::vector<GRegion *> &regions)
{
  Closure c;
  for(GRegion *gr : regions)
    for(GFace *gf : gr->faces()) {
      c.faces.insert(gf);
      for(GEdge *ge : gf->edges()) c.edges.insert(ge);
      for(GVertex *gv : gf->vertices()) c.vertices.insert(gv);
    }
  for(GEdge *ge : c.edges)
    for(GVertex *gv : ge->vertices()) c.vertices.insert(gv);
  return c;
}

bool meshed(GEntity *e) { return e->getNumMeshElements() > 0 || !e->mesh_vertices.empty(); }

// The node's entity: the engine's classification where the closure has that entity, the CAD
// entity it was projected onto where that one is in the closure, `inner` otherwise (its volume,
// or the surface between two volumes it lies on).
GEntity *ownerOf(GModel *m, GEntity *inner, const Closure &c, const Results &r, std::size_t i)
{
  if(i < r.hexOnCad.size() && r.hexOnCad[i].entity && c.has(r.hexOnCad[i].entity))
    return r.hexOnCad[i].entity;
  const int tag = r.hexEntity.empty() ? -1 : r.hexEntity[i];
  GEntity *e = nullptr;
  switch(r.hexClass[i]) {
  case HB_HEX_NODE_SURFACE: e = m->getFaceByTag(tag); break;
  case HB_HEX_NODE_CURVE: e = m->getEdgeByTag(tag); break;
  case HB_HEX_NODE_CORNER: e = m->getVertexByTag(tag); break;
  default: break;
  }
  return (e && c.has(e)) ? e : inner;
}

// Per hex node, the entity that owns it when the engine puts it on no CAD entity: the volume of
// a hex around it, or the surface of an interface quad it lies on (shared by both volumes).
std::vector<GEntity *> innerOwners(GModel *m, const std::vector<GRegion *> &regions,
                                   const Results &r, const HexBoundary &b)
{
  std::vector<GEntity *> owner(r.hexXyz.size() / 3, regions.front());
  if(r.hexVolume.empty()) return owner;
  for(std::size_t k = 0; k < r.hexes.size() / 8; k++)
    if(GRegion *gr = m->getRegionByTag(r.hexVolume[k]))
      for(int i = 0; i < 8; i++) owner[r.hexes[8 * k + i]] = gr;
  for(const BoundaryQuad &q : b.quads)
    if(GFace *gf = m->getFaceByTag(q.surface))
      if(gf->regions().size() == 2)
        for(int64_t v : q.v) owner[v] = gf;
  return owner;
}

// A node on its entity, with the parameters Gmsh's meshers give theirs (the projection's, or the
// entity's own inverse map) where the entity has an exact geometry.
MVertex *makeNode(GEntity *e, const Results &r, std::size_t i)
{
  const double x = r.hexXyz[3 * i], y = r.hexXyz[3 * i + 1], z = r.hexXyz[3 * i + 2];
  const bool projected = i < r.hexOnCad.size() && r.hexOnCad[i].entity == e;
  if(e->dim() == 2 && exactGeometry(e)) {
    SPoint2 uv = projected ? SPoint2(r.hexOnCad[i].u, r.hexOnCad[i].v) :
                             static_cast<GFace *>(e)->parFromPoint(SPoint3(x, y, z));
    return new MFaceVertex(x, y, z, e, uv.x(), uv.y());
  }
  if(e->dim() == 1 && exactGeometry(e)) {
    const double u =
      projected ? r.hexOnCad[i].u : static_cast<GEdge *>(e)->parFromPoint(SPoint3(x, y, z));
    return new MEdgeVertex(x, y, z, e, u);
  }
  return new MVertex(x, y, z, e);
}

// The boundary quads on the closure's surfaces, their edges on its curves, corners on its points.
void addBoundaryElements(GModel *m, const Closure &c, const HexBoundary &b,
                         const std::vector<MVertex *> &v, ReplaceCounts &n)
{
  for(const BoundaryQuad &q : b.quads) {
    GFace *gf = m->getFaceByTag(q.surface);
    if(!gf || !c.faces.count(gf)) continue;
    gf->quadrangles.push_back(new MQuadrangle(v[q.v[0]], v[q.v[1]], v[q.v[2]], v[q.v[3]]));
    n.quads++;
  }
  for(const BoundaryEdge &e : b.edges) {
    GEdge *ge = m->getEdgeByTag(e.curve);
    if(!ge || !c.edges.count(ge)) continue;
    ge->lines.push_back(new MLine(v[e.a], v[e.b]));
    n.lines++;
  }
  for(const BoundaryPoint &p : b.points) {
    GVertex *gv = m->getVertexByTag(p.point);
    if(!gv || !c.vertices.count(gv)) continue;
    gv->points.push_back(new MPoint(v[p.node]));
    n.points++;
  }
}

}  // namespace

GRegion *regionOfHex(GModel *m, const std::vector<GRegion *> &regions, const Results &r,
                     std::size_t k)
{
  GRegion *gr = r.hexVolume.empty() ? nullptr : m->getRegionByTag(r.hexVolume[k]);
  return gr && std::count(regions.begin(), regions.end(), gr) ? gr : regions.front();
}

std::vector<MHexahedron *> hexesInResultOrder(GModel *m, const std::vector<GRegion *> &regions,
                                              const Results &r)
{
  std::map<GRegion *, std::size_t> next;
  std::vector<MHexahedron *> out;
  for(std::size_t k = 0; k < r.hexes.size() / 8; k++) {
    GRegion *gr = regionOfHex(m, regions, r, k);
    const std::size_t i = next[gr]++;
    out.push_back(i < gr->hexahedra.size() ? gr->hexahedra[i] : nullptr);
  }
  return out;
}

std::string volumeNames(const std::vector<GRegion *> &regions)
{
  std::string s = regions.size() > 1 ? "volumes " : "volume ";
  for(std::size_t i = 0; i < regions.size(); i++)
    s += (i ? ", " : "") + std::to_string(regions[i]->tag());
  return s;
}

void checkReplaceable(const std::vector<GRegion *> &regions, bool classified)
{
  for(GRegion *gr : regions)
    if(!gr->embeddedFaces().empty() || !gr->embeddedEdges().empty() ||
       !gr->embeddedVertices().empty())
      throw PluginError(format("volume %d has embedded surfaces, curves or points, which "
                               "HexBlocks cannot keep in a hexahedral mesh; remove them, or set "
                               "KeepTets = 1",
                               gr->tag()));
  const std::string names = volumeNames(regions);
  const std::set<GRegion *> replaced(regions.begin(), regions.end());
  const Closure c = closureOf(regions);
  for(GFace *gf : c.faces)
    if(!classified && meshed(gf))
      throw PluginError(format("the triangles of surface %d do not match the boundary of the "
                               "tetrahedra of %s, so its boundary quadrangles could not be put "
                               "on the surfaces; mesh the model again (Mesh 3), or set "
                               "KeepTets = 1",
                               gf->tag(), names.c_str()));
  for(GFace *gf : c.faces)
    for(GRegion *other : gf->regions())
      if(!replaced.count(other) && meshed(other))
        throw PluginError(format(
          "surface %d of %s also bounds volume %d, whose mesh would lose its nodes when the "
          "surface gets the hexahedra's quadrangles: convert all the meshed volumes together "
          "(VolumeTag = -1), or set KeepTets = 1",
          gf->tag(), names.c_str(), other->tag()));
  for(GEdge *ge : c.edges)
    for(GFace *gf : ge->faces())
      if(!c.faces.count(gf) && meshed(gf))
        throw PluginError(format("curve %d of %s also bounds surface %d, which is not on "
                                 "the volumes and keeps its mesh; set KeepTets = 1",
                                 ge->tag(), names.c_str(), gf->tag()));
  for(GVertex *gv : c.vertices)
    for(GEdge *ge : gv->edges())
      if(!c.edges.count(ge) && meshed(ge))
        throw PluginError(format("point %d of %s also ends curve %d, which is not on the "
                                 "volumes and keeps its mesh; set KeepTets = 1",
                                 gv->tag(), names.c_str(), ge->tag()));
}

ReplaceCounts replaceVolumeMesh(GModel *m, const std::vector<GRegion *> &regions,
                                const Results &r, const HexBoundary &b,
                                std::vector<MHexahedron *> &made)
{
  const Closure c = closureOf(regions);
  for(GRegion *gr : regions) gr->deleteMesh();
  for(GFace *gf : c.faces) gf->deleteMesh();
  for(GEdge *ge : c.edges) ge->deleteMesh();
  for(GVertex *gv : c.vertices) gv->deleteMesh();

  ReplaceCounts n;
  const std::size_t nv = r.hexXyz.size() / 3;
  const std::vector<GEntity *> inner = innerOwners(m, regions, r, b);
  std::vector<MVertex *> v(nv);
  for(std::size_t i = 0; i < nv; i++) {
    GEntity *e = ownerOf(m, inner[i], c, r, i);
    v[i] = makeNode(e, r, i);
    e->mesh_vertices.push_back(v[i]);
    n.onCad += e->dim() < 3;
  }
  n.nodes = nv;
  const int64_t *h = r.hexes.data();
  made.clear();
  for(std::size_t k = 0; k < r.hexes.size() / 8; k++, h += 8) {
    auto *hex =
      new MHexahedron(v[h[0]], v[h[1]], v[h[2]], v[h[3]], v[h[4]], v[h[5]], v[h[6]], v[h[7]]);
    if(hex->getVolumeSign() < 0) {
      hex->reverse();
      n.reversed++;
    }
    regionOfHex(m, regions, r, k)->hexahedra.push_back(hex);
    made.push_back(hex);
  }
  n.hexes = made.size();
  addBoundaryElements(m, c, b, v, n);
  for(GRegion *gr : regions) gr->deleteVertexArrays();
  for(GFace *gf : c.faces) gf->deleteVertexArrays();
  for(GEdge *ge : c.edges) ge->deleteVertexArrays();
  return n;
}

}  // namespace hbgmsh
