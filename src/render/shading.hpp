#pragma once
// Whitted-style shading: Blinn-Phong with directional and point lights, hard
// shadows, constant ambient and mirror reflection, patterns in object space.

#include <cstdint>
#include <limits>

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

class Tracer {
 public:
  /// `up` (unit) orients the background gradient for rays that leave the scene.
  /// `lights`: as they are at the moment drawn (the scene's own when not given).
  Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& up, int max_depth);
  Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& up, int max_depth,
         const std::vector<Light>& lights);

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
  struct Hit;
  /// trace_camera_packet's work, in wide and baseline copies (see wide_lanes.hpp; a
  /// function called from other files cannot have them).
  QUATRAY_WIDE_LANES void trace_packet(const Ray (&rays)[16], const bool (&valid)[16],
                                       const double (&image_v)[16], TraceResult (&results)[16],
                                       RayCounts& counts) const;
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

  /// Shading works on up to this many hits at once, one array per quantity (loops over
  /// lanes then do 4 to 16 hits an instruction); a single ray is a batch of one.
  static constexpr int kLanes = 16;
  struct Lanes3 {
    float x[kLanes], y[kLanes], z[kLanes];
    glm::vec3 operator[](int i) const { return {x[i], y[i], z[i]}; }
    void set(int i, const glm::vec3& v) { x[i] = v.x, y[i] = v.y, z[i] = v.z; }
  };
  struct HitLanes;
  struct SurfaceLanes;
  /// Where one light is seen from each hit, whether it lights the surface at all, and
  /// whether its shadow ray was blocked.
  struct LightLanes {
    Lanes3 to_light;
    float distance[kLanes], falloff[kLanes], lambert[kLanes];
    int lit[kLanes], blocked[kLanes];  ///< 0 or 1: ints keep lane loops in one width
  };

  /// Colours of the hits (emission, ambient, lights with shadows, reflections).
  QUATRAY_WIDE_LANES void shade(const HitLanes& hits, int depth, RayCounts& counts,
                                glm::vec3 (&colors)[kLanes]) const;
  /// Points, unit normals facing the rays (the shading one on the geometric one's
  /// side), frames, materials and shadow-ray origins of the hits.
  QUATRAY_WIDE_LANES void resolve(const HitLanes& hits, SurfaceLanes& s) const;
  /// The per-instance reads of `resolve`: frames, materials and object-space normals.
  QUATRAY_WIDE_LANES void gather_frames(const HitLanes& hits, SurfaceLanes& s,
                                        Lanes3& raw_shading) const;
  QUATRAY_WIDE_LANES void find_albedo(const HitLanes& hits, SurfaceLanes& s) const;
  static glm::vec3 local_point(const HitLanes& hits, const SurfaceLanes& s, int i);
  QUATRAY_WIDE_LANES static void sample_light(const ShadingLight& light, const SurfaceLanes& s,
                                              int count, LightLanes& ls);
  QUATRAY_WIDE_LANES void find_blocked(const HitLanes& hits, const SurfaceLanes& s, LightLanes& ls,
                                       RayCounts& counts) const;
  /// Blinn-Phong: the light's diffuse and specular parts added to `color`.
  QUATRAY_WIDE_LANES static void add_light(const ShadingLight& light, const HitLanes& hits,
                                           const SurfaceLanes& s, const LightLanes& ls,
                                           Lanes3& color);
  /// Mirrors: traces the reflected rays (to max_depth) and mixes in what they see.
  QUATRAY_WIDE_LANES void add_reflections(const HitLanes& hits, const SurfaceLanes& s, int depth,
                                          RayCounts& counts, Lanes3& color) const;
  glm::vec3 gradient(double image_v) const;
  glm::vec3 background_along(const glm::vec3& direction) const;

  const Scene& scene_;
  const InstancedScene& instances_;
  std::vector<ShadingLight> lights_;
  std::vector<ShadingMaterial> materials_;
  glm::vec3 ambient_;
  glm::vec3 camera_up_;
  int max_depth_;
};

}  // namespace quatray
