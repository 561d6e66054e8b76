#pragma once
// Sample positions inside a pixel and in the shutter interval. They depend only on
// the pixel, the sample index, the sample count and (for time) the frame, never on
// the scene or the thread that asks. Positions in the pixel are the same in every
// frame, so still parts of an animation do not shimmer from frame to frame.

#include <cstdint>

#include <glm/vec2.hpp>

namespace quatray {

/// The offset in [0, 1)² of sample `index` of `count` in pixel (x, y): the pixel
/// centre when count is 1, else Kensler's correlated multi-jittered pattern
/// (stratified in 2D and in each axis, for any count).
glm::dvec2 sample_offset(int x, int y, int index, int count);

/// The moment in [0, 1) of the shutter interval for that sample in `frame`:
/// stratified over the samples of a pixel and decorrelated from its position.
double sample_time(int x, int y, int index, int count, uint32_t frame);

}  // namespace quatray
