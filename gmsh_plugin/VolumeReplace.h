// The hexahedra replacing the tetrahedra in the user's own volume entity (KeepTets = 0): the
// volume gets the hexahedra, each of its surfaces the boundary quadrangles on it, each curve the
// quadrangles' edges along it, each point its corner node; the nodes are shared and owned the way
// Gmsh's own meshers own them (a boundary node by its surface, curve or point), so the model's
// physical groups hold the hex mesh and a later Mesh 1/2/3 re-meshes it like Gmsh's own.
#pragma once

#include "GmshConfig.h"

#include <cstddef>
#include <vector>

#include "EngineResults.h"
#include "HexBoundary.h"
#include "ModelInput.h"

class GModel;
class GRegion;
class MHexahedron;

namespace hbgmsh {

// Before the engine runs: throws a PluginError when the mesh of the volume's surfaces, curves or
// points is also used by a meshed entity outside it (a neighbour volume, a free surface), which
// replacing it would leave with deleted nodes, or when its surfaces are meshed but their
// triangles do not match the tets' boundary (classified false), so that no quadrangle could be
// put on them.
void checkReplaceable(const std::vector<GRegion *> &regions, bool classified);

struct ReplaceCounts {
  std::size_t hexes = 0, quads = 0, lines = 0, points = 0, nodes = 0, onCad = 0, reversed = 0;
};

// The volume hex k of r goes into: its r.hexVolume where that is one of the regions, else the first.
GRegion *regionOfHex(GModel *m, const std::vector<GRegion *> &regions, const Results &r,
                     std::size_t k);

// The volumes' hexahedra in the order of r's hexes (after replaceVolumeMesh, and after Gmsh
// raised their order, which replaces every element but keeps each volume's order).
std::vector<MHexahedron *> hexesInResultOrder(GModel *m, const std::vector<GRegion *> &regions,
                                              const Results &r);

// Deletes the mesh of the volumes and of their surfaces, curves and points and puts the hex mesh
// there: each hex in its volume (r.hexVolume), the quads between two volumes on the surface they
// share, whose nodes both volumes' hexes use. made: the hexahedra, in the order of r's hexes.
ReplaceCounts replaceVolumeMesh(GModel *m, const std::vector<GRegion *> &regions,
                                const Results &r, const HexBoundary &b,
                                std::vector<MHexahedron *> &made);

}  // namespace hbgmsh
