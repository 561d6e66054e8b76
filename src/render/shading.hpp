#pragma once
// Whitted-style shading: Blinn-Phong with directional and point lights, hard
// shadows, constant ambient and mirror reflection, patterns in object space.
// Private to render/: the tracer (render/tracer.hpp) hands it the hits of its rays.

#include <embree3/rtcore.h>

#include <vector>

#include "accel/instances.hpp"
#include "render/camera.hpp"
#include "render/tracer.hpp"
#include "render/wide_lanes.hpp"

namespace quatray {

/// Shading works on up to this many hits at once, one array per quantity (loops over
/// lanes then do 4 to 16 hits an instruction); a single ray is a batch of one.
constexpr int kLanes = 16;

struct Lanes3 {
  float x[kLanes], y[kLanes], z[kLanes];
  glm::vec3 operator[](int i) const { return {x[i], y[i], z[i]}; }
  void set(int i, const glm::vec3& v) { x[i] = v.x, y[i] = v.y, z[i] = v.z; }
};

/// Rays that met geometry, and what Embree said of each, gathered in the first
/// `count` lanes; `slot` says which result a lane is for.
struct HitLanes {
  int count = 0;
  int slot[kLanes];
  Lanes3 origin, direction, local_normal;  ///< local_normal: Embree's Ng, object space
  float time[kLanes], t[kLanes], u[kLanes], v[kLanes];
  unsigned geom[kLanes], prim[kLanes], inst[kLanes];
  /// Shadow rays as one packet per light (neighbouring camera rays' hits) or one by one.
  bool packet_shadows = false;

  void add(int result_slot, const Ray& ray, float distance, float hit_u, float hit_v,
           const glm::vec3& ng, unsigned geom_id, unsigned prim_id, unsigned inst_id) {
    const int i = count++;
    slot[i] = result_slot;
    origin.set(i, ray.origin), direction.set(i, ray.direction), local_normal.set(i, ng);
    time[i] = ray.time, t[i] = distance, u[i] = hit_u, v[i] = hit_v;
    geom[i] = geom_id, prim[i] = prim_id, inst[i] = inst_id;
  }
  void add(int result_slot, const Ray& ray, const RTCRayHit& rh) {
    add(result_slot, ray, rh.ray.tfar, rh.hit.u, rh.hit.v, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z},
        rh.hit.geomID, rh.hit.primID, rh.hit.instID[0]);
  }
};

class Shader {
 public:
  /// `camera_up` (unit) orients the background that reflected rays leaving the scene see.
  Shader(const Scene& scene, const InstancedScene& instances, const glm::dvec3& camera_up,
         int max_depth, const std::vector<Light>& lights);

  /// Colours of the hits (emission, ambient, lights with shadows, reflections) of camera
  /// rays.
  void shade(const HitLanes& hits, RayCounts& counts, glm::vec3 (&colors)[kLanes]) const;

 private:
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
  struct SurfaceLanes;
  struct LightLanes;

  /// shade's work, in wide and baseline copies (see wide_lanes.hpp; a function called
  /// from other files cannot have them); `depth`: reflections followed to reach the hits.
  QUATRAY_WIDE_LANES void shade_lanes(const HitLanes& hits, int depth, RayCounts& counts,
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
