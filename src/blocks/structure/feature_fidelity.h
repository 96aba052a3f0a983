// Whether a hex mesh keeps the features of the tet mesh it fills: every sharp corner a hex
// node, every feature edge followed by hex edges on the boundary. Measured from the geometry
// alone (whatever method made the hexes and however it classified their nodes), as HexMe and
// the independent judge count them: a corner is kept when a hex node lies on it (within 1e-6 of
// the mesh's size), a feature edge when its points at a quarter, a half and three quarters
// lie within 0.15 of a hex size of an edge of the hexes' boundary quads.
#pragma once
#include "blocks/block_mesh.h"

namespace hb {

struct FeatureFidelity {
  int corners = 0, corners_kept = 0;
  int feature_edges = 0, feature_edges_kept = 0;
  // Every sharp corner and every feature edge kept.
  bool all_kept() const { return corners_kept == corners && feature_edges_kept == feature_edges; }
};

FeatureFidelity feature_fidelity(const TetMesh &mesh, const BlockMeshResult &hexes);

}  // namespace hb
