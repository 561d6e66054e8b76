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
  static constexpr uint64_t kGamma = 0x9E3779B97F4A7C15ull;
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  /// The generator after `draws` numbers from `seed`: its state only counts, so any
  /// copy's draws can be had without drawing the ones before (mod 2⁶⁴ wraps as next does).
  static SplitMix64 after(uint64_t seed, uint64_t draws) {
    return SplitMix64(seed + draws * kGamma);
  }
  uint64_t next() {
    uint64_t z = (state_ += kGamma);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// (next >> 11) · 2⁻⁵³, in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

/// One scattered copy in double, as the format defines it from its nine draws.
struct ScatterCopy {
  Vec3 position{0.0};
  Quat rotation{1, 0, 0, 0};  ///< unit
  double scale = 1;
  Vec3 spin_axis{0, 0, 1};  ///< unit, in the node's frame (drawn whether or not it spins)
};

/// Shoemake's uniformly distributed unit quaternion [w, x, y, z] from three uniforms.
Quat shoemake_quaternion(double u1, double u2, double u3);

/// Copy k of the spec, drawn on its own (the same numbers scatter_instances draws).
ScatterCopy scatter_copy(const ScatterSpec& spec, std::size_t k);

/// The instances a scatter spec describes, in single precision, with the spec kept.
InstanceSet scatter_instances(const ScatterSpec& spec);

}  // namespace quatray
