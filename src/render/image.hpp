#pragma once
// A rendered image in memory: linear RGB with alpha, top row first.

#include <vector>

#include <glm/vec4.hpp>

namespace quatray {

struct Image {
  int width = 0;
  int height = 0;
  /// Linear RGBA. With alpha output the colour is premultiplied by coverage.
  std::vector<glm::vec4> pixels;

  glm::vec4& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
};

}  // namespace quatray
