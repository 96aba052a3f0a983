// Element measures computed by the tool itself: the scaled Jacobian of a hex (Verdict's
// corner definition) and signed volumes.
#pragma once
#include <cstdint>

namespace hbcli {

// Minimum over the 8 corners of det[e1 e2 e3] of the three normalised edges leaving the
// corner (Gmsh/VTK order: 0-3 bottom, 4-7 top). 1 for a cube, <= 0 for an inverted corner.
double hex_scaled_jacobian(const double *xyz, const int64_t *hex);

// Volume of a hex whose faces may be warped: each face is split into 4 triangles about its
// centroid (divergence theorem), so that neighbours agree on shared faces.
double hex_volume(const double *xyz, const int64_t *hex);

double tet_volume(const double *xyz, const int64_t *tet);  // signed

}  // namespace hbcli
