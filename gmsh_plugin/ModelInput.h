// Reading the Gmsh model into the engine's mesh input: the tetrahedra of every volume (or of one),
// 0-based node indices, and the CAD classification of the nodes, boundary triangles and feature
// segments when the surface mesh covers the tets' boundary exactly once. Reads, never changes.
#pragma once

#include "GmshConfig.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class GModel;
class GRegion;
class MVertex;

namespace hbgmsh {

struct MeshData {
  std::vector<GRegion *> regions;
  std::vector<MVertex *> nodes;       // index -> Gmsh node; empty for a remembered input
                                      // (PreviousRun), whose nodes are gone
  std::vector<double> xyz;            // 3 per node
  std::vector<int64_t> tets;          // 4 per tet, 0-based
  std::vector<int32_t> tetRegion;     // per tet, the tag of its volume (hb_set_tet_volumes)
  std::vector<int32_t> dim, tag;      // CAD classification per node
  std::vector<int64_t> tri;           // boundary triangles, 3 each
  std::vector<int32_t> triTag;
  std::vector<int64_t> innerTri;      // triangles of surfaces between two volumes, 3 each
  std::vector<int32_t> innerTriTag;   // (not passed to the engine: they are inside the tets)
  std::vector<int64_t> innerSeg;      // segments of curves inside the tets (where volumes meet),
  std::vector<int32_t> innerSegTag;   // 2 each, with their curve (kept aside like innerTri)
  std::vector<int64_t> innerPoint;    // nodes of points inside the tets, with their point
  std::vector<int32_t> innerPointTag;
  std::vector<int64_t> seg;           // feature segments, 2 each
  std::vector<int32_t> segTag;
  bool classified = false;            // tri/dim/tag/seg are consistent and passed to the engine
  int order = 1;                      // the tetrahedra's order (only their corners are read)
  std::size_t numBoundaryFaces = 0;
};

// volumeTag < 0: every volume meshed with tetrahedra. Throws a PluginError when there is nothing
// to convert; an inconsistent surface mesh only drops the classification (with a warning).
MeshData readModel(GModel *m, int volumeTag);

}  // namespace hbgmsh
