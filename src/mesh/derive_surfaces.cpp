// Surfaces without a CAD classification: boundary triangles grouped by flood fill across the
// edges where the surface turns by less than the feature angle. A sharp edge is thus an edge
// between two groups; a sharp crease that dies out inside one group stays inside it (it is
// not a feature edge: both sides belong to the same surface).
#include <cmath>
#include <deque>

#include "mesh/mesh_internal.h"

namespace hb {
namespace detail {

std::vector<Vec3> unit_tri_normals(const TetMesh &m) {
  std::vector<Vec3> n(m.boundary_tris.size());
  for (size_t i = 0; i < n.size(); ++i) {
    const Vec3 a = area_normal(m, m.boundary_tris[i]);
    const double len = a.norm();
    n[i] = len > 0 ? Vec3(a / len) : Vec3::Zero();
  }
  return n;
}

void derive_surfaces(TetMesh &m, double feature_angle_deg) {
  const size_t nb = m.boundary_tris.size();
  const std::vector<Vec3> n = unit_tri_normals(m);
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180.0);
  m.boundary_tri_surface.assign(nb, -1);
  Index next_id = 0;
  std::deque<Index> queue;
  // Seeds in ascending triangle order and a FIFO: surface ids do not depend on anything but
  // the mesh.
  for (size_t seed = 0; seed < nb; ++seed) {
    if (m.boundary_tri_surface[seed] >= 0) continue;
    const Index id = next_id++;
    m.boundary_tri_surface[seed] = id;
    queue.push_back(Index(seed));
    while (!queue.empty()) {
      const Index t = queue.front();
      queue.pop_front();
      for (Index e : m.face_edges[size_t(m.boundary_faces[size_t(t)])]) {
        const auto &two = m.edge_boundary_tris[size_t(e)];
        const Index o = two[0] == t ? two[1] : two[0];
        if (m.boundary_tri_surface[size_t(o)] >= 0) continue;
        if (n[size_t(t)].dot(n[size_t(o)]) < cos_limit) continue;  // sharp: stop here
        m.boundary_tri_surface[size_t(o)] = id;
        queue.push_back(o);
      }
    }
  }
  m.num_surfaces = int(next_id);
  m.surface_cad_tag.resize(size_t(next_id));
  for (Index s = 0; s < next_id; ++s) m.surface_cad_tag[size_t(s)] = s;
}

}  // namespace detail
}  // namespace hb
