#pragma once
// Whitted-style shading: Blinn-Phong with directional and point lights, hard
// shadows, constant ambient and mirror reflection, patterns in object space.

#include <cstdint>
#include <limits>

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

  /// The same for a 4x4 block of camera rays traced as one Embree packet (coherent
  /// rays share traversal work); lanes not `valid` are left alone.
  void trace_camera_packet(const Ray (&rays)[16], const bool (&valid)[16],
                           const double (&image_v)[16], TraceResult (&results)[16],
                           RayCounts& counts) const;

 private:
  struct Hit;
  /// Lights and materials in the float form shading uses, converted once.
  struct ShadingLight {
    bool directional;
    glm::vec3 to_light;  ///< directional: unit, towards the light
    glm::vec3 position;  ///< point
    glm::vec3 radiance;  ///< colour · intensity
    bool shadows;
  };
  struct ShadingMaterial {
    glm::vec3 color, color2, emission;
    float diffuse, specular, shininess, reflect, pattern_scale;
    Pattern pattern;
  };

  /// What Embree reports of a hit, from a single ray or a packet lane.
  struct EmbreeHit {
    float t, u, v;
    glm::vec3 ng;  ///< object space, unnormalised
    unsigned geom, prim, inst;
  };
  void resolve(const Ray& ray, const EmbreeHit& embree_hit, Hit& hit) const;
  /// A hit's world-space normals before normalising (the shading one only for smooth
  /// parts): a packet normalises all its lanes in one loop, so that their independent
  /// square roots and divisions overlap instead of each waiting on the one before.
  struct RawNormals {
    glm::vec3 geometric, shading;
    bool smooth;
  };
  /// Everything of `hit` but its normals, which come back in `raw`.
  void resolve_frame(const Ray& ray, const EmbreeHit& embree_hit, Hit& hit, RawNormals& raw) const;
  /// Scales the normals by their inverse lengths (as glm::normalize does) and orients
  /// them: the geometric one towards the ray, the shading one to the geometric one's side.
  static void orient_normals(Hit& hit, const RawNormals& raw, float inverse_geometric,
                             float inverse_shading);
  glm::vec3 gradient(double image_v) const;
  TraceResult trace(const Ray& ray, int depth, RayCounts& counts) const;
  bool intersect(const Ray& ray, Hit& hit) const;
  bool occluded(const Ray& ray, float distance) const;
  /// Where a light is seen from a hit, and whether it lights the surface at all.
  /// No default values: a packet keeps 16 x kMaxPacketLights of them and fills only
  /// those it uses (sample_light sets every field).
  struct LightSample {
    glm::vec3 to_light;
    float distance;
    float falloff;
    float lambert;
    bool lit;
  };
  /// What a packet already worked out per light for one hit: where the light is and
  /// whether its shadow ray was occluded (null: shading works it out itself).
  struct Presampled {
    const LightSample* lights = nullptr;
    const bool* blocked = nullptr;
    const glm::vec3* shadow_origin = nullptr;
  };
  glm::vec3 shade(const Ray& ray, const Hit& hit, int depth, RayCounts& counts,
                  const Presampled& given) const;
  glm::vec3 surface_color(const ShadingMaterial& m, const Hit& hit) const;
  glm::vec3 background_along(const glm::vec3& direction) const;
  glm::vec3 shade_lights(const Ray& ray, const Hit& hit, const ShadingMaterial& m,
                         const glm::vec3& albedo, const glm::vec3& shadow_origin, RayCounts& counts,
                         const Presampled& given) const;
  /// Written in place: returning it by value and copying it into a packet's array
  /// stalled on store forwarding.
  void sample_light(const ShadingLight& light, const Hit& hit, LightSample& sample) const;
  /// Shadow rays of a camera packet are traced as packets for up to this many lights.
  static constexpr std::size_t kMaxPacketLights = 8;

  const Scene& scene_;
  const InstancedScene& instances_;
  std::vector<ShadingLight> lights_;
  std::vector<ShadingMaterial> materials_;
  glm::vec3 ambient_;
  glm::vec3 camera_up_;
  int max_depth_;
};

}  // namespace quatray
