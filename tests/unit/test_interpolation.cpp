// Interpolation of rotation keys: the properties each method is defined by.
#include "math/interpolation.hpp"
#include "test_support.hpp"

using namespace quatray;
using test::near;
using test::same_rotation;

namespace {
std::vector<RotationKey> keys_of(std::vector<std::pair<double, Quat>> list) {
  std::vector<RotationKey> keys;
  for (auto& [t, q] : list) keys.push_back({t, q, std::nullopt});
  return keys;
}
double angle_between(const Quat& a, const Quat& b) {
  const Quat d = glm::inverse(a) * b;  // atan2 stays accurate near 0, where acos does not
  return 2 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w));
}
const Interpolation kUnitMethods[] = {Interpolation::Slerp, Interpolation::Squad,
                                      Interpolation::Nlerp, Interpolation::Step,
                                      Interpolation::Euler};
}  // namespace

TEST_CASE("Every method hits the keys and stays unit length", "[interp]") {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const auto keys = keys_of({{0.0, glm::normalize(test::random_quat(rng))},
                               {0.7, glm::normalize(test::random_quat(rng))},
                               {2.0, glm::normalize(test::random_quat(rng))},
                               {2.5, glm::normalize(test::random_quat(rng))}});
    for (Interpolation m : kUnitMethods) {
      INFO("method " << static_cast<int>(m));
      for (const auto& k : keys)
        REQUIRE(same_rotation(sample_rotation(keys, k.time, m, Ease::Linear).rotation, k.rotation,
                              1e-9));
      for (double t = -0.5; t <= 3.0; t += 0.01) {
        const RotationSample s = sample_rotation(keys, t, m, Ease::Linear);
        REQUIRE(glm::length(s.rotation) == Approx(1).margin(1e-12));
        const Mat3 r = rotation_matrix(s.rotation);
        for (int c = 0; c < 3; ++c) REQUIRE(near(s.matrix[c], r[c], 1e-9));
      }
      // Before the first key the first pose holds, after the last the last.
      REQUIRE(
          same_rotation(sample_rotation(keys, -3, m, Ease::Linear).rotation, keys[0].rotation, 0));
      REQUIRE(
          same_rotation(sample_rotation(keys, 99, m, Ease::Linear).rotation, keys[3].rotation, 0));
    }
  }
}

TEST_CASE("slerp: the angle from the first key grows linearly in t", "[interp][slerp]") {
  const Quat a = quat_from_axis_angle({1, 2, 3}, 0.3), b = quat_from_axis_angle({-1, 0, 2}, 2.1);
  const auto keys = keys_of({{1.0, a}, {3.0, b}});
  const double total = angle_between(a, b);
  for (double u = 0; u <= 1.0; u += 0.05) {
    const Quat q = sample_rotation(keys, 1.0 + 2 * u, Interpolation::Slerp, Ease::Linear).rotation;
    REQUIRE(angle_between(a, q) == Approx(u * total).margin(1e-9));
    REQUIRE(angle_between(q, b) == Approx((1 - u) * total).margin(1e-9));
  }
}

TEST_CASE("The shorter arc is taken when a key is stored as −q", "[interp]") {
  const Quat a(1, 0, 0, 0);
  const Quat b = -quat_from_axis_angle({0, 1, 0}, radians_from_degrees(60));  // w < 0: "300°"
  const auto keys = keys_of({{0, a}, {1, b}});
  for (Interpolation m : {Interpolation::Slerp, Interpolation::Nlerp, Interpolation::Squad}) {
    const Quat mid = sample_rotation(keys, 0.5, m, Ease::Linear).rotation;
    CHECK(same_rotation(mid, quat_from_axis_angle({0, 1, 0}, radians_from_degrees(30)), 1e-9));
  }
  // The oriented (long way) interpolation would pass 150° instead: the teaching contrast.
  CHECK(same_rotation(glm::mix(a, b, 0.5),
                      quat_from_axis_angle({0, 1, 0}, radians_from_degrees(-150)), 1e-9));
}

TEST_CASE("squad: angular velocity is continuous through interior keys", "[interp][squad]") {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    // Unevenly spaced keys, too.
    const std::vector<double> times = {0.0, 0.8, 1.3, 2.9};
    std::vector<std::pair<double, Quat>> list;
    Quat q(1, 0, 0, 0);
    for (double t : times) {
      q = quat_from_axis_angle(test::random_unit(rng), 1.2) * q;
      list.push_back({t, q});
    }
    const auto keys = keys_of(list);
    auto omega = [&](double t) {  // world angular velocity by central differences
      const double h = 1e-7;
      const Quat q0 = sample_rotation(keys, t - h, Interpolation::Squad, Ease::Linear).rotation;
      const Quat q1 = sample_rotation(keys, t + h, Interpolation::Squad, Ease::Linear).rotation;
      const Quat dq = q1 * glm::inverse(glm::dot(q0, q1) < 0 ? -q0 : q0);
      return 2.0 * log_unit(dq) / (2 * h);
    };
    for (std::size_t k = 1; k + 1 < times.size(); ++k) {
      const Vec3 before = omega(times[k] - 1e-5), after = omega(times[k] + 1e-5);
      INFO("trial " << trial << " key " << k);
      REQUIRE(glm::length(before - after) < 1e-3 * std::max(1.0, glm::length(before)));
    }
    // slerp, by contrast, jumps there.
    auto slerp_omega = [&](double t) {
      const double h = 1e-6;
      const Quat q0 = sample_rotation(keys, t - h, Interpolation::Slerp, Ease::Linear).rotation;
      const Quat q1 = sample_rotation(keys, t + h, Interpolation::Slerp, Ease::Linear).rotation;
      return 2.0 * log_unit(q1 * glm::inverse(glm::dot(q0, q1) < 0 ? -q0 : q0)) / (2 * h);
    };
    REQUIRE(glm::length(slerp_omega(times[1] - 1e-4) - slerp_omega(times[1] + 1e-4)) > 0.1);
  }
}

TEST_CASE("step holds each key until the next", "[interp][step]") {
  const Quat a = quat_from_axis_angle({0, 0, 1}, 0.5), b = quat_from_axis_angle({1, 0, 0}, 1.5);
  const auto keys = keys_of({{0, a}, {1, b}});
  CHECK(same_rotation(sample_rotation(keys, 0.999, Interpolation::Step, Ease::Linear).rotation, a,
                      0));
  CHECK(
      same_rotation(sample_rotation(keys, 1.0, Interpolation::Step, Ease::Linear).rotation, b, 0));
}

TEST_CASE("matrix lerp from 0° to 180° about Y is singular at the middle", "[interp][matrix]") {
  const auto keys = keys_of({{0, Quat(1, 0, 0, 0)}, {2, quat_from_axis_angle({0, 1, 0}, kPi)}});
  const RotationSample mid = sample_rotation(keys, 1.0, Interpolation::Matrix, Ease::Linear);
  CHECK(glm::determinant(mid.matrix) == Approx(0).margin(1e-12));
  CHECK(near(mid.matrix * Vec3(1, 0, 0), Vec3(0, 0, 0), 1e-12));  // x collapses
  CHECK(near(mid.matrix * Vec3(0, 1, 0), Vec3(0, 1, 0), 1e-12));  // the axis stays
  // A quarter of the way it is no rotation: it shrinks x and z by |cos| components.
  const RotationSample quarter = sample_rotation(keys, 0.5, Interpolation::Matrix, Ease::Linear);
  CHECK(glm::length(quarter.matrix * Vec3(1, 0, 0)) ==
        Approx(std::sqrt(0.5 * 0.5 + 0.0)).margin(1e-12));
  CHECK(glm::determinant(quarter.matrix) == Approx(0.25).margin(1e-12));
}

TEST_CASE("euler lerps the written XYZ angles component by component", "[interp][euler]") {
  std::vector<RotationKey> keys = {
      {0, quat_from_euler(Vec3(0.0), EulerOrder::XYZ), Vec3(0.0)},
      {1, quat_from_euler(glm::radians(Vec3(90, 90, 0)), EulerOrder::XYZ),
       glm::radians(Vec3(90, 90, 0))}};
  const Quat mid = sample_rotation(keys, 0.5, Interpolation::Euler, Ease::Linear).rotation;
  CHECK(same_rotation(mid, quat_from_euler(glm::radians(Vec3(45, 45, 0)), EulerOrder::XYZ), 1e-12));
  // Not the same path as slerp between the same two orientations.
  const Quat s = sample_rotation(keys, 0.5, Interpolation::Slerp, Ease::Linear).rotation;
  CHECK_FALSE(same_rotation(mid, s, 1e-3));
  // Angles that were not written are read off the quaternion.
  const Vec3 e = euler_xyz_from_quat(quat_from_euler(Vec3(0.3, -0.7, 1.1), EulerOrder::XYZ));
  CHECK(near(e, Vec3(0.3, -0.7, 1.1), 1e-12));
  const Vec3 locked =
      euler_xyz_from_quat(quat_from_euler(Vec3(0.3, kPi / 2, 0.0), EulerOrder::XYZ));
  CHECK(same_rotation(quat_from_euler(locked, EulerOrder::XYZ),
                      quat_from_euler(Vec3(0.3, kPi / 2, 0.0), EulerOrder::XYZ), 1e-7));
}

TEST_CASE("smooth ease starts and stops at rest and keeps the midpoint", "[interp][ease]") {
  const std::vector<double> times = {0, 2};
  CHECK(key_span(times, 1.0, Ease::Smooth).u == Approx(0.5));
  CHECK(key_span(times, 0.02, Ease::Smooth).u < 0.001);  // 3u² − 2u³ at u = 0.01
  CHECK(key_span(times, 0.5, Ease::Linear).u == Approx(0.25));
  const std::vector<VectorKey> keys = {{0, Vec3(0.0)}, {2, Vec3(4, 0, 0)}};
  CHECK(sample_vector(keys, 1.0, Ease::Linear).x == Approx(2));
  CHECK(sample_vector(keys, 0.5, Ease::Smooth).x == Approx(4 * (3 * 0.0625 - 2 * 0.015625)));
  CHECK(sample_vector(keys, -1, Ease::Linear).x == 0);
  CHECK(sample_vector(keys, 5, Ease::Linear).x == 4);
}

TEST_CASE("shorter_arc false follows the keys' quaternions as written: towards -q the long way",
          "[interp]") {
  const Quat q = quat_from_axis_angle({0, 1, 0}, kPi / 2);  // 90° about y
  const auto keys = keys_of({{0.0, Quat(1, 0, 0, 0)}, {1.0, -q}});
  for (Interpolation m : {Interpolation::Slerp, Interpolation::Nlerp, Interpolation::Squad}) {
    INFO("method " << int(m));
    const Quat short_way = sample_rotation(keys, 0.5, m, Ease::Linear, true).rotation;
    const Quat long_way = sample_rotation(keys, 0.5, m, Ease::Linear, false).rotation;
    // Both end where q does; halfway, one has turned 45° about +y, the other 135° about −y.
    CHECK(same_rotation(sample_rotation(keys, 1.0, m, Ease::Linear, false).rotation, q, 1e-12));
    CHECK(same_rotation(short_way, quat_from_axis_angle({0, 1, 0}, kPi / 4), 1e-9));
    CHECK(same_rotation(long_way, quat_from_axis_angle({0, -1, 0}, 3 * kPi / 4), 1e-9));
  }
}

TEST_CASE("key_span: each key's own time starts its segment at u = 0", "[interp]") {
  const std::vector<double> times = {0.0, 1.0, 3.0, 4.5};
  for (Ease ease : {Ease::Linear, Ease::Smooth}) {
    for (std::size_t i = 0; i < times.size(); ++i) {
      INFO("key " << i);
      const KeySpan at = key_span(times, times[i], ease);
      CHECK(at.index == i);
      CHECK(at.u == 0);
    }
    // Inside a segment: u = (t − t_i) / (t_{i+1} − t_i), before easing.
    const KeySpan inside = key_span(times, 2.5, ease);
    CHECK(inside.index == 1);
    CHECK(inside.u == Approx(ease == Ease::Linear ? 0.75 : 0.75 * 0.75 * (3 - 1.5)));
  }
  // So step, which holds key i over [t_i, t_{i+1}), shows an interior key at its time.
  const Quat a = quat_from_axis_angle({0, 0, 1}, 0.5), b = quat_from_axis_angle({1, 0, 0}, 1.5),
             c = quat_from_axis_angle({0, 1, 0}, 2.5);
  const auto keys = keys_of({{0, a}, {1, b}, {3, c}});
  CHECK(
      same_rotation(sample_rotation(keys, 1.0, Interpolation::Step, Ease::Linear).rotation, b, 0));
  CHECK(same_rotation(sample_rotation(keys, 2.999, Interpolation::Step, Ease::Linear).rotation, b,
                      0));
}

TEST_CASE("Every method approaches each key from both sides: the path is continuous", "[interp]") {
  std::mt19937_64 rng(1999);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::pair<double, Quat>> list;
    Quat q(1, 0, 0, 0);
    for (double t : {0.0, 0.6, 1.9, 2.4}) {
      q = quat_from_axis_angle(test::random_unit(rng), 1.4) * q;
      list.push_back({t, trial % 2 && list.size() % 2 ? -q : q});  // some stored as −q
    }
    const auto keys = keys_of(list);
    for (Interpolation m : kUnitMethods) {
      if (m == Interpolation::Step) continue;
      for (const auto& k : keys) {
        INFO("trial " << trial << " method " << int(m) << " key at " << k.time);
        for (double side : {-1e-7, 1e-7}) {
          const RotationSample s = sample_rotation(keys, k.time + side, m, Ease::Linear);
          REQUIRE(same_rotation(s.rotation, k.rotation, 1e-5));
        }
      }
    }
  }
}

TEST_CASE("A glTF LINEAR rotation track is slerp: the angle grows linearly in time",
          "[interp][gltf]") {
  // Not nlerp, whose angle runs ahead near the ends and behind near the middle.
  const Quat a = quat_from_axis_angle({0, 1, 0}, 0.2), b = quat_from_axis_angle({1, 1, 0}, 2.6);
  SampledTrack track;
  track.mode = SampledTrack::Mode::Linear;
  track.times = {2.0, 4.0};
  track.values = {{a.x, a.y, a.z, a.w}, {b.x, b.y, b.z, b.w}};
  const double total = angle_between(a, b);
  for (double u = 0; u <= 1.0; u += 0.125) {
    const Quat q = sample_track_rotation(track, 2.0 + 2 * u);
    INFO("u = " << u);
    REQUIRE(glm::length(q) == Approx(1).margin(1e-12));
    REQUIRE(angle_between(a, q) == Approx(u * total).margin(1e-9));
    REQUIRE(angle_between(q, b) == Approx((1 - u) * total).margin(1e-9));
  }
}

TEST_CASE("CUBICSPLINE is Hermite: each key's value, out-tangent after it, in-tangent before it",
          "[interp][gltf]") {
  // glTF 2.0: p(t) = h00 v_k + h10 Δt b_k + h01 v_{k+1} + h11 Δt a_{k+1}, so that p passes
  // through the values with dp/dt = b_k (out-tangent, per second) just after key k and
  // dp/dt = a_{k+1} (in-tangent) just before key k+1. Unevenly spaced keys, distinct
  // tangents everywhere, including the two glTF never uses (a_0 and b_last).
  SampledTrack track;
  track.mode = SampledTrack::Mode::CubicSpline;
  track.times = {1.0, 3.0, 3.5};
  track.values = {{0, 0, 0, 0}, {1, 2, 3, 0}, {4, 4, 4, 0}};
  track.in_tangents = {{90, 90, 90, 0}, {-1, 0.5, 2, 0}, {3, 0, -1, 0}};
  track.out_tangents = {{2, -1, 0.5, 0}, {0, 1, -2, 0}, {70, 70, 70, 0}};
  const double h = 1e-5;
  // dp/dt from one side by a second-order one-sided difference.
  auto slope = [&](double t, double side) {
    const Vec3 p0 = sample_track_vector(track, t), p1 = sample_track_vector(track, t + side * h),
               p2 = sample_track_vector(track, t + 2 * side * h);
    return side * (4.0 * p1 - p2 - 3.0 * p0) / (2 * h);
  };
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    INFO("key " << k);
    const double t = track.times[k];
    CHECK(near(sample_track_vector(track, t), Vec3(track.values[k]), 1e-12));
    if (k + 1 < track.times.size()) CHECK(near(slope(t, +1), Vec3(track.out_tangents[k]), 1e-6));
    if (k > 0) CHECK(near(slope(t, -1), Vec3(track.in_tangents[k]), 1e-6));
  }
}

TEST_CASE(
    "squad: at an interior key the angular velocity is the mean of the slopes to its "
    "neighbours",
    "[interp][squad]") {
  // docs/scene-format.md: one angular velocity per key, the mean of the slopes
  // 2 log(q_k⁻¹ q_{k+1}) / Δt_k and −2 log(q_k⁻¹ q_{k−1}) / Δt_{k−1} (in q_k's frame).
  std::mt19937_64 rng(1987);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> times = {0.0, 0.7, 1.2, 2.6, 3.0};
    std::vector<std::pair<double, Quat>> list;
    Quat q(1, 0, 0, 0);
    for (double t : times) {
      q = quat_from_axis_angle(test::random_unit(rng), 0.9) * q;
      list.push_back({t, q});
    }
    const auto keys = keys_of(list);
    const double h = 1e-6;
    for (std::size_t k = 1; k + 1 < times.size(); ++k) {
      const Quat inv = glm::inverse(keys[k].rotation);
      const Vec3 ahead = 2.0 * log_unit(inv * keys[k + 1].rotation) / (times[k + 1] - times[k]);
      const Vec3 behind = -2.0 * log_unit(inv * keys[k - 1].rotation) / (times[k] - times[k - 1]);
      const Vec3 expected = 0.5 * (ahead + behind);
      const Quat before =
          sample_rotation(keys, times[k] - h, Interpolation::Squad, Ease::Linear).rotation;
      const Quat after =
          sample_rotation(keys, times[k] + h, Interpolation::Squad, Ease::Linear).rotation;
      const Quat d = glm::inverse(before) * after;  // body frame, near q_k
      const Vec3 measured = 2.0 * log_unit(d.w < 0 ? -d : d) / (2 * h);
      INFO("trial " << trial << " key " << k);
      REQUIRE(test::near(measured, expected, 1e-4 * std::max(1.0, glm::length(expected))));
    }
  }
}

TEST_CASE("log and exp of unit quaternions are inverse: log(cos θ/2 + u sin θ/2) = u θ/2",
          "[interp][algebra]") {
  // For every angle in [0, 2π): a quaternion with w < 0 is a turn by more than π, whose
  // log is longer than π/2 (it is not folded onto the shorter −q).
  std::mt19937_64 rng(1843);
  std::uniform_real_distribution<double> angle(0, 2 * kPi);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 u = test::random_unit(rng);
    const double theta = angle(rng);
    const Quat q = quat_from_axis_angle(u, theta);
    INFO("θ = " << theta);
    REQUIRE(near(log_unit(q), u * (theta / 2), 1e-12));
    REQUIRE(near(exp_pure(log_unit(q)), q, 1e-12));
    REQUIRE(near(exp_pure(u * (theta / 2)), q, 1e-12));
  }
  CHECK(near(log_unit(Quat(1, 0, 0, 0)), Vec3(0.0), 0));
}

TEST_CASE("matrix interpolation is the entry-wise lerp (1 − u) R_a + u R_b", "[interp][matrix]") {
  std::mt19937_64 rng(1855);
  for (int trial = 0; trial < 20; ++trial) {
    const Quat a = glm::normalize(test::random_quat(rng)),
               b = glm::normalize(test::random_quat(rng));
    const auto keys = keys_of({{1.0, a}, {5.0, b}});
    const Mat3 ra = rotation_matrix(a), rb = rotation_matrix(b);
    for (double u : {0.0, 1e-9, 0.1, 0.25, 0.7, 1 - 1e-9, 1.0}) {
      INFO("trial " << trial << " u = " << u);
      const RotationSample s =
          sample_rotation(keys, 1.0 + 4 * u, Interpolation::Matrix, Ease::Linear);
      for (int c = 0; c < 3; ++c) REQUIRE(near(s.matrix[c], (1 - u) * ra[c] + u * rb[c], 1e-9));
      // The quaternion reported beside it is nlerp's, on the shorter arc.
      REQUIRE(same_rotation(s.rotation, nlerp_shorter(a, b, u), 1e-12));
    }
  }
}
