#include "scene/copies.hpp"

#include "scene/scatter.hpp"

namespace quatray {

namespace {
// Rounded in functions of their own, not inline: in one expression, GCC 12.2's SLP
// vectorizer at -O3 drops the rounding of double -> float -> double pairs (a CSV
// copy's quaternion came back with y and z unrounded, and its pixels changed).
[[gnu::noinline]] glm::vec3 single(const Vec3& v) {
  return glm::vec3(v);
}
[[gnu::noinline]] glm::quat single(const Quat& q) {
  return glm::quat(q);
}
[[gnu::noinline]] float single(double x) {
  return static_cast<float>(x);
}
}  // namespace

CopyPose rendered_copy(const InstanceSet& set, std::size_t k) {
  CopyPose c;
  if (!set.csv_positions.empty()) {
    // Rounded here rather than stored rounded: the same floats, half the memory of both.
    c.position = Vec3(single(set.csv_positions[k]));
    c.rotation = Quat(single(set.csv_rotations[k]));
    if (!set.csv_scales.empty()) c.scale = single(set.csv_scales[k]);
    return c;
  }
  c.position = Vec3(set.positions[k]);
  c.rotation = Quat(set.rotations[k]);
  if (!set.scales.empty()) c.scale = set.scales[k];
  if (!set.spin_axes.empty()) c.spin_axis = Vec3(set.spin_axes[k]);
  return c;
}

CopyPose exact_copy(const InstanceSet& set, std::size_t k) {
  if (set.scatter) {
    const ScatterCopy s = scatter_copy(*set.scatter, k);
    return {s.position, s.rotation, s.scale, s.spin_axis};
  }
  if (!set.csv_positions.empty()) {
    CopyPose c;
    c.position = set.csv_positions[k];
    c.rotation = set.csv_rotations[k];
    if (!set.csv_scales.empty()) c.scale = set.csv_scales[k];
    return c;
  }
  return rendered_copy(set, k);  // a set made by hand holds nothing finer
}

Quat copy_rotation(const InstanceSet& set, const CopyPose& copy, double time) {
  if (set.spin_axes.empty()) return copy.rotation;
  return quat_from_axis_angle(copy.spin_axis, set.spin_radians_per_second * time) * copy.rotation;
}

Mat4 node_from_copy(const InstanceSet& set, const CopyPose& copy, double time) {
  Mat4 m(rotation_matrix(copy_rotation(set, copy, time)) * copy.scale);
  m[3] = glm::dvec4(copy.position, 1.0);
  return m;
}

}  // namespace quatray
