// Pulling hex nodes onto a faceted side surface moves them by up to a chord's sagitta; where a
// quad is narrower than that (a separatrix running within 1e-3 of a hole, a thin ring of an
// O-grid), its hexes fold. Shared by the sweeps and the stepped extrusions.
#pragma once
#include <vector>

#include "blocks/block_mesh.h"

namespace hb {

// Every node of a hex with a non-positive scaled Jacobian gets back its position before the
// projection (unprojected, per node of out.nodes): off the facets by less than a sagitta.
// Three rounds (a restored node may fold a neighbour's hex back). Returns the number of nodes
// restored.
int restore_folding_projections(const std::vector<Vec3> &unprojected, BlockMeshResult &out);

}  // namespace hb
