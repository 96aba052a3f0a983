// Params::intervals_per_turn (HB_PARAM_INTERVALS_PER_TURN), the curvature bound of the blocks
// stage (blocks/curvature_intervals.h): one field and graph per shape, then the blocks stage with
// 0 (no bound: the hex size alone decides), the default 48 and 96 intervals per full turn. A
// finer bound must give more hexes and a smaller volume error, no bound fewer hexes and a larger
// error, and the error must stay within the chord loss of the turn per interval.
//
// The chord loss: a polygon inscribed in a circle whose sides turn by theta keeps sin(theta) /
// theta of its area. A solid whose boundary is curved in d directions, of area A and radius R,
// loses about d (A R / V) / 2 times that, (1 - sin(theta) / theta) each: the ball 3 times
// (A R / V = 3, both directions curved), a torus's tube about 2 times (its section's polygon
// and the polygon of the layers around the ring, each A r / V = 2 curved one way). The hexes'
// boundary nodes lie on the tets' faceted boundary, which is convex on the ball: the hexes are
// inscribed in the tets, so their volume error against the tets is at most their own loss
// against the ball. (The torus's inner half is not convex: there the bound is the sum of the
// two polygons' losses, the chords of its saddle adding volume where they bulge.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "blocks/block_mesh.h"
#include "blocks/hexing/faceting_gap.h"
#include "blocks/structure/hex_topology.h"
#include "blocks/hexing/sweep_projector.h"
#include "field/frame_field.h"
#include "graph/singularity_graph.h"
#include "hex_checks.h"
#include "mesh/tet_mesh.h"
#include "smooth/smooth_field.h"
#include "test_shapes.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;
using namespace hbtest;

namespace {

// 1 - sin(theta) / theta: the area an inscribed polygon whose sides turn by theta loses.
double chord_loss(double theta) { return 1 - std::sin(theta) / theta; }

struct Measured {
  int blocks = 0;
  size_t hexes = 0;
  double volume_error = 0, min_sj = 0, mean_sj = 0, largest_turn = 0;
};

// The largest turn of one boundary hex edge, seen from the centre of a ball of radius R: the
// arc a chord of length l spans is 2 asin(l / 2R).
double largest_boundary_turn(const BlockMeshResult &b, const Vec3 &centre, double radius) {
  const double tol = 1e-3 * radius;
  double turn = 0;
  for (const auto &hx : b.hexes)
    for (const auto &e : kHexEdges) {
      const Vec3 &p = b.nodes[size_t(hx[size_t(e[0])])], &q = b.nodes[size_t(hx[size_t(e[1])])];
      // Both ends on the sphere (the faceted one lies within the tets' chord depth of it).
      if (std::abs((p - centre).norm() - radius) > 0.02 * radius + tol ||
          std::abs((q - centre).norm() - radius) > 0.02 * radius + tol)
        continue;
      turn = std::max(turn, 2 * std::asin(std::min(1.0, (p - q).norm() / (2 * radius))));
    }
  return turn;
}

// The blocks stage with this bound, measured from the outside; radius: of the ball centred at
// the origin whose boundary edge turns are measured, 0 for none.
Measured blocks_with(const char *shape, double h, const TetMesh &mesh, const FrameField &frames,
                     const SingularityGraph &graph, int intervals_per_turn, double radius) {
  Params params;
  params.intervals_per_turn = intervals_per_turn;
  const BlockMeshResult b = mesh_blocks(mesh, frames, graph, params, Progress());
  Measured m;
  m.blocks = b.num_blocks;
  m.hexes = b.hexes.size();
  m.min_sj = 1e300;
  for (const auto &hx : b.hexes) {
    const double q = scaled_jacobian(b.nodes, hx);
    m.min_sj = std::min(m.min_sj, q);
    m.mean_sj += q / double(b.hexes.size());
  }
  m.volume_error = relative_volume_error(b.nodes, b.hexes, mesh);
  if (radius > 0) m.largest_turn = largest_boundary_turn(b, Vec3::Zero(), radius);
  std::printf("  %-6s h %.2f intervals_per_turn %3d: blocks %d  hexes %6zu  SJ min %.4f mean %.4f  "
              "volume error %.3e  largest boundary edge turn %.2f deg\n",
              shape, h, intervals_per_turn, m.blocks, m.hexes, m.min_sj, m.mean_sj, m.volume_error,
              m.largest_turn * 180 / kPi);
  assert_true(m.min_sj > 0);
  return m;
}

struct Three {
  Measured off, def, fine;  // 0, 48, 96 intervals per turn
};

// One field and graph on the shape, the blocks stage three times; the checks every shape shares:
// the same blocks, and the direction and size of the change.
Three three_bounds(const char *shape, double h, int blocks, double loss_factor, double radius) {
  const Params params;
  const TetMesh mesh = build_tet_mesh(mesh_shape(shape, h), params, Progress());
  const FrameField init = init_field(mesh, params, Progress());
  const SmoothResult sm = smooth_field(mesh, init, params, Progress());
  const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
  Three t;
  t.off = blocks_with(shape, h, mesh, sm.frames, graph, 0, radius);
  t.def = blocks_with(shape, h, mesh, sm.frames, graph, 48, radius);
  t.fine = blocks_with(shape, h, mesh, sm.frames, graph, 96, radius);
  // The bound changes the intervals, never the block structure.
  assert_int_equal(t.off.blocks, blocks);
  assert_int_equal(t.def.blocks, blocks);
  assert_int_equal(t.fine.blocks, blocks);
  // Direction: a finer bound, more hexes and less volume lost.
  assert_true(t.off.hexes < t.def.hexes);
  assert_true(t.def.hexes < t.fine.hexes);
  assert_true(t.off.volume_error > t.def.volume_error);
  assert_true(t.def.volume_error > t.fine.volume_error);
  // Size: within the chord loss of the bound's turn per interval (ball 48: 0.86%, 96: 0.21%).
  assert_true(t.def.volume_error < loss_factor * chord_loss(2 * kPi / 48));
  assert_true(t.fine.volume_error < loss_factor * chord_loss(2 * kPi / 96));
  return t;
}

}  // namespace

// The ball of radius 0.5 at h = 0.1 (its 7-block cubed sphere).
static void sphere_follows_the_bound(void **) {
  const double radius = 0.5, loss_factor = 3;
  const Three t = three_bounds("sphere", 0.1, 7, loss_factor, radius);
  // With no bound, the error is within the chord loss of the largest turn a boundary hex edge
  // makes, which the hex size alone set: larger than the default's bound allows.
  assert_true(t.off.volume_error < loss_factor * chord_loss(t.off.largest_turn));
  assert_true(t.off.largest_turn > 2 * kPi / 48);
}

// Coarse hexes on the ball, as a user asks for them: hex size 0.2 (R / 2.5) and no bound. The
// faceting then loses more than the graph cells' volume check allowed for a missing block (5%),
// so the check adds back the gap between the boundary quads and the surface (faceting_gap.h):
// that estimate must account for the loss the hexes really have against the tets.
static void coarse_sphere_without_the_bound(void **) {
  const double h = 0.1;
  Params params;
  const TetMesh mesh = build_tet_mesh(mesh_shape("sphere", h), params, Progress());
  const FrameField init = init_field(mesh, params, Progress());
  const SmoothResult sm = smooth_field(mesh, init, params, Progress());
  const SingularityGraph graph = extract_graph(mesh, sm.frames, params, Progress());
  params.hex_size = 0.2;
  params.intervals_per_turn = 0;
  const BlockMeshResult b = mesh_blocks(mesh, sm.frames, graph, params, Progress());
  assert_int_equal(b.num_blocks, 7);
  double tet_volume = 0, hex_volume_sum = 0;
  for (const auto &t : mesh.tets) {
    const Vec3 &o = mesh.points[size_t(t[0])];
    tet_volume +=
        (mesh.points[size_t(t[1])] - o).cross(mesh.points[size_t(t[2])] - o).dot(mesh.points[size_t(t[3])] - o) / 6;
  }
  for (const auto &hx : b.hexes) hex_volume_sum += hex_volume(b.nodes, hx);
  std::vector<Index> all(mesh.boundary_tris.size());
  std::iota(all.begin(), all.end(), 0);
  const double gap = faceting_gap_volume(b.nodes, b.node_class, b.hexes, SideProjector(mesh, all));
  const double lost = tet_volume - hex_volume_sum;
  std::printf("  sphere h %.2f hex size 0.2, no bound: hexes %zu, volume lost %.3e of %.4f (%.2f%%), faceting gap "
              "estimate %.3e\n",
              h, b.hexes.size(), lost, tet_volume, 100 * lost / tet_volume, gap);
  assert_true(lost > 0.05 * tet_volume);  // what the check alone refused
  assert_true(std::abs(gap - lost) < 0.25 * lost);
}

// The torus (radii 0.5 and 0.2) at h = 0.1: a ring sweep of its section's 5-block O-grid, cut
// open into 20 blocks; the bound sets the section's outline intervals and the layers around.
static void torus_follows_the_bound(void **) {
  three_bounds("torus", 0.1, 20, 2, 0);  // no ball: the edge turns are not measured
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sphere_follows_the_bound),
      cmocka_unit_test(torus_follows_the_bound),
      cmocka_unit_test(coarse_sphere_without_the_bound),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
