#pragma once
// Sample positions inside a pixel. They depend only on the pixel, the sample index,
// the sample count and the frame, never on the scene or the thread that asks.

#include <cstdint>

#include <glm/vec2.hpp>

namespace quatray {

/// The offset in [0, 1)² of sample `index` of `count` in pixel (x, y) of `frame`:
/// the pixel centre when count is 1, else Kensler's correlated multi-jittered
/// pattern (stratified in 2D and in each axis, for any count).
glm::dvec2 sample_offset(int x, int y, int index, int count, uint32_t frame);

}  // namespace quatray
