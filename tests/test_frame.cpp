// The frame algebra (src/frame/): the cube group, Eq. 1, interpolation, Euler angles, Eq. 4.
#include <cmath>
#include <random>

#include "frame/frame.h"

#include "cmocka_cpp.h"

using namespace hb;

static Quat random_quat(std::mt19937 &rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

static void group_is_closed_and_has_24_distinct_elements(void **) {
  const auto &g = cube_group();
  assert_true(std::abs(g[0].w() - 1.0) < 1e-15);
  for (int a = 0; a < 24; ++a) {
    assert_true(std::abs(g[a].norm() - 1.0) < 1e-14);
    // Each element maps the coordinate axes onto coordinate axes.
    const Mat3 m = to_matrix(g[a]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double v = std::abs(m(i, j));
        assert_true(v < 1e-12 || std::abs(v - 1.0) < 1e-12);
      }
    for (int b = 0; b < 24; ++b) {
      if (a != b) assert_true(std::abs(std::abs(g[a].coeffs().dot(g[b].coeffs())) - 1.0) > 1e-6);
      // Closure: the product is (up to sign) an element of G.
      double dot = 0;
      nearest_cube_rotation(g[a] * g[b], &dot);
      assert_true(std::abs(dot - 1.0) < 1e-12);
    }
  }
}

static void distance_is_zero_on_equivalent_frames_and_symmetric(void **) {
  std::mt19937 rng(7);
  for (int t = 0; t < 200; ++t) {
    const Quat q = random_quat(rng), p = random_quat(rng);
    for (const Quat &g : cube_group()) {
      assert_true(frame_distance(q, q * g) < 1e-12);
      assert_true(match_frames(q, q * g).distance < 1e-12);
      Quat neg = q * g;
      neg.coeffs() = -neg.coeffs();
      assert_true(frame_distance(q, neg) < 1e-12);
    }
    const double d1 = match_frames(q, p).distance, d2 = match_frames(p, q).distance;
    assert_true(std::abs(d1 - d2) < 1e-12);
    // The closed form agrees with the loop over G.
    assert_true(std::abs(frame_distance(q, p) - d1) < 1e-12);
    // The minimiser g makes p*g the representative closest to q.
    const Quat pg = p * cube_group()[match_frames(q, p).g];
    assert_true(std::abs(1.0 - std::abs(q.coeffs().dot(pg.coeffs())) - d1) < 1e-12);
    // Largest possible distance of two frames: 1 - cos(pi/8)... bounded by 1 - 0.5*(1+sqrt2)/sqrt2 ... check a loose bound.
    assert_true(d1 >= 0.0 && d1 < 0.25);
  }
}

static void interpolation_of_equivalent_frames_is_equivalent(void **) {
  std::mt19937 rng(11);
  for (int t = 0; t < 100; ++t) {
    const Quat q = random_quat(rng);
    Quat frames[5];
    double w[5];
    for (int k = 0; k < 5; ++k) {
      frames[k] = q * cube_group()[(t * 7 + k * 5) % 24];
      if (k % 2) frames[k].coeffs() = -frames[k].coeffs();
      w[k] = 0.1 + k;
    }
    const Quat mean = interpolate_frames(frames, w, 5);
    assert_true(frame_distance(mean, q) < 1e-12);
    assert_true(std::abs(mean.norm() - 1.0) < 1e-12);
  }
  // Two frames 20 degrees apart about z (one written as an equivalent frame): the mean is at 10.
  const Quat a = Quat(Eigen::AngleAxisd(0.0, Vec3::UnitZ()));
  const Quat b = Quat(Eigen::AngleAxisd(20.0 * M_PI / 180.0, Vec3::UnitZ())) * cube_group()[5];
  const Quat fr[2] = {a, b};
  const double wt[2] = {1.0, 1.0};
  const Quat mid = interpolate_frames(fr, wt, 2);
  const Quat expect = Quat(Eigen::AngleAxisd(10.0 * M_PI / 180.0, Vec3::UnitZ()));
  assert_true(frame_distance(mid, expect) < 1e-12);
}

static void euler_round_trip_away_from_lock(void **) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 500; ++t) {
    const Vec3 abc(M_PI * u(rng), 1.4 * u(rng), M_PI * u(rng));
    const Mat3 m = from_euler_xyz(abc);
    const Vec3 back = to_euler_xyz(m);
    assert_true((from_euler_xyz(back) - m).norm() < 1e-12);
    assert_true((back - abc).norm() < 1e-9);
    // Quaternion round trip.
    assert_true((to_matrix(from_matrix(m)) - m).norm() < 1e-12);
  }
  // Away from lock: among the 24 representatives one has |sin b| <= 1/sqrt(2)... check it moves off the lock.
  const Quat locked(from_euler_xyz(Vec3(0.3, M_PI / 2, 0.0)));
  const Mat3 m = to_matrix(away_from_gimbal_lock(locked));
  assert_true(std::abs(m(0, 2)) < 0.72);
  assert_true(frame_distance(away_from_gimbal_lock(locked), locked) < 1e-12);
}

static void edge_energy_invariant_and_zero_for_matching_frames(void **) {
  std::mt19937 rng(5);
  for (int t = 0; t < 100; ++t) {
    const Quat q = random_quat(rng), p = random_quat(rng);
    const double e = edge_energy(to_matrix(q), to_matrix(p));
    assert_true(e > 0.0);
    for (const Quat &g : cube_group()) {
      assert_true(std::abs(edge_energy(to_matrix(q * g), to_matrix(p)) - e) < 1e-12);
      assert_true(std::abs(edge_energy(to_matrix(q), to_matrix(p * g)) - e) < 1e-12);
      assert_true(edge_energy(to_matrix(q), to_matrix(q * g)) < 1e-24);
    }
  }
  // A small rotation by eps about z: M has columns (c, s, 0), (-s, c, 0), e = 4 c^2 s^2 ~ 4 eps^2.
  const double eps = 1e-3;
  const double e = edge_energy(Mat3::Identity(), rot_z(eps));
  const double c = std::cos(eps), s = std::sin(eps);
  assert_true(std::abs(e - 4.0 * c * c * s * s) < 1e-15);
}

static void boundary_frames_align_with_normals(void **) {
  std::mt19937 rng(9);
  for (int t = 0; t < 50; ++t) {
    const Quat q = random_quat(rng);
    const Vec3 n = Vec3(random_quat(rng).vec()).normalized();
    const Mat3 m = to_matrix(snap_axis_to(q, n));
    double best = 0;
    for (int c = 0; c < 3; ++c) best = std::max(best, std::abs(m.col(c).dot(n)));
    assert_true(std::abs(best - 1.0) < 1e-12);
    const Mat3 f = to_matrix(frame_from_normal(n));
    assert_true((f.col(2) - n).norm() < 1e-12);
  }
  // Curve frame at a 90 degree edge (x-axis, faces with normals -y and -z): exactly the axes.
  const Quat c90 = curve_frame(Vec3::UnitX(), -Vec3::UnitY(), -Vec3::UnitZ());
  assert_true(frame_distance(c90, Quat::Identity()) < 1e-12);
  // A 270 degree (concave) edge gives the axes too.
  const Quat c270 = curve_frame(Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ());
  assert_true(frame_distance(c270, Quat::Identity()) < 1e-12);
  // A 60 degree wedge: the compromise lies halfway, 15 degrees from each normal's cross.
  const Vec3 n1 = -Vec3::UnitY();
  const Vec3 n2 = Vec3(0, std::cos(M_PI / 3 + M_PI / 2), std::sin(M_PI / 3 + M_PI / 2));
  const Mat3 m = to_matrix(curve_frame(Vec3::UnitX(), n1, n2));
  double a1 = 0, a2 = 0;
  for (int c = 0; c < 3; ++c) {
    a1 = std::max(a1, std::abs(m.col(c).dot(n1)));
    a2 = std::max(a2, std::abs(m.col(c).dot(n2)));
  }
  assert_true(std::abs(a1 - a2) < 1e-12);
  assert_true(std::abs(a1 - std::cos(15.0 * M_PI / 180.0)) < 1e-12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(group_is_closed_and_has_24_distinct_elements),
      cmocka_unit_test(distance_is_zero_on_equivalent_frames_and_symmetric),
      cmocka_unit_test(interpolation_of_equivalent_frames_is_equivalent),
      cmocka_unit_test(euler_round_trip_away_from_lock),
      cmocka_unit_test(edge_energy_invariant_and_zero_for_matching_frames),
      cmocka_unit_test(boundary_frames_align_with_normals),
  };
  return cmocka_run_group_tests_name("frame", tests, NULL, NULL);
}
