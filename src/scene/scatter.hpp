#pragma once
// Scattered instances, generated exactly as the format specifies so that a seed gives
// the same instances on every machine: SplitMix64, 53-bit uniforms, nine draws per
// instance (position ×3, Shoemake's uniform rotation ×3, scale, spin axis ×2).

#include <cstdint>

#include "scene/scene.hpp"

namespace quatray {

/// Sebastiano Vigna's SplitMix64, as the scene format defines it.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// (next >> 11) · 2⁻⁵³, in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

struct ScatterSpec {
  long long count = 0;
  uint64_t seed = 0;
  Vec3 low{0.0}, high{0.0};  ///< the box `within`, in the node's frame
  enum class Orientation { Uniform, Fixed, Euler } orientation = Orientation::Uniform;
  /// Orientation::Euler (an extension, for teaching): angles about X, Y, Z uniform in
  /// [0°, 360°) from the same three draws, turned in this order. Not uniform over the
  /// rotations: it crowds the orientations near gimbal lock.
  EulerOrder euler_order = EulerOrder::XYZ;
  double scale_min = 1, scale_max = 1;
  std::optional<double> spin_degrees_per_second;
};

/// Shoemake's uniformly distributed unit quaternion [w, x, y, z] from three uniforms.
Quat shoemake_quaternion(double u1, double u2, double u3);

/// The instances a scatter spec describes.
InstanceSet scatter_instances(const ScatterSpec& spec);

}  // namespace quatray
