// Keeps swept hex nodes on the domain's side: the nodes of a swept outline are pulled back onto
// the tet mesh's side triangles (a polygon through a curved section stands off the surface by
// the sagitta), and the nodes of a swept outline corner onto the feature curve they follow.
#pragma once
#include <array>
#include <vector>

#include "mesh/spatial_grid.h"
#include "mesh/tet_mesh.h"

namespace hb {

class SideProjector {
 public:
  // side_tris: boundary triangles (indices into mesh.boundary_tris) of the side surfaces.
  SideProjector(const TetMesh &mesh, const std::vector<Index> &side_tris);

  // Nearest point of the side triangles: they are among those around the nearest side node and
  // its neighbours (p is within a fraction of an edge of the surface).
  Vec3 onto_surface(const Vec3 &p) const;
  // Nearest point of the feature edges between two side triangles (the curves a swept outline
  // corner follows) around p; onto_surface(p) when there is none.
  Vec3 onto_curve(const Vec3 &p) const;
  // The side triangle nearest p (an index into mesh.boundary_tris) and the barycentric
  // coordinates of the nearest point on it; false when no side triangle is near.
  bool nearest_facet(const Vec3 &p, Index &tri, Vec3 &bary) const;

 private:
  std::vector<Index> ring(const Vec3 &p) const;  // nearest side node and its neighbours
  // f(triangle index, triangle corners) for the side triangles around the ring of p (a
  // triangle may come twice).
  template <class F>
  void for_each_side_tri(const Vec3 &p, const F &f) const {
    for (Index w : ring(p))
      for (Index i = mesh_.node_btri_offsets[size_t(w)]; i < mesh_.node_btri_offsets[size_t(w) + 1]; ++i) {
        const Index t = mesh_.node_btris[size_t(i)];
        if (is_side_[size_t(t)]) f(t, mesh_.boundary_tris[size_t(t)]);
      }
  }

  const TetMesh &mesh_;
  std::vector<Index> nodes_;
  std::vector<char> is_side_;
  SpatialGrid grid_;
};

}  // namespace hb
