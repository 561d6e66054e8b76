#include "math/interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace quatray {

KeySpan key_span(const std::vector<double>& times, double t, Ease ease) {
  if (times.size() < 2 || t <= times.front()) return {0, 0};
  if (t >= times.back()) return {times.size() - 1, 0};
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t i = static_cast<std::size_t>(after - times.begin()) - 1;
  double u = (t - times[i]) / (times[i + 1] - times[i]);
  if (ease == Ease::Smooth) u = u * u * (3 - 2 * u);
  return {i, u};
}

Quat slerp_shorter(const Quat& a, const Quat& b, double u) {
  return glm::slerp(a, b, u);  // GLM's slerp takes the shorter arc (glm::mix does not)
}

Quat nlerp_shorter(const Quat& a, const Quat& b, double u) {
  const Quat near_b = glm::dot(a, b) < 0 ? -b : b;
  return glm::normalize(a * (1 - u) + near_b * u);
}

Vec3 log_unit(const Quat& q) {
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s == 0) return Vec3(0.0);
  return v * (std::atan2(s, q.w) / s);
}

Quat exp_pure(const Vec3& v) {
  const double angle = glm::length(v);
  if (angle == 0) return Quat(1, 0, 0, 0);
  const Vec3 axis = v * (std::sin(angle) / angle);
  return quat_wxyz(std::cos(angle), axis.x, axis.y, axis.z);
}

Vec3 euler_xyz_from_quat(const Quat& q) {
  const Mat3 r = rotation_matrix(q);  // r[col][row]; R = Rz Ry Rx
  const double sy = -r[0][2];
  if (std::abs(sy) > 1 - 1e-12) {
    const double y = std::copysign(kPi / 2, sy);
    const double x = sy > 0 ? std::atan2(r[1][0], r[1][1]) : std::atan2(-r[1][0], r[1][1]);
    return {x, y, 0.0};
  }
  return {std::atan2(r[1][2], r[2][2]), std::asin(std::clamp(sy, -1.0, 1.0)),
          std::atan2(r[0][1], r[0][0])};
}

namespace {

std::vector<double> times_of(const std::vector<RotationKey>& keys) {
  std::vector<double> t;
  for (const auto& k : keys) t.push_back(k.time);
  return t;
}

/// Keys made to agree in sign with their predecessor, so each segment is the short arc.
/// (Or, with shorter_arc false, the keys as written.)
std::vector<Quat> hemisphere_aligned(const std::vector<RotationKey>& keys, bool shorter_arc) {
  std::vector<Quat> q;
  for (const auto& k : keys)
    q.push_back(shorter_arc && !q.empty() && glm::dot(q.back(), k.rotation) < 0 ? -k.rotation
                                                                                : k.rotation);
  return q;
}

/// Squad between keys i and i+1 (Shoemake), with inner control points chosen from a
/// shared angular velocity at each key, so the angular velocity is continuous in time
/// even when the keys are unevenly spaced.
Quat squad(const std::vector<RotationKey>& keys, std::size_t i, double u, bool shorter_arc) {
  const std::vector<Quat> q = hemisphere_aligned(keys, shorter_arc);
  auto velocity = [&](std::size_t k) -> Vec3 {  // in q_k's frame, per second (log units)
    if (k == 0 || k + 1 >= q.size()) return Vec3(0.0);
    const Quat inv = glm::inverse(q[k]);
    const Vec3 ahead = log_unit(inv * q[k + 1]) / (keys[k + 1].time - keys[k].time);
    const Vec3 behind = -log_unit(inv * q[k - 1]) / (keys[k].time - keys[k - 1].time);
    return 0.5 * (ahead + behind);
  };
  const double dt = keys[i + 1].time - keys[i].time;
  // Derivative at the segment's start: L + 2 log(q_i⁻¹ a) must equal ω_i Δt.
  const Vec3 l_start = log_unit(glm::inverse(q[i]) * q[i + 1]);
  const bool start_is_end = i == 0;
  const Vec3 d_start = start_is_end ? l_start : velocity(i) * dt;
  const Quat a = q[i] * exp_pure(0.5 * (d_start - l_start));
  // At its end: −log(q_{i+1}⁻¹ q_i) − 2 log(q_{i+1}⁻¹ b) must equal ω_{i+1} Δt.
  const Vec3 l_end = log_unit(glm::inverse(q[i + 1]) * q[i]);
  const bool end_is_end = i + 2 >= q.size();
  const Vec3 d_end = end_is_end ? -l_end : velocity(i + 1) * dt;
  const Quat b = q[i + 1] * exp_pure(-0.5 * (d_end + l_end));
  // The inner interpolations are oriented (glm::mix), not shortest-arc.
  return glm::normalize(glm::mix(glm::mix(q[i], q[i + 1], u), glm::mix(a, b, u), 2 * u * (1 - u)));
}

Vec3 euler_of(const RotationKey& k) {
  return k.euler_xyz ? *k.euler_xyz : euler_xyz_from_quat(k.rotation);
}

/// Euler angles unwrapped (±2π per component) to lie nearest the reference's.
Vec3 unwrapped_near(const Vec3& reference, Vec3 angles) {
  for (int c = 0; c < 3; ++c)
    angles[c] += 2 * kPi * std::round((reference[c] - angles[c]) / (2 * kPi));
  return angles;
}

/// The Euler angles of key `last`, unwrapped along the whole list from key 0: written
/// angles as written, the others decomposed and unwrapped to the nearest of the previous
/// key's unwrapped angles. (Unwrapping per interval, against the previous key's own
/// decomposition, lets an interval that follows an unwrapped key turn an extra 360°.)
Vec3 euler_along(const std::vector<RotationKey>& keys, std::size_t last) {
  Vec3 angles = euler_of(keys[0]);
  for (std::size_t k = 1; k <= last; ++k)
    angles = keys[k].euler_xyz ? *keys[k].euler_xyz : unwrapped_near(angles, euler_of(keys[k]));
  return angles;
}

RotationSample from_quat(const Quat& q) {
  return {q, rotation_matrix(q)};
}

}  // namespace

RotationSample sample_rotation(const std::vector<RotationKey>& keys, double t, Interpolation method,
                               Ease ease, bool shorter_arc) {
  const KeySpan span = key_span(times_of(keys), t, ease);
  const std::size_t i = span.index;
  if (i + 1 >= keys.size() || span.u == 0) return from_quat(keys[i].rotation);
  const RotationKey& a = keys[i];
  const RotationKey& b = keys[i + 1];
  switch (method) {
    case Interpolation::Slerp:
      return from_quat(shorter_arc ? slerp_shorter(a.rotation, b.rotation, span.u)
                                   : glm::mix(a.rotation, b.rotation, span.u));  // oriented
    case Interpolation::Nlerp:
      return from_quat(shorter_arc
                           ? nlerp_shorter(a.rotation, b.rotation, span.u)
                           : glm::normalize(a.rotation * (1 - span.u) + b.rotation * span.u));
    case Interpolation::Squad:
      return from_quat(squad(keys, i, span.u, shorter_arc));
    case Interpolation::Step:
      return from_quat(a.rotation);
    case Interpolation::Euler: {
      const Vec3 ea = euler_along(keys, i);
      const Vec3 eb = b.euler_xyz ? *b.euler_xyz : unwrapped_near(ea, euler_of(b));
      return from_quat(quat_from_euler(glm::mix(ea, eb, span.u), EulerOrder::XYZ));
    }
    case Interpolation::Matrix: {
      const Mat3 m =
          rotation_matrix(a.rotation) * (1 - span.u) + rotation_matrix(b.rotation) * span.u;
      // The matrix shrinks and shears; the quaternion reported beside it is the nlerp.
      return {nlerp_shorter(a.rotation, b.rotation, span.u), m};
    }
  }
  return from_quat(a.rotation);
}

Vec3 sample_vector(const std::vector<VectorKey>& keys, double t, Ease ease) {
  std::vector<double> times;
  for (const auto& k : keys) times.push_back(k.time);
  const KeySpan span = key_span(times, t, ease);
  if (span.index + 1 >= keys.size()) return keys[span.index].value;
  return glm::mix(keys[span.index].value, keys[span.index + 1].value, span.u);
}

namespace {

/// The raw sample of a track at t: glTF's clamping, STEP, LINEAR (component-wise, or
/// slerp for rotations) and CUBICSPLINE (Hermite).
glm::dvec4 sample_track(const SampledTrack& k, double t, bool rotation) {
  const std::size_t n = k.times.size();
  if (n == 0) return glm::dvec4(0.0);
  if (n == 1 || t <= k.times.front()) return k.values.front();
  if (t >= k.times.back()) return k.values.back();
  const std::size_t i =
      std::size_t(std::upper_bound(k.times.begin(), k.times.end(), t) - k.times.begin()) - 1;
  const double dt = k.times[i + 1] - k.times[i];
  const double u = (t - k.times[i]) / dt;
  const glm::dvec4 &a = k.values[i], &b = k.values[i + 1];
  switch (k.mode) {
    case SampledTrack::Mode::Step:
      return a;
    case SampledTrack::Mode::Linear: {
      if (!rotation) return glm::mix(a, b, u);
      const Quat q = slerp_shorter(quat_wxyz(a.w, a.x, a.y, a.z), quat_wxyz(b.w, b.x, b.y, b.z), u);
      return {q.x, q.y, q.z, q.w};
    }
    case SampledTrack::Mode::CubicSpline: {
      const double u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * dt * k.out_tangents[i] +
             (-2 * u3 + 3 * u2) * b + (u3 - u2) * dt * k.in_tangents[i + 1];
    }
  }
  return a;
}

}  // namespace

glm::dvec3 sample_track_vector(const SampledTrack& track, double t) {
  return glm::dvec3(sample_track(track, t, false));
}

Quat sample_track_rotation(const SampledTrack& track, double t) {
  const glm::dvec4 v = sample_track(track, t, true);
  const Quat q = quat_wxyz(v.w, v.x, v.y, v.z);
  return is_zero(q) ? Quat(1, 0, 0, 0) : unit_quaternion(q);
}

}  // namespace quatray
