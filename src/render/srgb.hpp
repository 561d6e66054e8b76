#pragma once
// The sRGB transfer function (IEC 61966-2-1), both ways, clamped to [0, 1]: image
// files encode with it, and labels blend in the encoded space.

#include <cmath>

namespace quatray {

inline float srgb_from_linear(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c >= 1.0f) return 1.0f;
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline float linear_from_srgb(float v) {
  if (!(v > 0.0f)) return 0.0f;
  if (v >= 1.0f) return 1.0f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

}  // namespace quatray
