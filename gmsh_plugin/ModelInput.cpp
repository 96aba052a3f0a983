// See ModelInput.h.
#include "ModelInput.h"

#include <algorithm>
#include <array>
#include <unordered_map>

#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GRegion.h"
#include "GmshMessage.h"
#include "MLine.h"
#include "MTetrahedron.h"
#include "MTriangle.h"
#include "MVertex.h"
#include "PluginError.h"

namespace hbgmsh {

namespace {

using FaceKey = std::array<int64_t, 3>;

FaceKey faceKey(int64_t a, int64_t b, int64_t c)
{
  FaceKey k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

}  // namespace

MeshData readModel(GModel *m, int volumeTag)
{
  MeshData d;
  bool volumeFound = false;
  for(auto it = m->firstRegion(); it != m->lastRegion(); ++it) {
    GRegion *gr = *it;
    if(volumeTag >= 0 && gr->tag() != volumeTag) continue;
    volumeFound = true;
    if(gr->tetrahedra.empty()) {
      if(volumeTag >= 0)
        throw PluginError(format("volume %d has no tetrahedra (mesh it in 3D first)", volumeTag));
      continue;
    }
    if(gr->getNumMeshElements() != gr->tetrahedra.size())
      throw PluginError(format("volume %d also has non-tetrahedral elements; HexBlocks needs a "
                               "purely tetrahedral mesh",
                               gr->tag()));
    d.regions.push_back(gr);
    d.order = std::max(d.order, gr->tetrahedra.front()->getPolynomialOrder());
  }
  if(volumeTag >= 0 && !volumeFound)
    throw PluginError(format("the model has no volume %d", volumeTag));
  if(d.regions.empty())
    throw PluginError("the model has no tetrahedra: mesh it in 3D first (Mesh 3)");

  std::unordered_map<MVertex *, int64_t> index;
  std::vector<int32_t> nodeRegion;
  auto nodeIndex = [&](MVertex *v, GRegion *gr) -> int64_t {
    auto ins = index.emplace(v, (int64_t)d.nodes.size());
    if(ins.second) {
      d.nodes.push_back(v);
      d.xyz.push_back(v->x());
      d.xyz.push_back(v->y());
      d.xyz.push_back(v->z());
      GEntity *ge = v->onWhat();
      d.dim.push_back(ge ? ge->dim() : 3);
      d.tag.push_back(ge ? ge->tag() : gr->tag());
      nodeRegion.push_back(gr->tag());
    }
    return ins.first->second;
  };
  for(GRegion *gr : d.regions) {
    d.tets.reserve(d.tets.size() + 4 * gr->tetrahedra.size());
    for(MTetrahedron *t : gr->tetrahedra)
      for(int i = 0; i < 4; i++) d.tets.push_back(nodeIndex(t->getVertex(i), gr));
  }

  // Boundary faces of the tetrahedra: the faces that belong to exactly one tetrahedron.
  const std::size_t nt = d.tets.size() / 4;
  std::vector<FaceKey> faces;
  faces.reserve(4 * nt);
  static const int tetFace[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for(std::size_t t = 0; t < nt; t++)
    for(const auto &f : tetFace)
      faces.push_back(faceKey(d.tets[4 * t + f[0]], d.tets[4 * t + f[1]], d.tets[4 * t + f[2]]));
  std::sort(faces.begin(), faces.end());
  std::vector<FaceKey> boundary;
  for(std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while(j < faces.size() && faces[j] == faces[i]) j++;
    if(j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
  d.numBoundaryFaces = boundary.size();
  std::vector<char> onBoundary(d.nodes.size(), 0);
  for(const FaceKey &f : boundary)
    for(int64_t v : f) onBoundary[v] = 1;

  // Classified boundary triangles: each boundary face must be listed exactly once.
  std::vector<char> matched(boundary.size(), 0);
  bool consistent = true;
  for(auto it = m->firstFace(); it != m->lastFace() && consistent; ++it) {
    GFace *gf = *it;
    for(MTriangle *t : gf->triangles) {
      int64_t v[3];
      bool inMesh = true;
      for(int i = 0; i < 3; i++) {
        auto f = index.find(t->getVertex(i));
        if(f == index.end()) {
          inMesh = false;
          break;
        }
        v[i] = f->second;
      }
      if(!inMesh) continue;
      const FaceKey k = faceKey(v[0], v[1], v[2]);
      auto pos = std::lower_bound(boundary.begin(), boundary.end(), k);
      if(pos == boundary.end() || *pos != k) continue;  // an inner surface between volumes
      char &seen = matched[pos - boundary.begin()];
      if(seen) {
        consistent = false;
        break;
      }
      seen = 1;
      d.tri.insert(d.tri.end(), v, v + 3);
      d.triTag.push_back(gf->tag());
    }
  }
  const std::size_t numMatched = std::count(matched.begin(), matched.end(), 1);
  if(consistent && numMatched == boundary.size()) {
    // Nodes on inner surfaces/curves between volumes are inner nodes of the tet mesh.
    for(std::size_t i = 0; i < d.nodes.size(); i++) {
      if(!onBoundary[i] && d.dim[i] < 3) {
        d.dim[i] = 3;
        d.tag[i] = nodeRegion[i];
      }
      if(onBoundary[i] && d.dim[i] == 3) consistent = false;  // unclassified boundary node
    }
  }
  else
    consistent = false;

  if(consistent) {
    for(auto it = m->firstEdge(); it != m->lastEdge(); ++it) {
      GEdge *ge = *it;
      for(MLine *l : ge->lines) {
        auto a = index.find(l->getVertex(0)), b = index.find(l->getVertex(1));
        if(a == index.end() || b == index.end()) continue;
        if(!onBoundary[a->second] || !onBoundary[b->second]) continue;
        d.seg.push_back(a->second);
        d.seg.push_back(b->second);
        d.segTag.push_back(ge->tag());
      }
    }
    d.classified = true;
  }
  else {
    Msg::Warning("Plugin(HexBlocks): the surface mesh does not match the boundary of the "
                 "tetrahedra (%zu of %zu boundary faces classified); HexBlocks will find the "
                 "features from FeatureAngle",
                 numMatched, boundary.size());
    d.tri.clear();
    d.triTag.clear();
  }
  return d;
}

}  // namespace hbgmsh
