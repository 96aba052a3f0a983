// See ModelCommit.h.
#include "ModelCommit.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "Context.h"
#include "FrameAxis.h"
#include "GModel.h"
#include "GRegion.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "HighOrder.h"
#include "MHexahedron.h"
#include "MVertex.h"
#include "PView.h"
#include "PViewData.h"
#include "PViewDataList.h"
#include "PViewOptions.h"
#include "PluginError.h"
#include "PreviousRun.h"
#include "VolumeReplace.h"
#include "discreteRegion.h"

namespace hbgmsh {

namespace {

// A view that exists but does not hide the mesh: switched off, with the range of its values
// (a colour bar reading "1 ... 1" tells nothing: unit vectors get none).
void hideView(PView *v, std::vector<int> &views, double lo, double hi, bool scale)
{
  PViewOptions *o = v->getOptions();
  o->visible = 0;
  o->showScale = scale ? 1 : 0;
  if(hi > lo) {
    o->rangeType = PViewOptions::Custom;
    o->customMin = lo;
    o->customMax = hi;
  }
  views.push_back(v->getTag());
}

// Node data on the tetrahedral mesh while its nodes exist; list data (points) once they are gone.
void addFrameViews(GModel *m, const MeshData &d, const Results &r, bool listBased,
                   std::vector<int> &views)
{
  for(int c = 0; c < 3; c++) {
    const std::string name = format("HexBlocks frame axis %d (%s)", c + 1, r.framesStage.c_str());
    PView *view = nullptr;
    if(!listBased) {
      std::map<int, std::vector<double> > data;
      for(std::size_t i = 0; i < d.nodes.size(); i++) {
        const auto a = frameAxis(&r.frames[4 * i], c);
        data[(int)d.nodes[i]->getNum()] = {a[0], a[1], a[2]};
      }
      view = new PView(name, "NodeData", m, data, 0., 3);
    }
    else {
      auto *list = new PViewDataList();
      for(std::size_t i = 0; i < d.xyz.size() / 3; i++) {
        const auto a = frameAxis(&r.frames[4 * i], c);
        list->VP.insert(list->VP.end(),
                        {d.xyz[3 * i], d.xyz[3 * i + 1], d.xyz[3 * i + 2], a[0], a[1], a[2]});
        list->NbVP++;
      }
      list->setName(name);
      list->finalize();
      view = new PView(list);
    }
    hideView(view, views, 0., 0., false);
  }
}

void addSingularLineView(const Results &r, std::vector<int> &views)
{
  const std::size_t L = r.lineOffsets.size() - 1;
  if(L == 0) {
    Msg::Info("HexBlocks: no singular line, no singular line view");
    return;
  }
  auto *list = new PViewDataList();
  for(std::size_t l = 0; l < L; l++) {
    const double val = r.lineValence[l];
    for(int64_t k = r.lineOffsets[l]; k + 1 < r.lineOffsets[l + 1]; k++) {
      const double *p = &r.lineXyz[3 * k], *q = &r.lineXyz[3 * (k + 1)];
      list->SL.insert(list->SL.end(), {p[0], q[0], p[1], q[1], p[2], q[2], val, val});
      list->NbSL++;
    }
  }
  list->setName("HexBlocks singular lines (valence)");
  list->finalize();
  hideView(new PView(list), views, 3., 5., true);  // valences 3 and 5 (0: feature curves)
}

void addBlockView(GModel *m, const std::vector<MHexahedron *> &hexes, const Results &r,
                  std::vector<int> &views)
{
  std::map<int, std::vector<double> > data;
  for(std::size_t k = 0; k < hexes.size(); k++)
    if(hexes[k]) data[(int)hexes[k]->getNum()] = {(double)r.hexBlock[k]};
  const int last = *std::max_element(r.hexBlock.begin(), r.hexBlock.end());
  hideView(new PView("HexBlocks block id", "ElementData", m, data, 0., 1), views, 0.,
           std::max(1, last), true);
}

// KeepTets = 1: a new discrete volume owning its nodes beside the tetrahedra. Returns its
// physical group (or -1).
int addVolumeBesideTets(GModel *m, const Results &r, GRegion *&gr)
{
  gr = new discreteRegion(m, m->getMaxElementaryNumber(3) + 1);
  m->add(gr);
  const std::size_t nv = r.hexXyz.size() / 3, h = r.hexes.size() / 8;
  std::vector<MVertex *> v(nv);
  gr->mesh_vertices.reserve(nv);
  // Nodes projected onto the CAD are classified there (onWhat, and the parameters of an
  // MFaceVertex / MEdgeVertex) but stay in the hex volume's list: a later re-mesh of the
  // surfaces deletes their mesh_vertices, which would leave the hexahedra with dangling nodes
  // (README.md, "Projection onto the CAD").
  for(std::size_t i = 0; i < nv; i++) {
    const double x = r.hexXyz[3 * i], y = r.hexXyz[3 * i + 1], z = r.hexXyz[3 * i + 2];
    const CadNode c = i < r.hexOnCad.size() ? r.hexOnCad[i] : CadNode();
    if(c.entity && c.entity->dim() == 2) v[i] = new MFaceVertex(x, y, z, c.entity, c.u, c.v);
    else if(c.entity && c.entity->dim() == 1) v[i] = new MEdgeVertex(x, y, z, c.entity, c.u);
    else if(c.entity) v[i] = new MVertex(x, y, z, c.entity);
    else v[i] = new MVertex(x, y, z, gr);
    gr->mesh_vertices.push_back(v[i]);
  }
  std::size_t reversed = 0;
  const int64_t *e = r.hexes.data();
  for(std::size_t k = 0; k < h; k++, e += 8) {
    auto *hex = new MHexahedron(v[e[0]], v[e[1]], v[e[2]], v[e[3]], v[e[4]], v[e[5]], v[e[6]],
                                v[e[7]]);
    if(hex->getVolumeSign() < 0) {
      hex->reverse();
      reversed++;
    }
    gr->hexahedra.push_back(hex);
  }
  if(reversed)
    Msg::Warning("Plugin(HexBlocks): %zu hexahedra had a negative volume and were reversed",
                 reversed);
  Msg::Info("HexBlocks: new volume %d with %zu hexahedra and %zu nodes beside the tetrahedra "
            "(KeepTets = 1)", gr->tag(), h, nv);
  // With physical groups in the model, Save writes only physical elements: the hexahedra
  // need a group of their own. Without any, adding one would drop everything else instead.
  if(m->getMaxPhysicalNumber(-1) <= 0) return -1;
  const int phys = m->getMaxPhysicalNumber(3) + 1;
  gr->addPhysicalEntity(phys);
  m->setPhysicalName("HexBlocks", 3, phys);
  Msg::Info("HexBlocks: hexahedra in physical volume %d \"HexBlocks\"", phys);
  return phys;
}

// KeepTets = 0: the hex mesh in the user's volumes, their surfaces, curves and points.
void replaceTets(GModel *m, const MeshData &d, const Results &r, const HexBoundary &b,
                 std::vector<MHexahedron *> &made)
{
  const ReplaceCounts n = replaceVolumeMesh(m, d.regions, r, b, made);
  if(n.reversed)
    Msg::Warning("Plugin(HexBlocks): %zu hexahedra had a negative volume and were reversed",
                 n.reversed);
  for(GRegion *gr : d.regions)
    Msg::Info("HexBlocks: volume %d now holds %zu hexahedra", gr->tag(), gr->hexahedra.size());
  Msg::Info("HexBlocks: %zu hexahedra (%zu nodes, %zu on surfaces, curves and points); the "
            "surfaces %zu quadrangles (%zu decided by their surface nodes, %zu by the curves "
            "and points they touch, %zu by the nearest boundary triangle, %zu between two "
            "volumes), the curves %zu lines, the points %zu",
            n.hexes, n.nodes, n.onCad, n.quads, b.byMajority, b.byTopology, b.byDistance,
            b.onInterfaces, n.lines, n.points);
  if(n.quads != b.quads.size())
    Msg::Warning("Plugin(HexBlocks): %zu boundary quadrangles lie on no surface of the volumes "
                 "(the surface mesh carried no CAD classification) and are not in the model",
                 b.quads.size() - n.quads);
}

}  // namespace

void commit(GModel *m, const MeshData &d, const Results &r, const HexBoundary &b,
            const CommitOptions &o)
{
  removePreviousResult(m);
  const bool replace = r.haveHexes && !o.keepTets;
  std::vector<int> views;
  std::vector<MHexahedron *> made;
  std::vector<GRegion *> hexRegions = d.regions;
  int added = -1, addedPhysical = -1;
  if(replace) replaceTets(m, d, r, b, made);
  else if(r.haveHexes) {
    GRegion *hexRegion = nullptr;
    addedPhysical = addVolumeBesideTets(m, r, hexRegion);
    added = hexRegion->tag();
    hexRegions = {hexRegion};
  }
  if(r.haveHexes && o.order > 1) {
    Msg::Info("HexBlocks: raising the hexahedral mesh to order %d (Mesh.ElementOrder)", o.order);
    SetOrderN(m, o.order, CTX::instance()->mesh.secondOrderLinear != 0,
              CTX::instance()->mesh.secondOrderIncomplete != 0);
  }
  if(o.createViews && !r.frames.empty()) addFrameViews(m, d, r, replace || d.nodes.empty(), views);
  if(o.createViews && r.haveGraph) addSingularLineView(r, views);
  if(o.createViews && r.haveHexes) {
    // In the volumes, not `made': raising the order replaced those elements.
    made = hexesInResultOrder(m, hexRegions, r);
    addBlockView(m, made, r, views);
  }
  if(!views.empty())
    Msg::Info("HexBlocks: %zu views added, hidden (Tools > Visibility, or View[i].Visible = 1)",
              views.size());
  for(GRegion *t : d.regions) t->deleteVertexArrays();
  m->destroyMeshCaches();
  CTX::instance()->mesh.changed = ENT_ALL;
  rememberRun(m, d, r.haveHexes, replace, added, addedPhysical, views);
}

}  // namespace hbgmsh
