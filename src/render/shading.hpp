#pragma once
// Whitted-style shading: Blinn-Phong with directional and point lights, hard
// shadows, constant ambient and mirror reflection, patterns in object space.

#include <cstdint>

#include "accel/instances.hpp"
#include "render/camera.hpp"

namespace quatray {

struct RayCounts {
  uint64_t camera = 0;
  uint64_t shadow = 0;
  uint64_t reflection = 0;
  uint64_t total() const { return camera + shadow + reflection; }
  RayCounts& operator+=(const RayCounts& o) {
    camera += o.camera, shadow += o.shadow, reflection += o.reflection;
    return *this;
  }
};

struct TraceResult {
  glm::vec3 color{0.0f};
  bool hit = false;  ///< the ray met geometry (for alpha)
};

class Tracer {
 public:
  /// `up` (unit) orients the background gradient for rays that leave the scene.
  Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& up, int max_depth);

  /// Traces a camera ray; `image_v` in [0, 1] (top to bottom) places it in the
  /// background gradient if it misses.
  TraceResult trace_camera(const Ray& ray, double image_v, RayCounts& counts) const;

 private:
  struct Hit;
  TraceResult trace(const Ray& ray, int depth, RayCounts& counts) const;
  bool intersect(const Ray& ray, Hit& hit) const;
  bool occluded(const Ray& ray, float distance) const;
  glm::vec3 shade(const Ray& ray, const Hit& hit, int depth, RayCounts& counts) const;
  glm::vec3 surface_color(const Material& m, const Hit& hit) const;
  glm::vec3 background_along(const glm::vec3& direction) const;

  const Scene& scene_;
  const InstancedScene& instances_;
  glm::vec3 camera_up_;
  int max_depth_;
};

}  // namespace quatray
