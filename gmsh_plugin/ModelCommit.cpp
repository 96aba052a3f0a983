// See ModelCommit.h.
#include "ModelCommit.h"

#include <map>
#include <string>
#include <vector>

#include "Context.h"
#include "FrameAxis.h"
#include "GModel.h"
#include "GRegion.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "MHexahedron.h"
#include "MVertex.h"
#include "PView.h"
#include "PViewData.h"
#include "PViewDataList.h"
#include "PluginError.h"
#include "discreteRegion.h"

namespace hbgmsh {

void commit(GModel *m, const MeshData &d, const Results &r, bool createViews, bool keepTets)
{
  const bool dropTets = r.haveHexes && !keepTets;

  if(createViews && !r.frames.empty()) {
    for(int c = 0; c < 3; c++) {
      const std::string name =
        format("HexBlocks frame axis %d (%s)", c + 1, r.framesStage.c_str());
      if(!dropTets) {
        // Node data on the tetrahedral mesh: one vector per node.
        std::map<int, std::vector<double> > data;
        for(std::size_t i = 0; i < d.nodes.size(); i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          data[(int)d.nodes[i]->getNum()] = {a[0], a[1], a[2]};
        }
        new PView(name, "NodeData", m, data, 0., 3);
      }
      else {
        // The tetrahedra are about to be deleted: a list-based view does not refer to them.
        auto *list = new PViewDataList();
        for(std::size_t i = 0; i < d.nodes.size(); i++) {
          const auto a = frameAxis(&r.frames[4 * i], c);
          list->VP.insert(list->VP.end(), {d.xyz[3 * i], d.xyz[3 * i + 1], d.xyz[3 * i + 2],
                                           a[0], a[1], a[2]});
          list->NbVP++;
        }
        list->setName(name);
        list->finalize();
        new PView(list);
      }
    }
  }

  if(createViews && r.haveGraph) {
    const std::size_t L = r.lineOffsets.size() - 1;
    if(L == 0)
      Msg::Info("HexBlocks: no singular line, no singular line view");
    else {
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
      new PView(list);
    }
  }

  if(r.haveHexes) {
    auto *gr = new discreteRegion(m, m->getMaxElementaryNumber(3) + 1);
    m->add(gr);
    const std::size_t nv = r.hexXyz.size() / 3, h = r.hexes.size() / 8;
    std::vector<MVertex *> v(nv);
    gr->mesh_vertices.reserve(nv);
    // Nodes projected onto the CAD are classified there (onWhat, and the parameters of an
    // MFaceVertex / MEdgeVertex) but stay in the hex volume's list: a later re-mesh of the
    // surfaces deletes their mesh_vertices, which would leave the hexahedra with dangling nodes
    // (README.md, "Projection onto the CAD").
    std::size_t onCad = 0;
    for(std::size_t i = 0; i < nv; i++) {
      const double x = r.hexXyz[3 * i], y = r.hexXyz[3 * i + 1], z = r.hexXyz[3 * i + 2];
      const CadNode c = i < r.hexOnCad.size() ? r.hexOnCad[i] : CadNode();
      if(c.entity && c.entity->dim() == 2) v[i] = new MFaceVertex(x, y, z, c.entity, c.u, c.v);
      else if(c.entity && c.entity->dim() == 1) v[i] = new MEdgeVertex(x, y, z, c.entity, c.u);
      else if(c.entity) v[i] = new MVertex(x, y, z, c.entity);
      else v[i] = new MVertex(x, y, z, gr);
      onCad += c.entity != nullptr;
      gr->mesh_vertices.push_back(v[i]);
    }
    gr->hexahedra.reserve(h);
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
    // With physical groups in the model, Save writes only physical elements: the hexahedra
    // need a group of their own. Without any, adding one would drop everything else instead.
    if(m->getMaxPhysicalNumber(-1) > 0) {
      const int phys = m->getMaxPhysicalNumber(3) + 1;
      gr->addPhysicalEntity(phys);
      m->setPhysicalName("HexBlocks", 3, phys);
      Msg::Info("HexBlocks: hexahedra in physical volume %d \"HexBlocks\"", phys);
    }
    if(dropTets)
      for(GRegion *t : d.regions) t->deleteMesh();  // its nodes too; also drops vertex arrays
    gr->deleteVertexArrays();
    Msg::Info("HexBlocks: volume %d with %zu hexahedra and %zu nodes (%zu on CAD entities)",
              gr->tag(), h, nv, onCad);

    if(createViews) {
      std::map<int, std::vector<double> > data;
      for(std::size_t k = 0; k < h; k++)
        data[(int)gr->hexahedra[k]->getNum()] = {(double)r.hexBlock[k]};
      new PView("HexBlocks block id", "ElementData", m, data, 0., 1);
    }
  }
  for(GRegion *t : d.regions) t->deleteVertexArrays();
  m->destroyMeshCaches();
  CTX::instance()->mesh.changed = ENT_ALL;
}

}  // namespace hbgmsh
