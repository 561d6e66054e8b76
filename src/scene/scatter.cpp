#include "scene/scatter.hpp"

#include <algorithm>
#include <cmath>

namespace quatray {

Quat shoemake_quaternion(double u1, double u2, double u3) {
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * kPi * u2, t3 = 2 * kPi * u3;
  return quat_wxyz(a * std::sin(t2), a * std::cos(t2), b * std::sin(t3), b * std::cos(t3));
}

namespace {

constexpr uint64_t kDrawsPerCopy = 9;

Quat orientation(const ScatterSpec& spec, double u1, double u2, double u3) {
  switch (spec.orientation) {
    case ScatterSpec::Orientation::Uniform:
      return shoemake_quaternion(u1, u2, u3);
    case ScatterSpec::Orientation::Euler:
      return quat_from_euler(2 * kPi * Vec3(u1, u2, u3), spec.euler_order);
    case ScatterSpec::Orientation::Fixed:
      break;
  }
  return Quat(1, 0, 0, 0);
}

/// The next copy's nine draws. All nine are drawn whatever the options, so a seed
/// always gives the same positions.
ScatterCopy draw_copy(const ScatterSpec& spec, SplitMix64& rng) {
  ScatterCopy c;
  for (int i = 0; i < 3; ++i)
    c.position[i] = spec.low[i] + rng.uniform() * (spec.high[i] - spec.low[i]);
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double us = rng.uniform();
  const double uz = rng.uniform(), uphi = rng.uniform();
  c.rotation = orientation(spec, u1, u2, u3);
  c.scale = spec.scale_min + us * (spec.scale_max - spec.scale_min);
  const double z = 2 * uz - 1, phi = 2 * kPi * uphi, r = std::sqrt(std::max(0.0, 1 - z * z));
  c.spin_axis = Vec3(r * std::cos(phi), r * std::sin(phi), z);
  return c;
}

}  // namespace

ScatterCopy scatter_copy(const ScatterSpec& spec, std::size_t k) {
  SplitMix64 rng = SplitMix64::after(spec.seed, kDrawsPerCopy * static_cast<uint64_t>(k));
  return draw_copy(spec, rng);
}

InstanceSet scatter_instances(const ScatterSpec& spec) {
  InstanceSet set;
  set.scatter = spec;
  const auto n = static_cast<std::size_t>(spec.count);
  set.positions.reserve(n);
  set.rotations.reserve(n);
  const bool scaled = spec.scale_min != 1 || spec.scale_max != 1;
  if (scaled) set.scales.reserve(n);
  if (spec.spin_degrees_per_second) {
    set.spin_axes.reserve(n);
    set.spin_radians_per_second = radians_from_degrees(*spec.spin_degrees_per_second);
  }
  SplitMix64 rng(spec.seed);
  for (std::size_t k = 0; k < n; ++k) {
    const ScatterCopy c = draw_copy(spec, rng);
    set.positions.emplace_back(c.position);
    set.rotations.emplace_back(c.rotation);
    if (scaled) set.scales.push_back(static_cast<float>(c.scale));
    if (spec.spin_degrees_per_second) set.spin_axes.emplace_back(c.spin_axis);
  }
  return set;
}

}  // namespace quatray
