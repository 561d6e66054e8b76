#pragma once
// Sample positions inside a pixel and in the shutter interval. They depend only on
// the pixel, the sample index, the sample count and (for time) the frame, never on
// the scene or the thread that asks. Positions in the pixel are the same in every
// frame, so still parts of an animation do not shimmer from frame to frame.

#include <cstdint>

#include <glm/vec2.hpp>

namespace quatray {

/// Division of 32-bit unsigned numbers by one fixed divisor, exact for every
/// dividend, with a multiplication instead of a division (D. Lemire, O. Kaser,
/// N. Kurz, "Faster Remainder by Direct Computation", 2019): sample patterns divide
/// by the same few numbers millions of times a frame.
class FixedDivisor {
 public:
  explicit FixedDivisor(uint32_t d) : d_(d), m_(d == 1 ? 0 : UINT64_MAX / d + 1) {}
  uint32_t divisor() const { return d_; }
  uint32_t quotient(uint32_t a) const {
    return d_ == 1 ? a : static_cast<uint32_t>((static_cast<__uint128_t>(m_) * a) >> 64);
  }
  uint32_t remainder(uint32_t a) const {
    const uint64_t low = m_ * a;
    return static_cast<uint32_t>((static_cast<__uint128_t>(low) * d_) >> 64);
  }

 private:
  uint32_t d_;
  uint64_t m_;  ///< ceil(2⁶⁴ / d) (0 for d = 1, where the remainder is 0 too)
};

/// The sample positions and moments of one sample count, with what they divide by
/// worked out once (a renderer makes one per frame).
class SamplePattern {
 public:
  explicit SamplePattern(int count);
  /// The offset in [0, 1)² of sample `index` in pixel (x, y): the pixel centre when
  /// count is 1, else Kensler's correlated multi-jittered pattern (stratified in 2D
  /// and in each axis, for any count).
  glm::dvec2 offset(int x, int y, int index) const;
  /// The moment in [0, 1) of the shutter interval for that sample in `frame`:
  /// stratified over the samples of a pixel and decorrelated from its position.
  double time(int x, int y, int index, uint32_t frame) const;

 private:
  /// A divisor of the pattern: division by it in integers, and in doubles (by
  /// multiplying with the inverse where that is exact, for a power of two).
  struct Range {
    explicit Range(uint32_t l);
    uint32_t length() const { return divisor.divisor(); }
    uint32_t remainder(uint32_t a) const { return divisor.remainder(a); }
    uint32_t quotient(uint32_t a) const { return divisor.quotient(a); }
    double divide(double x) const { return power_of_two ? x * inverse : x / length(); }
    FixedDivisor divisor;
    uint32_t mask;  ///< the bits just covering length - 1
    bool power_of_two;
    double inverse;
  };

  /// The sample count (at least 1), m = floor(√count), n = ceil(count / m); declared
  /// in this order, which the constructor relies on.
  Range all_, columns_, rows_;
};

}  // namespace quatray
