// Stage 2 (src/smooth/): Eq. 4 and its gradients, the parametrisations, the objective over a
// mesh and the L-BFGS driver. Meshes are made by hand (only the fields the smoother reads), so
// that this suite does not depend on build_tet_mesh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "core/error.h"
#include "field/frame_field.h"
#include "frame/frame.h"
#include "smooth/edge_energy_gradient.h"
#include "smooth/field_objective.h"
#include "smooth/frame_parametrization.h"
#include "smooth/smooth_field.h"

#include "grid_tet_mesh.h"
#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

// ------------------------------------------------------------------ helpers

static Quat random_quat(std::mt19937 &rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

static Vec3 random_unit(std::mt19937 &rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

static Quat axis_angle(const Vec3 &axis, double angle) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

// A random field that respects the constraints: an axis on the normal at surface nodes.
static FrameField random_field(const TetMesh &m, std::mt19937 &rng) {
  FrameField f(m.node_kind.size());
  for (std::size_t v = 0; v < f.size(); ++v) {
    f[v] = random_quat(rng);
    if (m.node_kind[v] == NodeKind::Surface) f[v] = snap_axis_to(f[v], m.node_normal[v]);
  }
  return f;
}

static double max_abs(const Eigen::VectorXd &v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Central differences of the objective at x against its analytic gradient.
static double gradient_error(FieldObjective &obj, const Eigen::VectorXd &x) {
  Eigen::VectorXd g;
  obj.evaluate(x, &g);
  Eigen::VectorXd fd(x.size());
  const double h = 1e-5;
  for (Eigen::Index p = 0; p < x.size(); ++p) {
    Eigen::VectorXd xp = x, xm = x;
    xp[p] += h;
    xm[p] -= h;
    fd[p] = (obj.evaluate(xp, nullptr) - obj.evaluate(xm, nullptr)) / (2 * h);
  }
  const double err = max_abs(g - fd) / std::max(max_abs(g), 1e-300);
  return err;
}

static void check_gradient(const char *label, const TetMesh &m, SmoothVariables mode, unsigned seed) {
  std::mt19937 rng(seed);
  const FrameField f = random_field(m, rng);
  Eigen::VectorXd x;
  FrameParametrization par = make_parametrization(m, f, mode, true, &x);
  assert_true(par.num_unknowns > 0);
  FieldObjective obj(m, par, 2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  double worst = 0.0;
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::VectorXd xr = x;
    for (Eigen::Index p = 0; p < xr.size(); ++p) xr[p] += u(rng);
    worst = std::max(worst, gradient_error(obj, xr));
    // Also after a re-centring (relative mode: R0 no longer the initial frame).
    recentre(par, xr);
    for (Eigen::Index p = 0; p < xr.size(); ++p) xr[p] += u(rng);
    worst = std::max(worst, gradient_error(obj, xr));
  }
  std::printf("  gradient vs central differences, %s, %s: max relative error %.2e\n", label,
              mode == SmoothVariables::AbsoluteEuler ? "absolute" : "relative", worst);
  assert_true(worst < 1e-6);
}

static Params params_for(SmoothVariables mode) {
  Params p;
  p.smooth_variables = mode;
  p.num_threads = 2;
  return p;
}

static bool same_bits(const Quat &a, const Quat &b) { return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0; }

// ------------------------------------------------------------------ Eq. 4

static void edge_energy_zero_for_equivalent_frames(void **) {
  std::mt19937 rng(1);
  for (int t = 0; t < 20; ++t) {
    const Quat q = random_quat(rng);
    const Mat3 r = to_matrix(q);
    assert_true(edge_energy_gradient(r, r, nullptr, nullptr) < 1e-20);
    for (const Quat &g : cube_group()) assert_true(edge_energy_gradient(r, to_matrix(q * g), nullptr, nullptr) < 1e-20);
  }
}

static void edge_energy_invariant_under_g_and_matches_frame_module(void **) {
  std::mt19937 rng(2);
  for (int t = 0; t < 20; ++t) {
    const Mat3 ri = to_matrix(random_quat(rng)), rj = to_matrix(random_quat(rng));
    const double e = edge_energy_gradient(ri, rj, nullptr, nullptr);
    assert_true(e > 1e-6);
    assert_true(std::abs(e - edge_energy(ri, rj)) < 1e-14);
    for (const Quat &g : cube_group()) {
      const Mat3 gm = to_matrix(g);
      assert_true(std::abs(edge_energy_gradient(ri * gm, rj, nullptr, nullptr) - e) < 1e-13);
      assert_true(std::abs(edge_energy_gradient(ri, rj * gm, nullptr, nullptr) - e) < 1e-13);
    }
  }
}

// dE/dRi, dE/dRj on general (non-rotation) matrices: G = dE/dM is exact, not only on SO(3).
static void edge_matrix_gradient_matches_finite_differences(void **) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int t = 0; t < 10; ++t) {
    Mat3 ri, rj;
    for (int a = 0; a < 9; ++a) ri.data()[a] = n(rng), rj.data()[a] = n(rng);
    Mat3 gi, gj;
    edge_energy_gradient(ri, rj, &gi, &gj);
    const double h = 1e-6;
    double err = 0.0, scale = std::max(gi.cwiseAbs().maxCoeff(), gj.cwiseAbs().maxCoeff());
    for (int a = 0; a < 9; ++a) {
      Mat3 p = ri, m = ri;
      p.data()[a] += h, m.data()[a] -= h;
      const double fdi = (edge_energy_gradient(p, rj, nullptr, nullptr) - edge_energy_gradient(m, rj, nullptr, nullptr)) / (2 * h);
      p = rj, m = rj;
      p.data()[a] += h, m.data()[a] -= h;
      const double fdj = (edge_energy_gradient(ri, p, nullptr, nullptr) - edge_energy_gradient(ri, m, nullptr, nullptr)) / (2 * h);
      err = std::max({err, std::abs(fdi - gi.data()[a]), std::abs(fdj - gj.data()[a])});
    }
    assert_true(err / scale < 1e-6);
  }
}

// The torque form used by the objective equals the matrix chain rule <dE/dRi, dRi/dp>.
static void edge_torque_matches_matrix_chain_rule(void **) {
  std::mt19937 rng(4);
  for (int t = 0; t < 10; ++t) {
    const Mat3 ri = to_matrix(random_quat(rng)), rj = to_matrix(random_quat(rng));
    Mat3 gi, gj;
    edge_energy_gradient(ri, rj, &gi, &gj);
    Vec3 ti, tj;
    edge_energy_and_torque(ri.transpose() * rj, &ti);
    edge_energy_and_torque(rj.transpose() * ri, &tj);
    const Vec3 ti_exact = edge_torque_exact(ri.transpose() * rj);
    assert_true((ti - ti_exact).norm() < 1e-12);
    // World torques of the two ends are opposite.
    assert_true((ri * ti + rj * tj).norm() < 1e-12);
    for (int a = 0; a < 3; ++a) {
      Mat3 k = Mat3::Zero();
      const Vec3 w = Vec3::Unit(a);
      k << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
      assert_true(std::abs((gi.cwiseProduct(ri * k)).sum() - ti[a]) < 1e-12);
      assert_true(std::abs((gj.cwiseProduct(rj * k)).sum() - tj[a]) < 1e-12);
    }
  }
}

// ------------------------------------------------------------------ parametrisations

static void parametrization_reproduces_initial_frames(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(4);
  std::mt19937 rng(5);
  const FrameField f = random_field(m, rng);
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    Eigen::VectorXd x;
    const FrameParametrization par = make_parametrization(m, f, mode, true, &x);
    assert_int_equal(par.num_unknowns, 8 * 3 + 24);
    const FrameField back = frames_at(par, x.data(), f);
    for (std::size_t v = 0; v < f.size(); ++v) {
      assert_true(frame_distance(back[v], f[v]) < 1e-12);
      if (par.kind[v] == NodeVariables::SurfaceAngle) {
        const Mat3 b = par.base[v];
        assert_true(b.col(2) == m.node_normal[v]);  // bit for bit
        assert_true((b.transpose() * b - Mat3::Identity()).norm() < 1e-14 && b.determinant() > 0);
      }
      if (par.kind[v] == NodeVariables::Fixed) assert_true(same_bits(back[v], f[v]));
    }
    // Absolute angles start away from the Euler lock.
    if (mode == SmoothVariables::AbsoluteEuler)
      for (std::size_t v = 0; v < f.size(); ++v)
        if (par.kind[v] == NodeVariables::InnerEuler) assert_true(std::abs(x[par.first[v] + 1]) < 1.0);
  }
}

static void parametrization_derivatives_match_finite_differences(void **) {
  TetMesh m = hbtest::grid_tet_mesh(3);
  std::mt19937 rng(6);
  const FrameField f = random_field(m, rng);
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    Eigen::VectorXd x;
    const FrameParametrization par = make_parametrization(m, f, mode, true, &x);
    for (Eigen::Index p = 0; p < x.size(); ++p) x[p] += 0.3 * double(p % 5) - 0.6;
    for (Index v = 0; v < par.num_nodes(); ++v) {
      Mat3 dr[3];
      const int k = node_rotation_derivatives(par, v, x.data(), dr);
      for (int p = 0; p < k; ++p) {
        Eigen::VectorXd xp = x, xm = x;
        xp[par.first[v] + p] += 1e-6;
        xm[par.first[v] + p] -= 1e-6;
        const Mat3 fd = (node_rotation(par, v, xp.data()) - node_rotation(par, v, xm.data())) / 2e-6;
        assert_true((fd - dr[p]).norm() < 1e-8);
      }
    }
  }
}

// ------------------------------------------------------------------ objective gradient

static void gradient_inner_only(void **) {
  TetMesh m = hbtest::grid_tet_mesh(4);
  std::fill(m.node_kind.begin(), m.node_kind.end(), NodeKind::Inner);
  check_gradient("inner only", m, SmoothVariables::AbsoluteEuler, 10);
  check_gradient("inner only", m, SmoothVariables::RelativeEuler, 11);
}

static void gradient_surface_only(void **) {
  TetMesh m = hbtest::grid_tet_mesh(4);
  std::mt19937 rng(12);
  for (std::size_t v = 0; v < m.node_kind.size(); ++v) {
    m.node_kind[v] = NodeKind::Surface;
    m.node_normal[v] = random_unit(rng);
  }
  check_gradient("surface only", m, SmoothVariables::AbsoluteEuler, 13);
  check_gradient("surface only", m, SmoothVariables::RelativeEuler, 14);
}

static void gradient_mixed(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(5);
  check_gradient("mixed", m, SmoothVariables::AbsoluteEuler, 15);
  check_gradient("mixed", m, SmoothVariables::RelativeEuler, 16);
}

static void objective_energy_matches_field_energy(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(5);
  std::mt19937 rng(17);
  const FrameField f = random_field(m, rng);
  Eigen::VectorXd x;
  const FrameParametrization par = make_parametrization(m, f, SmoothVariables::RelativeEuler, true, &x);
  FieldObjective obj(m, par, 2);
  const double e = obj.evaluate(x, nullptr), ref = field_energy(m, f, 1);
  assert_true(std::abs(e - ref) < 1e-12 * ref);
}

// ------------------------------------------------------------------ driver

static void energy_history_never_rises(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(6);
  std::mt19937 rng(20);
  const FrameField f = random_field(m, rng);
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    const SmoothResult r = smooth_field(m, f, params_for(mode), Progress());
    assert_int_equal(r.energy_history.size(), std::size_t(r.iterations) + 1);
    assert_true(r.iterations > 0);
    assert_true(std::abs(r.energy_history[0] - field_energy(m, f, 1)) < 1e-11 * r.energy_history[0]);
    for (std::size_t k = 1; k < r.energy_history.size(); ++k) assert_true(r.energy_history[k] <= r.energy_history[k - 1]);
    const double final_e = field_energy(m, r.frames, 1);
    assert_true(std::abs(final_e - r.energy_history.back()) < 1e-10 * r.energy_history[0]);
    assert_true(final_e < 0.5 * r.energy_history[0]);
    std::printf("  random field, %s: E %.6g -> %.6g in %d iterations\n",
                mode == SmoothVariables::AbsoluteEuler ? "absolute" : "relative", r.energy_history[0], final_e, r.iterations);
  }
}

static void box_field_stays_at_zero(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(5);
  const FrameField f(m.node_kind.size(), Quat::Identity());
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    const SmoothResult r = smooth_field(m, f, params_for(mode), Progress());
    assert_true(r.energy_history[0] < 1e-20);
    assert_true(field_energy(m, r.frames, 1) < 1e-20);
  }
}

static void perturbed_box_field_returns_to_zero(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(6);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  FrameField f(m.node_kind.size(), Quat::Identity());
  for (std::size_t v = 0; v < f.size(); ++v) {
    if (m.node_kind[v] == NodeKind::Inner) f[v] = axis_angle(random_unit(rng), angle(rng));
    if (m.node_kind[v] == NodeKind::Surface) f[v] = axis_angle(m.node_normal[v], angle(rng));
  }
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    const SmoothResult r = smooth_field(m, f, params_for(mode), Progress());
    const double per_edge = field_energy(m, r.frames, 1) / double(m.edges.size());
    std::printf("  perturbed box, %s: E/edge %.3g -> %.3g in %d iterations\n",
                mode == SmoothVariables::AbsoluteEuler ? "absolute" : "relative",
                r.energy_history[0] / double(m.edges.size()), per_edge, r.iterations);
    assert_true(per_edge < 1e-8);
  }
}

static void constraints_hold(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(6);
  std::mt19937 rng(22);
  const FrameField f = random_field(m, rng);
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    const SmoothResult r = smooth_field(m, f, params_for(mode), Progress());
    for (std::size_t v = 0; v < f.size(); ++v) {
      if (m.node_kind[v] == NodeKind::Surface) {
        const Mat3 rot = to_matrix(r.frames[v]);
        double best = 1e300;
        for (int c = 0; c < 3; ++c)
          best = std::min({best, (rot.col(c) - m.node_normal[v]).norm(), (rot.col(c) + m.node_normal[v]).norm()});
        assert_true(best < 1e-12);
      } else if (m.node_kind[v] != NodeKind::Inner) {
        assert_true(same_bits(r.frames[v], f[v]));
      }
    }
  }
  // Surface nodes are fixed too when not smoothed.
  Params p = params_for(SmoothVariables::RelativeEuler);
  p.smooth_surface_nodes = false;
  const SmoothResult r = smooth_field(m, f, p, Progress());
  for (std::size_t v = 0; v < f.size(); ++v)
    if (m.node_kind[v] != NodeKind::Inner) assert_true(same_bits(r.frames[v], f[v]));
}

static void deterministic(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(7);
  std::mt19937 rng(23);
  const FrameField f = random_field(m, rng);
  for (SmoothVariables mode : {SmoothVariables::AbsoluteEuler, SmoothVariables::RelativeEuler}) {
    Params p = params_for(mode);
    const SmoothResult a = smooth_field(m, f, p, Progress());
    const SmoothResult b = smooth_field(m, f, p, Progress());
    p.num_threads = 1;
    const SmoothResult c = smooth_field(m, f, p, Progress());
    assert_int_equal(a.iterations, b.iterations);
    // The objective sums in a fixed order: even 1 vs 2 threads give the same bits.
    assert_true(a.energy_history == c.energy_history);
    for (std::size_t v = 0; v < f.size(); ++v) {
      assert_true(same_bits(a.frames[v], b.frames[v]));
      assert_true((a.frames[v].coeffs() - c.frames[v].coeffs()).cwiseAbs().maxCoeff() < 1e-10);
    }
  }
}

static void cancellation_and_non_finite_input(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(4);
  std::mt19937 rng(24);
  FrameField f = random_field(m, rng);
  int calls = 0;
  const Progress cancel([&calls](int, double, const char *) { return ++calls < 3; }, 2);
  bool cancelled = false;
  try {
    smooth_field(m, f, params_for(SmoothVariables::RelativeEuler), cancel);
  } catch (const Error &e) {
    cancelled = e.status() == Status::Cancelled;
  }
  assert_true(cancelled);
  f[0] = Quat(std::nan(""), 0, 0, 0);
  bool numerical = false;
  try {
    smooth_field(m, f, params_for(SmoothVariables::RelativeEuler), Progress());
  } catch (const Error &e) {
    numerical = e.status() == Status::Numerical;
  }
  assert_true(numerical);
}

static void zero_iterations_returns_input(void **) {
  const TetMesh m = hbtest::grid_tet_mesh(4);
  std::mt19937 rng(25);
  const FrameField f = random_field(m, rng);
  Params p = params_for(SmoothVariables::RelativeEuler);
  p.smooth_max_iterations = 0;
  const SmoothResult r = smooth_field(m, f, p, Progress());
  assert_int_equal(r.iterations, 0);
  assert_int_equal(r.energy_history.size(), 1);
  for (std::size_t v = 0; v < f.size(); ++v) assert_true(frame_distance(r.frames[v], f[v]) < 1e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(edge_energy_zero_for_equivalent_frames),
      cmocka_unit_test(edge_energy_invariant_under_g_and_matches_frame_module),
      cmocka_unit_test(edge_matrix_gradient_matches_finite_differences),
      cmocka_unit_test(edge_torque_matches_matrix_chain_rule),
      cmocka_unit_test(parametrization_reproduces_initial_frames),
      cmocka_unit_test(parametrization_derivatives_match_finite_differences),
      cmocka_unit_test(gradient_inner_only),
      cmocka_unit_test(gradient_surface_only),
      cmocka_unit_test(gradient_mixed),
      cmocka_unit_test(objective_energy_matches_field_energy),
      cmocka_unit_test(energy_history_never_rises),
      cmocka_unit_test(box_field_stays_at_zero),
      cmocka_unit_test(perturbed_box_field_returns_to_zero),
      cmocka_unit_test(constraints_hold),
      cmocka_unit_test(deterministic),
      cmocka_unit_test(cancellation_and_non_finite_input),
      cmocka_unit_test(zero_iterations_returns_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
