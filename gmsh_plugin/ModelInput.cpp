// See ModelInput.h.
#include "ModelInput.h"

#include <algorithm>
#include <array>
#include <utility>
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

using NodeIndex = std::unordered_map<MVertex *, int64_t>;

// The volumes to read: volumeTag's, or every volume meshed with tetrahedra.
void findRegions(GModel *m, int volumeTag, MeshData &d)
{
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
}

// The tets of the regions with their nodes (each once, with its classification) and volumes;
// nodeRegion: per node, the volume of the first tet that uses it.
void readTets(MeshData &d, NodeIndex &index, std::vector<int32_t> &nodeRegion)
{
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
    d.tetRegion.reserve(d.tetRegion.size() + gr->tetrahedra.size());
    for(MTetrahedron *t : gr->tetrahedra) {
      for(int i = 0; i < 4; i++) d.tets.push_back(nodeIndex(t->getVertex(i), gr));
      d.tetRegion.push_back(gr->tag());
    }
  }
}

// Every face of the tets (sorted, a face of two tets twice) and the boundary faces, those of
// exactly one tet.
void tetFaces(const MeshData &d, std::vector<FaceKey> &faces, std::vector<FaceKey> &boundary)
{
  const std::size_t nt = d.tets.size() / 4;
  faces.reserve(4 * nt);
  static const int tetFace[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for(std::size_t t = 0; t < nt; t++)
    for(const auto &f : tetFace)
      faces.push_back(faceKey(d.tets[4 * t + f[0]], d.tets[4 * t + f[1]], d.tets[4 * t + f[2]]));
  std::sort(faces.begin(), faces.end());
  for(std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while(j < faces.size() && faces[j] == faces[i]) j++;
    if(j - i == 1) boundary.push_back(faces[i]);
    i = j;
  }
}

// The surfaces' triangles on the tets: boundary faces into d.tri (false when one is listed
// twice), faces between two volumes into d.innerTri. Returns how many boundary faces matched.
std::size_t matchTriangles(GModel *m, const NodeIndex &index, const std::vector<FaceKey> &faces,
                           const std::vector<FaceKey> &boundary, MeshData &d, bool &consistent)
{
  std::vector<char> matched(boundary.size(), 0);
  consistent = true;
  for(auto it = m->firstFace(); it != m->lastFace() && consistent; ++it) {
    GFace *gf = *it;
    for(MTriangle *t : gf->triangles) {
      int64_t v[3];
      bool inMesh = true;
      for(int i = 0; i < 3 && inMesh; i++) {
        auto f = index.find(t->getVertex(i));
        inMesh = f != index.end();
        if(inMesh) v[i] = f->second;
      }
      if(!inMesh) continue;
      const FaceKey k = faceKey(v[0], v[1], v[2]);
      auto pos = std::lower_bound(boundary.begin(), boundary.end(), k);
      if(pos == boundary.end() || *pos != k) {  // an inner surface between volumes
        if(std::binary_search(faces.begin(), faces.end(), k)) {
          d.innerTri.insert(d.innerTri.end(), v, v + 3);
          d.innerTriTag.push_back(gf->tag());
        }
        continue;
      }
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
  return std::count(matched.begin(), matched.end(), 1);
}

// The curves' segments on the boundary into d.seg, those inside the tets into d.innerSeg; the
// points inside the tets into d.innerPoint.
void readSegments(GModel *m, const NodeIndex &index, const std::vector<char> &onBoundary,
                  MeshData &d)
{
  for(auto it = m->firstEdge(); it != m->lastEdge(); ++it) {
    GEdge *ge = *it;
    for(MLine *l : ge->lines) {
      auto a = index.find(l->getVertex(0)), b = index.find(l->getVertex(1));
      if(a == index.end() || b == index.end()) continue;
      const bool outer = onBoundary[a->second] && onBoundary[b->second];
      (outer ? d.seg : d.innerSeg).push_back(a->second);
      (outer ? d.seg : d.innerSeg).push_back(b->second);
      (outer ? d.segTag : d.innerSegTag).push_back(ge->tag());
    }
  }
  for(auto it = m->firstVertex(); it != m->lastVertex(); ++it)
    for(MVertex *v : (*it)->mesh_vertices) {
      auto f = index.find(v);
      if(f == index.end() || onBoundary[f->second]) continue;
      d.innerPoint.push_back(f->second);
      d.innerPointTag.push_back((*it)->tag());
    }
}

// Volumes that touch without sharing their mesh (boxes side by side, not fragmented): boundary
// nodes of different volumes at one place. Their hex meshes cannot conform there, so the user is
// told how to make them share it.
void warnTouchingVolumes(const MeshData &d, const std::vector<char> &onBoundary,
                         const std::vector<int32_t> &nodeRegion)
{
  if(d.regions.size() < 2) return;
  std::vector<std::pair<std::array<double, 3>, int64_t> > at;
  for(std::size_t i = 0; i < onBoundary.size(); i++)
    if(onBoundary[i]) at.push_back({{d.xyz[3 * i], d.xyz[3 * i + 1], d.xyz[3 * i + 2]}, (int64_t)i});
  std::sort(at.begin(), at.end());
  std::size_t twice = 0;
  int a = 0, b = 0;
  for(std::size_t k = 1; k < at.size(); k++)
    if(at[k].first == at[k - 1].first && nodeRegion[at[k].second] != nodeRegion[at[k - 1].second]) {
      if(twice++ == 0) a = nodeRegion[at[k - 1].second], b = nodeRegion[at[k].second];
    }
  if(twice)
    Msg::Warning("Plugin(HexBlocks): volumes %d and %d touch without sharing their mesh (%zu "
                 "boundary nodes at the place of another volume's): their hexahedra will not "
                 "conform there; fragment the volumes (BooleanFragments) so that they share "
                 "their surfaces",
                 a, b, twice);
}

}  // namespace

MeshData readModel(GModel *m, int volumeTag)
{
  MeshData d;
  findRegions(m, volumeTag, d);
  NodeIndex index;
  std::vector<int32_t> nodeRegion;
  readTets(d, index, nodeRegion);
  std::vector<FaceKey> faces, boundary;
  tetFaces(d, faces, boundary);
  d.numBoundaryFaces = boundary.size();
  std::vector<char> onBoundary(d.nodes.size(), 0);
  for(const FaceKey &f : boundary)
    for(int64_t v : f) onBoundary[v] = 1;
  warnTouchingVolumes(d, onBoundary, nodeRegion);

  // Classified boundary triangles: each boundary face must be listed exactly once.
  bool consistent = true;
  const std::size_t numMatched = matchTriangles(m, index, faces, boundary, d, consistent);
  consistent = consistent && numMatched == boundary.size();
  // Nodes on inner surfaces/curves between volumes are inner nodes of the tet mesh.
  for(std::size_t i = 0; consistent && i < d.nodes.size(); i++) {
    if(!onBoundary[i] && d.dim[i] < 3) {
      d.dim[i] = 3;
      d.tag[i] = nodeRegion[i];
    }
    if(onBoundary[i] && d.dim[i] == 3) consistent = false;  // unclassified boundary node
  }
  if(consistent) {
    readSegments(m, index, onBoundary, d);
    d.classified = true;
    return d;
  }
  Msg::Warning("Plugin(HexBlocks): the surface mesh does not match the boundary of the "
               "tetrahedra (%zu of %zu boundary faces classified); HexBlocks will find the "
               "features from FeatureAngle",
               numMatched, boundary.size());
  d.tri.clear();
  d.triTag.clear();
  return d;
}

}  // namespace hbgmsh
