#pragma once
// The rendering stage: camera rays, sample positions, shading and the tiled
// renderer. Depends on accel/ and scene/; knows nothing about files or image formats.
//
// Image coordinates: pixel (0, 0) is the top-left; pixel (i, j) covers
// [i, i+1) x [j, j+1); +x is right, +y is down.

#include <optional>

#include <glm/geometric.hpp>

#include "scene/scene.hpp"

namespace quatray {

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  ///< unit length
  float time = 0.0f;    ///< in the shutter interval, 0 (open) to 1 (closed)
};

/// A scene camera fitted to an image size.
class CameraModel {
 public:
  CameraModel(const Camera& camera, int width, int height);

  /// The ray through image-plane point (x, y) in pixel units (inline: renderers call
  /// it in loops over a packet's lanes).
  Ray ray(double x, double y) const {
    const double sx = x * x_scale_ - aspect_ * half_height_;
    const double sy = y * y_scale_ + half_height_;
    if (projection_ == Projection::Orthographic)
      return {glm::vec3(position_ + sx * right_ + sy * up_), glm::vec3(forward_)};
    return {glm::vec3(position_), glm::vec3(glm::normalize(forward_ + sx * right_ + sy * up_))};
  }
  /// Where a world point appears in the image, in pixel units (the inverse of `ray`);
  /// nothing for a point behind a perspective camera.
  std::optional<glm::dvec2> project(const glm::dvec3& point) const;
  /// The camera's true up (unit, orthogonal to the view direction).
  const glm::dvec3& up() const { return up_; }

 private:
  Projection projection_;
  glm::dvec3 position_, forward_, right_, up_;
  double half_height_;  ///< perspective: tan(fov/2); orthographic: half the visible height
  double aspect_;
  double x_scale_, y_scale_;  ///< image-plane units per pixel
  int width_, height_;
};

}  // namespace quatray
