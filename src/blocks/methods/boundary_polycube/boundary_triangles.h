// What the polycube labelling reads of each boundary triangle: its unit outward normal, its
// area, and the triangles across its three edges with those edges' lengths.
#pragma once
#include <array>
#include <vector>

#include "frame/frame.h"
#include "mesh/tet_mesh.h"

namespace hb {

struct BoundaryTriangles {
  std::vector<Vec3> normal;                        // unit outward normal per triangle
  std::vector<double> area;                        // per triangle
  std::vector<std::array<Index, 3>> neighbour;     // across each edge (face_edges order), -1 at none
  std::vector<std::array<double, 3>> edge_length;  // of those edges
};

BoundaryTriangles boundary_triangles(const TetMesh &mesh);

// Direction of label L (2k: +a_k, 2k+1: -a_k) of frame (axes as columns).
inline Vec3 label_direction(const Mat3 &frame, int label) {
  const Vec3 a = frame.col(label / 2);
  return label % 2 == 0 ? a : Vec3(-a);
}

}  // namespace hb
