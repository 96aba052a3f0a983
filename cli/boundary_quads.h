// The boundary quadrangles of the hex mesh with the input surface each lies on, for the .msh's
// surface entities and groups.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "input_mesh.h"

namespace hbcli {

struct SurfaceQuads {
  std::vector<std::array<int64_t, 4>> quads;  // hex node indices, normal out of the hex
  std::vector<int32_t> surface;               // per quad: the input surface tag (> 0)
};

// hexes: 8 per hex (Gmsh order); node_class / node_entity: HB_ARRAY_HEX_NODE_CLASS / _ENTITY
// (null when the library gives none). A quad lies on the surface most of its surface nodes name;
// otherwise on the surface of the input boundary triangle nearest to its centroid; 1 when the
// input has no surfaces. hex_volume (HB_ARRAY_HEX_VOLUME, or null): the faces two hexes of
// different volumes share are quads too, on the surface of the nearest input triangle between
// volumes (seen from the hex of the smaller volume tag).
SurfaceQuads boundary_quads(const double *hex_xyz, const int64_t *hexes, int64_t num_hexes,
                            const int32_t *node_class, const int32_t *node_entity, const int32_t *hex_volume,
                            const TetInput &input);

}  // namespace hbcli
