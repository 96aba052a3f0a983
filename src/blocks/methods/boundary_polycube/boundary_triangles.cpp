#include "blocks/methods/boundary_polycube/boundary_triangles.h"

namespace hb {

BoundaryTriangles boundary_triangles(const TetMesh &mesh) {
  const size_t nb = mesh.boundary_tris.size();
  BoundaryTriangles b;
  b.normal.resize(nb);
  b.area.resize(nb);
  b.neighbour.resize(nb);
  b.edge_length.resize(nb);
  for (size_t t = 0; t < nb; ++t) {
    const auto &v = mesh.boundary_tris[t];
    const Vec3 c = (mesh.points[v[1]] - mesh.points[v[0]]).cross(mesh.points[v[2]] - mesh.points[v[0]]);
    b.area[t] = 0.5 * c.norm();
    b.normal[t] = b.area[t] > 0 ? Vec3(c.normalized()) : Vec3::Zero();
    const auto &fe = mesh.face_edges[size_t(mesh.boundary_faces[t])];
    for (int i = 0; i < 3; ++i) {
      const Index e = fe[size_t(i)];
      const auto &pair = mesh.edge_boundary_tris[size_t(e)];
      b.neighbour[t][size_t(i)] = pair[0] == Index(t) ? pair[1] : pair[0];
      const auto &ev = mesh.edges[size_t(e)];
      b.edge_length[t][size_t(i)] = (mesh.points[ev[1]] - mesh.points[ev[0]]).norm();
    }
  }
  return b;
}

}  // namespace hb
