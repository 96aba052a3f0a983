// Sweep slice, curved: domains swept between two planar caps along any path (a bend, a
// revolution, a tapering or twisting sweep), not only along a straight axis. The sweep
// direction is the gradient of a harmonic coordinate t (Laplace's equation on the tets, t = 0 on
// one cap, t = 1 on the other, no flux through the sides); its streamlines run from cap to cap,
// never cross, and follow the side surfaces, so each node of the base cap's quad mesh, carried
// along its streamline to the levels t = k / layers, gives the swept hex mesh.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "blocks/hexing/param_locator.h"
#include "blocks/planar/sweep_extrusion.h"
#include "blocks/hexing/sweep_projector.h"
#include "mesh/spatial_grid.h"

namespace hb {

struct CurvedSweep {
  Extrusion cap[2];               // plane frame of each cap (d inward, outline[0] its loops)
  std::vector<Index> side_tris;   // boundary triangles on neither cap
  std::vector<double> t;          // per node: 0 on cap 0, 1 on cap 1, harmonic inside
  std::vector<Vec3> grad;         // per node: recovered gradient of t, tangent on side surfaces
  // The caps lie on one plane, back to back: the two sides of a ring cut open along a section.
  // t is then an angle (turns): a point on the cut is at t = 0 and t = 1 alike, and a point
  // located just across it reads t off by one.
  bool periodic = false;
};

// Pairs of planar surfaces (surface ids) that may be the caps of a sweep: they share no node,
// have as many outline loops, and every other surface touches both. Most distant pairs first.
std::vector<std::array<Index, 2>> sweep_cap_candidates(const TetMesh &mesh);

// Solves for t with caps (s0, s1) (conjugate gradients). Empty string on success.
std::string build_curved_sweep(const TetMesh &mesh, const std::array<Index, 2> &caps, CurvedSweep &out);

// Exchanges the roles of the two caps (t -> 1 - t).
void flip_curved_sweep(CurvedSweep &sweep);

// Streamlines of grad t, integrated in t (dx/dt = grad t / |grad t|^2) by RK4.
class StreamTracer {
 public:
  StreamTracer(const TetMesh &mesh, const CurvedSweep &sweep);
  // Positions at t = k / steps, k = 0..steps, from `start` on cap 0. side: 0 an inner node, 1 a
  // node of the side surface, 2 a node of a side curve (pulled back onto it after every step).
  // Empty vector when the streamline does not reach cap 1.
  std::vector<Vec3> trace(const Vec3 &start, int steps, int side) const;
  const SideProjector &projector() const { return side_; }

 private:
  Vec3 velocity(const Vec3 &x, double *t_here) const;

  const TetMesh &mesh_;
  const CurvedSweep &sweep_;
  ParamLocator locator_;   // identity map: point location in physical space
  SpatialGrid nodes_;      // fallback for points a round-off outside the mesh
  SideProjector side_;
};

}  // namespace hb
