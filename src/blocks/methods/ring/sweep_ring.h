// Ring slice: closed sweeps (a solid torus with a loop direction and no caps: a round torus, a
// square ring). The ring is cut open along one planar section (ring_cut.h) into a sweep between
// two caps lying on top of each other; the frames are carried over to the cut tets and
// re-smoothed there (the new caps are boundary surfaces the frames must align with), the cut
// domain is swept like any curved sweep (the harmonic coordinate between the two sides of the
// cut is the ring's periodic angle), and the last layer is closed onto the first: what a
// streamline misses of its start (the return map of the sweep) is spread linearly over the
// layers, refused when it exceeds a third of a hex. The swept 2D blocks are split into
// kRingSegments segments along the loop so that every block has 8 distinct corners. When the
// field's lines fit no sweep at any section tried, the section's own layout (a disc's O-grid,
// an annulus's cuts, a polygon's corners) is swept instead, every inner line ignored.
#pragma once
#include <cstddef>

#include "blocks/block_mesh.h"

namespace hb {

inline constexpr int kRingSegments = 4;
// Sections tried, the farthest from the field's singular nodes first (sweep_ring.cpp).
inline constexpr size_t kRingSectionsTried = 3;

// Throws NotImplemented (with the reasons) when the domain is no ring or both sweeps fail at
// every section tried. graph: the field's, for where not to cut.
// hex_size: the ring's resolved hex edge length (> 0), also that of the sweep of its cut (whose
// split tets are smaller); params (the caller's) for the stages run on the cut.
BlockMeshResult mesh_ring_blocks(const TetMesh &mesh, const FrameField &field, const SingularityGraph &graph,
                                 const Params &params, double hex_size, const Progress &progress);

}  // namespace hb
