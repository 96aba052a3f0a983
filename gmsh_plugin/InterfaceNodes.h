// The hex nodes on the surfaces, curves and points between volumes. The engine holds them on its
// tets' interfaces, which are inside its mesh, and reports them as block nodes; here they get
// the CAD entity they lie on, so that the CAD projection moves them onto the exact geometry (a
// ball inside a box keeps its volume) and the commit gives an inner curve its lines and an inner
// point its node (Gmsh's Mesh 2 after the plugin needs both). Reads the model only.
#pragma once

#include "GmshConfig.h"

#include <cstddef>

#include "EngineResults.h"
#include "ModelInput.h"

class GModel;

namespace hbgmsh {

struct InterfaceNodeStats {
  std::size_t onSurfaces = 0, onCurves = 0, onPoints = 0;
};

// Changes r.hexClass and r.hexEntity of the interface nodes (nothing on a model of one volume
// or without classification): a node of the quads between two volumes is on their surface; a
// node at a vertex of an inner curve's segment, or the node joined by hex edges to both its
// vertices' nodes (the tet split's middle of the segment), is on that curve; a node at an inner
// point's vertex is on that point.
InterfaceNodeStats classifyInterfaceNodes(GModel *m, const MeshData &d, Results &r);

}  // namespace hbgmsh
