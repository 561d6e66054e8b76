#include "render/camera.hpp"

#include <cmath>

namespace quatray {

CameraModel::CameraModel(const Camera& camera, int width, int height)
    : projection_(camera.projection),
      position_(camera.position),
      aspect_(static_cast<double>(width) / height),
      width_(width),
      height_(height) {
  forward_ = glm::normalize(camera.look_at - camera.position);
  right_ = glm::normalize(glm::cross(forward_, camera.up));
  up_ = glm::cross(right_, forward_);
  half_height_ = projection_ == Projection::Perspective
                     ? std::tan(radians_from_degrees(camera.fov_degrees) / 2)
                     : camera.height / 2;
  // Per-ray work is then multiplications only: no divisions in the hot path.
  x_scale_ = 2.0 * aspect_ * half_height_ / width_;
  y_scale_ = -2.0 * half_height_ / height_;
}

std::optional<glm::dvec2> CameraModel::project(const glm::dvec3& point) const {
  const glm::dvec3 d = point - position_;
  double sx = glm::dot(d, right_), sy = glm::dot(d, up_);
  if (projection_ == Projection::Perspective) {
    const double depth = glm::dot(d, forward_);
    if (depth <= 0) return std::nullopt;
    sx /= depth, sy /= depth;
  }
  return glm::dvec2((sx + aspect_ * half_height_) / x_scale_, (sy - half_height_) / y_scale_);
}

}  // namespace quatray
