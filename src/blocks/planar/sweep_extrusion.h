// Sweep slice, step 0: is the domain a right prism (an extrusion along a unit axis d)? Two
// planar caps with outward normals -d (bottom) and +d (top), every other surface parallel to
// d, and every boundary node projecting onto the bottom cap's outline or into the caps: then
// a quad mesh of the bottom cap, swept along d, is a hex mesh of the domain.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "mesh/tet_mesh.h"

namespace hb {

struct Extrusion {
  // Right-handed frame: e1 x e2 = d, d points from the bottom cap to the top.
  Vec3 d = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  Vec3 origin = Vec3::Zero();  // a point of the bottom cap plane
  double height = 0; // distance between the cap planes
  std::vector<Index> lateral_tris;  // boundary triangles (indices into boundary_tris) off the caps
  // Outline loops of each cap (mesh node ids, closed: the last connects to the first), oriented
  // so that the cap lies on their left in the (e1, e2) plane.
  std::vector<std::vector<Index>> outline[2];  // [0] bottom, [1] top

  Vec2 to2d(const Vec3 &p) const {
    const Vec3 q = p - origin;
    return {q.dot(e1), q.dot(e2)};
  }
  double level(const Vec3 &p) const { return (p - origin).dot(d); }
  Vec3 to3d(const Vec2 &q, double w) const { return origin + q.x() * e1 + q.y() * e2 + w * d; }
};

// Empty string when the mesh is a right prism (ex filled), else why not.
std::string detect_extrusion(const TetMesh &mesh, Extrusion &ex);

// The same for one given axis d (the bottom cap has outward normal -d); used to sweep from the
// other cap by asking for -d.
std::string extrusion_along(const TetMesh &mesh, const Vec3 &d, Extrusion &ex);

// The plane frame of one planar cap, given as a set of boundary triangles (in_cap, indexed like
// mesh.boundary_tris): d its inward normal, e1 x e2 = d, origin on its plane, outline[0] its
// loops (cap on their left), height 0 and no lateral triangles. Empty string on success, else
// why it is no planar cap. For the curved sweep, whose two caps need not be parallel.
std::string planar_cap(const TetMesh &mesh, const std::vector<char> &in_cap, Extrusion &ex);

// The outward unit normals of the mesh's planar surfaces (every triangle within the angle
// tolerance of their mean), one per axis: the first surface's, in surface order. The candidate
// axes of extrusions.
std::vector<Vec3> planar_surface_axes(const TetMesh &mesh);

// Tries each axis in turn: an empty string at the first try_one that gives one, else every
// reason, each after its axis.
std::string first_axis(const std::vector<Vec3> &axes, const std::function<std::string(const Vec3 &)> &try_one);

// Side surfaces parallel to d: at every surface node of a side triangle (indices into
// boundary_tris; unit_n their unit outward normals) the node normal is orthogonal to d; a
// triangle with no surface node has only its own normal, a looser bound. With chord_width > 0,
// a node or triangle beyond those bounds still passes when its triangles are no wider than
// chord_width seen along d (skewed chords of a curved side). Empty string when they are, else
// why not.
std::string sides_parallel(const TetMesh &mesh, const Vec3 &d, const std::vector<Vec3> &unit_n,
                           const std::vector<Index> &side_tris, double chord_width = 0);

// Distance from q to the closed polyline loops of 2D points (the projected outline).
double distance_to_loops(const std::vector<std::vector<Vec2>> &loops, const Vec2 &q);

}  // namespace hb
