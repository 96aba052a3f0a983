// The boundary of the hex mesh as the model's surfaces, curves and points need it: the boundary
// quadrangles with the surface each one lies on, the quadrangles' edges along curves with their
// curve, and the corner nodes with their point. Reads the model's topology, never changes it.
#pragma once

#include "GmshConfig.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "EngineResults.h"
#include "ModelInput.h"

class GModel;

namespace hbgmsh {

struct BoundaryQuad {
  std::array<int64_t, 4> v;  // hex node indices, ordered so that the normal points out of the hex
  int surface;               // Gmsh tag of the surface; -1 when no surface could be decided
};

struct BoundaryEdge {
  int64_t a, b;  // hex node indices
  int curve;     // Gmsh tag of the curve
};

struct BoundaryPoint {
  int64_t node;  // hex node index
  int point;     // Gmsh tag of the point
};

struct HexBoundary {
  std::vector<BoundaryQuad> quads;
  std::vector<BoundaryEdge> edges;
  std::vector<BoundaryPoint> points;
  std::size_t byMajority = 0;  // quads whose surface nodes named their surface
  std::size_t byTopology = 0;  // quads with curve/corner nodes only, decided by the entities they
                               // all touch
  std::size_t byDistance = 0;  // decided by the nearest boundary triangle of the candidates
  std::size_t undecided = 0;   // no surface (the input had no classification)
  std::size_t onInterfaces = 0;  // quads between the hexes of two volumes, on the surface
                                 // the two volumes share
};

// r: the engine's hexes with their node classes and entities; d: the tet input (its classified
// boundary triangles and feature segments break ties). A quad's surface is the one most of its
// surface nodes lie on; a quad whose nodes are all on curves and corners takes the one surface
// all their entities touch, or the surface of the boundary triangle nearest to its centroid.
// Between two volumes (r.hexVolume), the hex faces that two hexes of different volumes share
// are quads of the surface both volumes bound (of several, the one whose triangle is nearest).
HexBoundary findHexBoundary(GModel *m, const MeshData &d, const Results &r);

// The quads between two volumes alone (the faces two hexes of different volumes share), each on
// its surface as findHexBoundary puts it.
std::vector<BoundaryQuad> interfaceQuads(GModel *m, const MeshData &d, const Results &r);

}  // namespace hbgmsh
