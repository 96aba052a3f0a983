// A structured TetMesh made by hand, without Gmsh or the mesh stage: only what the smoother
// reads. Shared by tests/test_smooth.cpp and bench/bench_smooth.cpp.
#pragma once
#include "mesh/tet_mesh.h"

namespace hbtest {

// The edges of an n^3 grid of nodes (unit spacing) whose cubes are split into 6 tets around
// the main diagonal (Freudenthal): the 7 directions with components in {0, 1}. Node kinds from
// the box: corners, box edges (curves), faces (surface, outward normal), inside. The edges are
// sorted and the node -> edge adjacency (CSR, ascending edge ids) is filled, as TetMesh requires.
hb::TetMesh grid_tet_mesh(int n);

}  // namespace hbtest
