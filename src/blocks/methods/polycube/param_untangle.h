// A polycube map is a least-squares fit: near a chart corner where the boundary turns
// quickly it may leave a few tets inverted in parameter space, which no block grid can be
// mapped back through. Their nodes are moved, in parameter space only, until every tet is
// positive again; a boundary node only within the planes of its charts, so every chart stays
// on its plane (and a node where three axes meet, a polycube corner, stays put).
#pragma once
#include <vector>

#include "frame/frame.h"  // Mat3
#include "mesh/tet_mesh.h"

namespace hb {

// tri_axis: per boundary triangle, the axis its chart is flattened along (-1: the triangle's
// nodes stay). uvw: per node parameters, changed in place. Moves the nodes of non-positive
// tets first and one ring of tets more every second round that leaves some, each
// by a compass search (the steepest descent and the 26 directions to a cube cell's
// neighbours, within its free axes; steps from half its mean parametric edge down to 1/256 of
// it) on Knupp's untangling function: how far its tets' parametric volumes fall
// short of 2% of their physical volumes. Deterministic: nodes in index order. Returns the
// number of tets still not positive (parametric volume <= 1e-8 of the physical one).
Index untangle_param_map(const TetMesh &mesh, const std::vector<int> &tri_axis, std::vector<Vec3> &uvw,
                         int max_rounds = 40);

}  // namespace hb
