#pragma once
// Which instance a camera ray through a point of the image meets first: what the
// explorer's click on the picture selects. The same camera rays as the renderer's
// (render/camera.hpp), at the shutter's opening, so what is picked is what is drawn at
// that point, not a guess from projected positions.

#include <optional>

#include "accel/instances.hpp"

namespace quatray {

/// The nearest surface a camera ray meets.
struct Pick {
  int node = -1;          ///< index into Scene::nodes
  int copy = -1;          ///< copy of the node's scatter or instances; -1: the node itself
  double distance = 0;    ///< along the ray, in world units
  glm::dvec3 point{0.0};  ///< world space
};

/// The instance met first by the ray through image point (x, y), in pixel units of a
/// `width` x `height` image (pixel (i, j) covers [i, i+1) x [j, j+1), its centre at
/// (i + 0.5, j + 0.5)); nothing when the ray leaves the scene.
std::optional<Pick> pick(const InstancedScene& instances, const Camera& camera, int width,
                         int height, double x, double y);

}  // namespace quatray
