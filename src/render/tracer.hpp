#pragma once
// Tracing camera rays into the instanced scene, one at a time or 16 as one Embree
// packet. What a ray meets is coloured by the shading (render/shading.hpp, private to
// render/); what it misses takes the background gradient.

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/instances.hpp"
#include "render/camera.hpp"
#include "render/wide_lanes.hpp"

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

class Shader;

class Tracer {
 public:
  /// `up` (unit) orients the background gradient for rays that leave the scene.
  /// `lights`: as they are at the moment drawn.
  Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& up, int max_depth,
         const std::vector<Light>& lights);
  ~Tracer();

  /// Traces a camera ray; `image_v` in [0, 1] (top to bottom) places it in the
  /// background gradient if it misses.
  TraceResult trace_camera(const Ray& ray, double image_v, RayCounts& counts) const;

  /// The same for 16 camera rays traced as one Embree packet (samples of neighbouring
  /// pixels, see PacketShape: coherent rays share traversal work); lanes not `valid`
  /// are left alone.
  void trace_camera_packet(const Ray (&rays)[16], const bool (&valid)[16],
                           const double (&image_v)[16], TraceResult (&results)[16],
                           RayCounts& counts) const;

 private:
  /// trace_camera_packet's work, in wide and baseline copies (see wide_lanes.hpp; a
  /// function called from other files cannot have them).
  QUATRAY_WIDE_LANES void trace_packet(const Ray (&rays)[16], const bool (&valid)[16],
                                       const double (&image_v)[16], TraceResult (&results)[16],
                                       RayCounts& counts) const;
  /// The background a camera ray that misses sees, top (0) to bottom (1).
  glm::vec3 gradient(double image_v) const;

  const InstancedScene& instances_;
  glm::vec3 background_top_, background_bottom_;
  std::unique_ptr<const Shader> shader_;
};

}  // namespace quatray
