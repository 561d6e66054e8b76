#pragma once
// One copy of an instance set (scatter or instances) in its node's frame, read two
// ways: as rendering uses it, rounded to the single precision the set is kept in so
// that a million copies stay small, and exactly as the format defines it, in double,
// for what explain and label values report.

#include <cstddef>

#include "scene/scene.hpp"

namespace quatray {

/// Copy k's own pose in its node's frame (before any spin).
struct CopyPose {
  Vec3 position{0.0};
  Quat rotation{1, 0, 0, 0};  ///< unit
  double scale = 1;
  Vec3 spin_axis{0, 0, 1};  ///< used only when the set spins
};

/// What rendering uses: every value rounded to single precision.
CopyPose rendered_copy(const InstanceSet& set, std::size_t k);

/// The double the format defines: a scattered copy drawn again from its seed, a CSV
/// row's numbers as parsed.
CopyPose exact_copy(const InstanceSet& set, std::size_t k);

/// The copy's rotation at `time` in its node's frame: the set's spin (if any) after
/// the copy's own rotation.
Quat copy_rotation(const InstanceSet& set, const CopyPose& copy, double time);

/// node_from_copy = T(position) · R(copy_rotation) · S(scale).
Mat4 node_from_copy(const InstanceSet& set, const CopyPose& copy, double time);

}  // namespace quatray
