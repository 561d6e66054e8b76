#pragma once
// Reducing an 8-bit RGB image to a palette of at most 256 colours for GIF frames:
// Heckbert's median cut over a histogram of 6 bits per channel, each palette
// colour the mean of the pixels it stands for.

#include <array>
#include <cstdint>
#include <vector>

namespace quatray {

struct PalettedImage {
  std::vector<std::array<uint8_t, 3>> palette;  ///< at most the colours asked for
  std::vector<uint8_t> indices;                 ///< one per pixel, into palette
};

/// `rgb` holds pixel_count · 3 bytes; `max_colors` is 1 to 256.
PalettedImage quantize(const std::vector<unsigned char>& rgb, int max_colors);

}  // namespace quatray
