#pragma once
// The values expressions of t drive (scene/parameters.hpp), at one moment: a node's
// rotate, translate and scale, the camera, the lights. An expression whose value is not
// finite at the moment drawn is a scene error naming its key and the moment.

#include <vector>

#include "scene/pose.hpp"
#include "scene/scene.hpp"

namespace quatray {

class Moment {
 public:
  Moment(const Scene& scene, double time);

  double time() const { return slots_[kSlotTime]; }
  /// Expression `expression`'s value now, or `loaded` for -1.
  double value(int expression, double loaded) const;
  double value(const AnimatedNumber& n) const { return value(n.expression, n.value); }
  Vec3 vector(const Vec3& loaded, const VectorExpressions& expressions) const;
  /// A `rotate` written with expressions: its forms evaluated and composed.
  Quat rotation(const std::vector<RotationStep>& steps) const;

 private:
  Quat step_rotation(const RotationStep& step) const;

  const Scene& scene_;
  std::vector<double> slots_;
};

/// The camera at `time`; `posed` (the nodes at that moment) serves `look_at: NODE`.
Camera camera_at(const Scene& scene, double time, const std::vector<PosedNode>& posed);

/// How long the camera's shutter stays open, in seconds at `fps` frames a second
/// (0: no motion blur).
double shutter_seconds(const Scene& scene, double fps);

/// The lights at `time`.
std::vector<Light> lights_at(const Scene& scene, double time);

/// A label's `at`, `offset` and `size` at `time` (its text is resolved elsewhere).
Label label_at(const Scene& scene, const Label& label, double time);

}  // namespace quatray
