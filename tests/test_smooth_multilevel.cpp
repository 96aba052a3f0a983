// The multilevel smoother (src/smooth/coarse_level.*, multilevel_smooth.*): the coarsening, the
// prolongation's constraints, and results against single-level L-BFGS. Hand-made grid meshes
// (tests/support/grid_tet_mesh), no Gmsh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "field/frame_field.h"
#include "frame/frame.h"
#include "smooth/coarse_level.h"
#include "smooth/multilevel_smooth.h"
#include "smooth/smooth_field.h"

#include "grid_tet_mesh.h"
#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

static bool same_bits(const Quat &a, const Quat &b) { return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0; }

static Quat random_frame(std::mt19937 &rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

// Random frames with an axis on the normal at surface nodes (the smoother's precondition).
static FrameField random_field(const TetMesh &m, unsigned seed) {
  std::mt19937 rng(seed);
  FrameField f(m.node_kind.size());
  for (std::size_t v = 0; v < f.size(); ++v) {
    f[v] = random_frame(rng);
    if (m.node_kind[v] == NodeKind::Surface) f[v] = snap_axis_to(f[v], m.node_normal[v]);
  }
  return f;
}

// Options that make two coarse levels even on the small test grids.
static SmoothOptions two_levels() {
  SmoothOptions o;
  o.levels = 2;
  o.coarsest_nodes = 50;
  return o;
}

static Params two_threads() {
  Params p;
  p.num_threads = 2;
  return p;
}

static Index other(const TetMesh &m, Index e, Index v) { return m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]; }

// Number of connected components of a node graph (breadth first).
static int components(const TetMesh &g) {
  std::vector<char> seen(g.node_kind.size(), 0);
  int count = 0;
  for (Index s = 0; s < Index(seen.size()); ++s) {
    if (seen[s]) continue;
    ++count;
    std::vector<Index> stack{s};
    seen[s] = 1;
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      for (Index k = g.node_edge_offsets[v]; k < g.node_edge_offsets[v + 1]; ++k) {
        const Index u = other(g, g.node_edges[k], v);
        if (!seen[u]) seen[u] = 1, stack.push_back(u);
      }
    }
  }
  return count;
}

static void coarse_nodes_are_a_maximal_independent_set(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(9);
  const CoarseLevel a = coarsen(m), b = coarsen(m);
  assert_true(a.fine_node == b.fine_node && a.graph.edges == b.graph.edges);
  const Index n = m.num_nodes();
  for (Index v = 0; v < n; ++v) {
    bool kept_neighbour = false;
    for (Index k = m.node_edge_offsets[v]; k < m.node_edge_offsets[v + 1]; ++k)
      kept_neighbour = kept_neighbour || a.coarse_node[other(m, m.node_edges[k], v)] >= 0;
    if (a.coarse_node[v] >= 0) assert_false(kept_neighbour);  // independent
    else assert_true(kept_neighbour);                         // maximal
    if (m.node_kind[v] == NodeKind::Corner) assert_true(a.coarse_node[v] >= 0);
  }
  for (std::size_t c = 0; c < a.fine_node.size(); ++c) {
    assert_int_equal(a.coarse_node[a.fine_node[c]], Index(c));
    assert_true(a.graph.node_kind[c] == m.node_kind[a.fine_node[c]]);
  }
  assert_int_equal(components(a.graph), 1);
  assert_int_equal(components(coarsen(a.graph).graph), 1);
  std::printf("  %d nodes -> %zu -> %zu\n", int(n), a.fine_node.size(), coarsen(a.graph).fine_node.size());
  assert_true(a.fine_node.size() * 3 < std::size_t(n));
}

static void prolongation_keeps_the_constraints(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(8);
  const CoarseLevel level = coarsen(m);
  const FrameField fine = random_field(m, 1);
  // Coarse frames that violate the fine constraints: prolongation must restore them.
  std::mt19937 rng(2);
  FrameField coarse(level.fine_node.size());
  for (auto &q : coarse) q = random_frame(rng);
  const FrameField out = prolong_field(m, level, coarse, fine, true, 2);
  for (Index v = 0; v < m.num_nodes(); ++v) {
    const NodeKind k = m.node_kind[v];
    if (k == NodeKind::Curve || k == NodeKind::Corner) {
      assert_true(same_bits(out[v], fine[v]));
    } else if (k == NodeKind::Surface) {
      const Mat3 r = to_matrix(out[v]);
      double best = 1e300;
      for (int c = 0; c < 3; ++c)
        best = std::min({best, (r.col(c) - m.node_normal[v]).norm(), (r.col(c) + m.node_normal[v]).norm()});
      assert_true(best < 1e-12);
    } else if (level.coarse_node[v] >= 0) {
      assert_true(same_bits(out[v], coarse[level.coarse_node[v]]));
    }
  }
  // Surface nodes not smoothed are fixed too.
  const FrameField frozen = prolong_field(m, level, coarse, fine, false, 2);
  for (Index v = 0; v < m.num_nodes(); ++v)
    if (m.node_kind[v] != NodeKind::Inner) assert_true(same_bits(frozen[v], fine[v]));
}

static void box_field_reaches_zero(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(10);
  const FrameField identity(m.node_kind.size(), Quat::Identity());
  const SmoothResult r = smooth_field(m, identity, two_threads(), Progress(), two_levels());
  assert_true(field_energy(m, r.frames, 1) < 1e-20);
  // A perturbed box field: the surface and curve constraints bring it back to zero.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> a(-0.3, 0.3);
  FrameField f = identity;
  for (Index v = 0; v < m.num_nodes(); ++v) {
    if (m.node_kind[v] == NodeKind::Inner) f[v] = Quat(Eigen::AngleAxisd(a(rng), random_frame(rng).vec().normalized()));
    if (m.node_kind[v] == NodeKind::Surface) f[v] = Quat(Eigen::AngleAxisd(a(rng), m.node_normal[v]));
  }
  const SmoothResult p = smooth_field(m, f, two_threads(), Progress(), two_levels());
  std::printf("  perturbed box: E/edge %.3g -> %.3g (%d coarse, %d fine iterations)\n",
              field_energy(m, f, 1) / double(m.edges.size()), field_energy(m, p.frames, 1) / double(m.edges.size()),
              p.coarse_iterations, p.iterations);
  assert_true(p.coarse_iterations > 0);
  assert_true(field_energy(m, p.frames, 1) / double(m.edges.size()) < 1e-8);
}

// Every boundary node fixed to a frame twisted about z with the height: the minimum is a
// non-zero harmonic twist that both smoothers must find.
static void twisted_field_matches_single_level(void **) {
  TetMesh m = hbtest::grid_tet_mesh(12);
  FrameField f(m.node_kind.size(), Quat::Identity());
  for (Index v = 0; v < m.num_nodes(); ++v) {
    if (m.node_kind[v] == NodeKind::Inner) continue;
    m.node_kind[v] = NodeKind::Curve;
    f[v] = Quat(Eigen::AngleAxisd(0.9 * m.points[v].z() / 11.0, Vec3::UnitZ()));
  }
  const Params p = two_threads();
  SmoothOptions one_level;
  one_level.levels = 0;
  const SmoothResult single = smooth_field(m, f, p, Progress(), one_level);
  const SmoothResult multi = smooth_field(m, f, p, Progress(), two_levels());
  const double es = field_energy(m, single.frames, 1), em = field_energy(m, multi.frames, 1);
  std::printf("  twist: E %.6g -> single %.6g (%d it), multilevel %.6g (%d coarse + %d fine it)\n", field_energy(m, f, 1),
              es, single.iterations, em, multi.coarse_iterations, multi.iterations);
  assert_true(es > 1e-3);
  assert_true(std::abs(em - es) <= 0.005 * es);
  for (Index v = 0; v < m.num_nodes(); ++v)
    if (m.node_kind[v] != NodeKind::Inner) assert_true(same_bits(multi.frames[v], f[v]));
}

static void deterministic_and_thread_count_free(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(9);
  const FrameField f = random_field(m, 4);
  Params p = two_threads();
  const SmoothResult a = smooth_field(m, f, p, Progress(), two_levels());
  const SmoothResult b = smooth_field(m, f, p, Progress(), two_levels());
  p.num_threads = 1;
  const SmoothResult c = smooth_field(m, f, p, Progress(), two_levels());
  assert_true(a.energy_history == b.energy_history && a.coarse_iterations == b.coarse_iterations);
  // The objective sums in a fixed order and the coarsening is serial: 1 and 2 threads agree.
  assert_true(a.energy_history == c.energy_history);
  for (std::size_t v = 0; v < f.size(); ++v) {
    assert_true(same_bits(a.frames[v], b.frames[v]));
    assert_true((a.frames[v].coeffs() - c.frames[v].coeffs()).cwiseAbs().maxCoeff() < 1e-10);
  }
}

static void never_starts_above_the_initial_field(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(8);
  const FrameField f = random_field(m, 5);
  const SmoothResult r = smooth_field(m, f, two_threads(), Progress(), two_levels());
  assert_true(r.energy_history.front() <= field_energy(m, f, 1) * (1 + 1e-12));
  for (std::size_t k = 1; k < r.energy_history.size(); ++k) assert_true(r.energy_history[k] <= r.energy_history[k - 1]);
}

// The coarse levels check for cancellation too, with the stage's own callback.
static void cancellation_on_a_coarse_level(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(8);
  const FrameField f = random_field(m, 6);
  std::string first;
  const Progress cancel(
      [&first](int, double, const char *message) {
        if (first.empty() && message) first = message;
        return false;
      },
      2);
  bool cancelled = false;
  try {
    smooth_field(m, f, two_threads(), cancel, two_levels());
  } catch (const Error &e) {
    cancelled = e.status() == Status::Cancelled;
  }
  assert_true(cancelled);
  assert_true(first.find("coarse") != std::string::npos);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(coarse_nodes_are_a_maximal_independent_set),
      cmocka_unit_test(prolongation_keeps_the_constraints),
      cmocka_unit_test(box_field_reaches_zero),
      cmocka_unit_test(twisted_field_matches_single_level),
      cmocka_unit_test(deterministic_and_thread_count_free),
      cmocka_unit_test(never_starts_above_the_initial_field),
      cmocka_unit_test(cancellation_on_a_coarse_level),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
