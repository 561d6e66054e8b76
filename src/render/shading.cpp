#include "render/shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quatray {

struct Tracer::Hit {
  float distance;
  glm::vec3 point;             ///< world
  glm::vec3 local_point;       ///< object space of the shape (for patterns)
  glm::vec3 normal;            ///< world shading normal, unit, facing the ray
  glm::vec3 geometric_normal;  ///< world, unit, facing the ray
  const InstanceInfo* instance;
  const PrototypePart* part;
};

Tracer::Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& camera_up,
               int max_depth)
    : scene_(scene), instances_(instances), camera_up_(camera_up), max_depth_(max_depth) {}

namespace {

RTCRayHit embree_ray(const Ray& ray, float tfar) {
  RTCRayHit rh{};
  rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = tfar;
  rh.ray.time = ray.time;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

/// Where a secondary ray starts: off the surface along its geometric normal, by an
/// amount that grows with the coordinates' magnitude (float spacing).
glm::vec3 offset_origin(const glm::vec3& p, const glm::vec3& n, bool outward) {
  const float scale =
      1e-4f * std::max(1.0f, std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
  return p + (outward ? scale : -scale) * n;
}

bool is_even(double cells) {
  return static_cast<int64_t>(std::floor(cells)) % 2 == 0;
}

}  // namespace

bool Tracer::intersect(const Ray& ray, Hit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = embree_ray(ray, std::numeric_limits<float>::infinity());
  rtcIntersect1(instances_.scene(), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  const InstanceInfo& inst = instances_.instance(rh.hit.instID[0]);
  const Prototype& proto = instances_.prototype(inst.prototype);
  // A moving, blurred instance is where it was at the ray's time.
  const InstanceFrame frame = inst.stepped ? instances_.frame_at(rh.hit.instID[0], ray.time)
                                           : frame_of(inst.world_from_local);
  const glm::vec3 ng_local(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  const glm::vec3 n_local =
      proto.shading_normal(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, ng_local);
  hit.distance = rh.ray.tfar;
  hit.point = ray.origin + rh.ray.tfar * ray.direction;
  hit.instance = &inst;
  hit.part = &proto.part(rh.hit.geomID);
  // Normals go to world space by the inverse transpose, so non-uniform scales shade right.
  hit.geometric_normal = glm::normalize(frame.normal_to_world * ng_local);
  hit.normal = glm::normalize(frame.normal_to_world * n_local);
  if (glm::dot(hit.geometric_normal, ray.direction) > 0)
    hit.geometric_normal = -hit.geometric_normal;
  if (glm::dot(hit.normal, hit.geometric_normal) < 0) hit.normal = -hit.normal;
  // Patterns are read just below the visible surface, so a face lying exactly on a
  // cell boundary (a plane at y = 0) picks one cell instead of float noise.
  const glm::vec3 local = glm::vec3(frame.local_from_world * glm::vec4(hit.point, 1.0f));
  const glm::vec3 local_direction =
      glm::vec3(frame.local_from_world * glm::vec4(ray.direction, 0.0f));
  glm::vec3 inward = glm::normalize(ng_local);
  if (glm::dot(inward, local_direction) < 0) inward = -inward;
  hit.local_point = local + 1e-4f * inward;
  return true;
}

bool Tracer::occluded(const Ray& shadow_ray, float distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = embree_ray(shadow_ray, distance).ray;
  rtcOccluded1(instances_.scene(), &context, &ray);
  return ray.tfar < 0.0f;  // Embree marks an occluded ray with tfar = -inf
}

glm::vec3 Tracer::surface_color(const Material& m, const Hit& hit) const {
  if (hit.part->fixed_color) return glm::vec3(*hit.part->fixed_color);
  const glm::dvec3 p = glm::dvec3(hit.local_point) * m.pattern_scale;
  switch (m.pattern) {
    case Pattern::Checker:
      return glm::vec3(is_even(std::floor(p.x) + std::floor(p.y) + std::floor(p.z)) ? m.color
                                                                                    : m.color2);
    case Pattern::Stripes:
      return glm::vec3(is_even(p.x) ? m.color : m.color2);
    case Pattern::None:
      break;
  }
  return glm::vec3(m.color);
}

glm::vec3 Tracer::background_along(const glm::vec3& direction) const {
  const float t = 0.5f * (1.0f + glm::clamp(glm::dot(direction, camera_up_), -1.0f, 1.0f));
  return glm::mix(glm::vec3(scene_.background.bottom), glm::vec3(scene_.background.top), t);
}

glm::vec3 Tracer::shade(const Ray& ray, const Hit& hit, int depth, RayCounts& counts) const {
  const Material& m = scene_.materials[hit.instance->material];
  const glm::vec3 albedo = surface_color(m, hit);
  const glm::vec3 n = hit.normal;
  const glm::vec3 to_eye = -ray.direction;
  const glm::vec3 shadow_origin = offset_origin(hit.point, hit.geometric_normal, true);
  glm::vec3 color = glm::vec3(scene_.ambient) * albedo;
  for (const Light& light : scene_.lights) {
    glm::vec3 to_light;
    float distance = std::numeric_limits<float>::infinity();
    float falloff = 1.0f;
    if (light.type == LightType::Directional) {
      to_light = -glm::normalize(glm::vec3(light.direction));
    } else {
      const glm::vec3 d = glm::vec3(light.position) - hit.point;
      distance = glm::length(d);
      to_light = d / distance;
      falloff = 1.0f / (distance * distance);
    }
    const float lambert = glm::dot(n, to_light);
    if (lambert <= 0.0f || glm::dot(hit.geometric_normal, to_light) <= 0.0f) continue;
    if (light.shadows) {
      ++counts.shadow;
      if (occluded({shadow_origin, to_light, ray.time}, distance)) continue;
    }
    const glm::vec3 radiance =
        glm::vec3(light.color) * static_cast<float>(light.intensity) * falloff;
    color += static_cast<float>(m.diffuse) * lambert * albedo * radiance;
    if (m.specular > 0) {
      const glm::vec3 half = glm::normalize(to_light + to_eye);
      const float nh = std::max(0.0f, glm::dot(n, half));
      color +=
          static_cast<float>(m.specular) * std::pow(nh, static_cast<float>(m.shininess)) * radiance;
    }
  }
  if (m.reflect > 0) {
    const glm::vec3 mirrored = glm::normalize(glm::reflect(ray.direction, n));
    glm::vec3 reflected;
    if (depth < max_depth_) {
      ++counts.reflection;
      reflected = trace({shadow_origin, mirrored, ray.time}, depth + 1, counts).color;
    } else {
      reflected = background_along(mirrored);
    }
    color = glm::mix(color, reflected, static_cast<float>(m.reflect));
  }
  return color + glm::vec3(m.emission);
}

TraceResult Tracer::trace(const Ray& ray, int depth, RayCounts& counts) const {
  Hit hit;
  if (!intersect(ray, hit)) return {background_along(ray.direction), false};
  return {shade(ray, hit, depth, counts), true};
}

TraceResult Tracer::trace_camera(const Ray& ray, double image_v, RayCounts& counts) const {
  ++counts.camera;
  Hit hit;
  if (!intersect(ray, hit)) {
    const auto t = static_cast<float>(glm::clamp(image_v, 0.0, 1.0));
    return {glm::mix(glm::vec3(scene_.background.top), glm::vec3(scene_.background.bottom), t),
            false};
  }
  return {shade(ray, hit, 0, counts), true};
}

}  // namespace quatray
