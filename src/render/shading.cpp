#include "render/shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quatray {

struct Tracer::Hit {
  float distance;
  glm::vec3 point;             ///< world
  glm::vec3 normal;            ///< world shading normal, unit, facing the ray
  glm::vec3 geometric_normal;  ///< world, unit, facing the ray
  glm::vec3 local_normal;      ///< object space geometric normal, unnormalised
  glm::mat4x3 world_from_local;
  glm::mat3 cofactor;  ///< of world_from_local's linear part: its inverse is cofactorᵀ / det
  const InstanceInfo* instance;
  const PrototypePart* part;
  const Ray* ray;

  /// The hit point in the shape's object space, read a hair below the visible
  /// surface so that a face lying exactly on a pattern cell boundary (a plane at
  /// y = 0) shows one cell instead of float noise. Only patterns need it.
  glm::vec3 local_point() const {
    const glm::mat3 inverse =
        glm::transpose(cofactor) * (1.0f / glm::dot(world_from_local[0], cofactor[0]));
    const glm::vec3 local = inverse * (point - world_from_local[3]);
    const glm::vec3 local_direction = inverse * ray->direction;
    glm::vec3 inward = glm::normalize(local_normal);
    if (glm::dot(inward, local_direction) < 0) inward = -inward;
    return local + 1e-4f * inward;
  }
};

Tracer::Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& camera_up,
               int max_depth)
    : scene_(scene),
      instances_(instances),
      ambient_(scene.ambient),
      camera_up_(camera_up),
      max_depth_(max_depth) {
  for (const Light& l : scene.lights)
    lights_.push_back({l.type == LightType::Directional, -glm::normalize(glm::vec3(l.direction)),
                       glm::vec3(l.position), glm::vec3(l.color) * static_cast<float>(l.intensity),
                       l.shadows});
  for (const Material& m : scene.materials)
    materials_.push_back({glm::vec3(m.color), glm::vec3(m.color2), glm::vec3(m.emission),
                          static_cast<float>(m.diffuse), static_cast<float>(m.specular),
                          static_cast<float>(m.shininess), static_cast<float>(m.reflect),
                          static_cast<float>(m.pattern_scale), m.pattern});
}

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

/// An inactive packet lane: finite values and tnear > tfar. Embree's narrower code
/// paths split a 16-packet and may look at every lane, so none may hold garbage.
template <typename Packet>
void park_lane(Packet& ray, int k) {
  ray.org_x[k] = ray.org_y[k] = ray.org_z[k] = 0.0f;
  ray.dir_x[k] = ray.dir_y[k] = 0.0f, ray.dir_z[k] = 1.0f;
  ray.tnear[k] = 1.0f, ray.tfar[k] = 0.0f, ray.time[k] = 0.0f;
  ray.mask[k] = 0, ray.id[k] = 0, ray.flags[k] = 0;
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
  resolve(ray,
          {rh.ray.tfar,
           rh.hit.u,
           rh.hit.v,
           {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z},
           rh.hit.geomID,
           rh.hit.primID,
           rh.hit.instID[0]},
          hit);
  return true;
}

void Tracer::resolve_frame(const Ray& ray, const EmbreeHit& h, Hit& hit, RawNormals& raw) const {
  const InstanceInfo& inst = instances_.instance(h.inst);
  const Prototype& proto = instances_.prototype(inst.prototype);
  // A moving, blurred instance is where it was at the ray's time.
  glm::mat4x3 stepped_frame;
  if (inst.stepped)
    stepped_frame = glm::mat4x3(instances_.frame_at(h.inst, ray.time).world_from_local);
  // Read from the source, not from the copy in `hit`: reading a just-written copy back
  // in other widths stalls store forwarding (a sixth of this function's time).
  const glm::mat4x3& world_from_local = inst.stepped ? stepped_frame : inst.world_from_local;
  hit.world_from_local = world_from_local;
  hit.distance = h.t;
  hit.point = ray.origin + h.t * ray.direction;
  hit.instance = &inst;
  hit.part = &proto.part(h.geom);
  hit.local_normal = h.ng;
  hit.ray = &ray;
  // Normals go to world space by the inverse transpose, so non-uniform scales shade
  // right; the cofactor matrix is that up to a factor, which normalising removes.
  const glm::vec3 &a = world_from_local[0], &b = world_from_local[1], &c = world_from_local[2];
  const glm::mat3 cofactor(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
  hit.cofactor = cofactor;
  raw.geometric = cofactor * h.ng;
  raw.smooth = !hit.part->normals.empty();
  raw.shading = raw.smooth ? cofactor * proto.shading_normal(h.geom, h.prim, h.u, h.v, h.ng)
                           : glm::vec3(1.0f);
}

void Tracer::orient_normals(Hit& hit, const RawNormals& raw, float inverse_geometric,
                            float inverse_shading) {
  hit.geometric_normal = raw.geometric * inverse_geometric;
  if (glm::dot(hit.geometric_normal, hit.ray->direction) > 0)
    hit.geometric_normal = -hit.geometric_normal;
  if (!raw.smooth) {  // flat: the shading normal is the geometric one
    hit.normal = hit.geometric_normal;
    return;
  }
  hit.normal = raw.shading * inverse_shading;
  if (glm::dot(hit.normal, hit.geometric_normal) < 0) hit.normal = -hit.normal;
}

namespace {
/// glm::normalize's factor, 1 / sqrt(v · v), computed the same way.
float inverse_length(const glm::vec3& v) {
  return 1.0f / std::sqrt(glm::dot(v, v));
}
}  // namespace

void Tracer::resolve(const Ray& ray, const EmbreeHit& h, Hit& hit) const {
  RawNormals raw;
  resolve_frame(ray, h, hit, raw);
  orient_normals(hit, raw, inverse_length(raw.geometric), inverse_length(raw.shading));
}

void Tracer::trace_camera_packet(const Ray (&rays)[16], const bool (&valid)[16],
                                 const double (&image_v)[16], TraceResult (&results)[16],
                                 RayCounts& counts) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels, one sample each
  alignas(64) RTCRayHit16 packet;
  alignas(64) int mask[16];
  for (int k = 0; k < 16; ++k) {
    mask[k] = valid[k] ? -1 : 0;
    packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    if (!valid[k]) {
      park_lane(packet.ray, k);
      continue;
    }
    const Ray& r = rays[k];
    packet.ray.org_x[k] = r.origin.x, packet.ray.org_y[k] = r.origin.y,
    packet.ray.org_z[k] = r.origin.z;
    packet.ray.dir_x[k] = r.direction.x, packet.ray.dir_y[k] = r.direction.y,
    packet.ray.dir_z[k] = r.direction.z;
    packet.ray.tnear[k] = 0.0f;
    packet.ray.tfar[k] = std::numeric_limits<float>::infinity();
    packet.ray.time[k] = r.time;
    packet.ray.mask[k] = ~0u;
    packet.ray.id[k] = 0;
    packet.ray.flags[k] = 0;
  }
  rtcIntersect16(mask, instances_.scene(), &context, &packet);
  Hit hits[16];
  bool hit_valid[16];
  RawNormals raw[16];
  for (int k = 0; k < 16; ++k) {
    hit_valid[k] = valid[k] && packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    if (valid[k]) ++counts.camera;
    if (valid[k] && !hit_valid[k]) results[k] = {gradient(image_v[k]), false};
    if (!hit_valid[k]) {
      raw[k] = {glm::vec3(1.0f), glm::vec3(1.0f), false};  // finite, for the loop below
      continue;
    }
    resolve_frame(rays[k],
                  {packet.ray.tfar[k],
                   packet.hit.u[k],
                   packet.hit.v[k],
                   {packet.hit.Ng_x[k], packet.hit.Ng_y[k], packet.hit.Ng_z[k]},
                   packet.hit.geomID[k],
                   packet.hit.primID[k],
                   packet.hit.instID[0][k]},
                  hits[k], raw[k]);
  }
  float inverse_geometric[16], inverse_shading[16];
  for (int k = 0; k < 16; ++k) {
    inverse_geometric[k] = inverse_length(raw[k].geometric);
    inverse_shading[k] = inverse_length(raw[k].shading);
  }
  for (int k = 0; k < 16; ++k)
    if (hit_valid[k]) orient_normals(hits[k], raw[k], inverse_geometric[k], inverse_shading[k]);
  if (lights_.size() > kMaxPacketLights) {
    for (int k = 0; k < 16; ++k)
      if (hit_valid[k]) results[k] = {shade(rays[k], hits[k], 0, counts, Presampled{}), true};
    return;
  }
  // The hits' shadow rays towards each light go as packets too: neighbouring points
  // towards one light are about as coherent as the camera rays were. Each hit's light
  // samples are made once here and handed to shading.
  LightSample samples[16][kMaxPacketLights];
  bool blocked[16][kMaxPacketLights] = {};
  glm::vec3 origins[16];
  for (int k = 0; k < 16; ++k) {
    if (!hit_valid[k]) continue;
    origins[k] = offset_origin(hits[k].point, hits[k].geometric_normal, true);
    for (std::size_t l = 0; l < lights_.size(); ++l)
      sample_light(lights_[l], hits[k], samples[k][l]);
  }
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    if (!lights_[l].shadows) continue;
    alignas(64) RTCRay16 shadow;
    alignas(64) int shadow_mask[16];
    bool any = false;
    for (int k = 0; k < 16; ++k) {
      shadow_mask[k] = 0;
      park_lane(shadow, k);
      if (!hit_valid[k] || !samples[k][l].lit) continue;
      const LightSample& ls = samples[k][l];
      const glm::vec3& o = origins[k];
      shadow_mask[k] = -1;
      any = true;
      shadow.org_x[k] = o.x, shadow.org_y[k] = o.y, shadow.org_z[k] = o.z;
      shadow.dir_x[k] = ls.to_light.x, shadow.dir_y[k] = ls.to_light.y,
      shadow.dir_z[k] = ls.to_light.z;
      shadow.tnear[k] = 0.0f, shadow.tfar[k] = ls.distance, shadow.time[k] = rays[k].time;
      shadow.mask[k] = ~0u, shadow.id[k] = 0, shadow.flags[k] = 0;
    }
    if (!any) continue;
    // Not RTC_INTERSECT_CONTEXT_FLAG_COHERENT, though these rays are: with it, Embree
    // 3.13.5's AVX-512 code never returns from the first shadow packet (nor with quad
    // prototypes, flag or not); AVX2 and SSE4.2 finish. Seen on a torus over a floor.
    RTCIntersectContext shadow_context;
    rtcInitIntersectContext(&shadow_context);
    rtcOccluded16(shadow_mask, instances_.scene(), &shadow_context, &shadow);
    for (int k = 0; k < 16; ++k)
      if (shadow_mask[k]) blocked[k][l] = shadow.tfar[k] < 0.0f;  // -inf marks occluded
  }
  for (int k = 0; k < 16; ++k)
    if (hit_valid[k])
      results[k].color =
          shade(rays[k], hits[k], 0, counts, Presampled{samples[k], blocked[k], &origins[k]}),
      results[k].hit = true;
}

bool Tracer::occluded(const Ray& shadow_ray, float distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = embree_ray(shadow_ray, distance).ray;
  rtcOccluded1(instances_.scene(), &context, &ray);
  return ray.tfar < 0.0f;  // Embree marks an occluded ray with tfar = -inf
}

glm::vec3 Tracer::surface_color(const ShadingMaterial& m, const Hit& hit) const {
  if (hit.part->fixed_color) return glm::vec3(*hit.part->fixed_color);
  if (m.pattern == Pattern::None) return m.color;
  const glm::dvec3 p = glm::dvec3(hit.local_point()) * static_cast<double>(m.pattern_scale);
  if (m.pattern == Pattern::Checker)
    return is_even(std::floor(p.x) + std::floor(p.y) + std::floor(p.z)) ? m.color : m.color2;
  return is_even(p.x) ? m.color : m.color2;
}

glm::vec3 Tracer::background_along(const glm::vec3& direction) const {
  const float t = 0.5f * (1.0f + glm::clamp(glm::dot(direction, camera_up_), -1.0f, 1.0f));
  return glm::mix(glm::vec3(scene_.background.bottom), glm::vec3(scene_.background.top), t);
}

void Tracer::sample_light(const ShadingLight& light, const Hit& hit, LightSample& ls) const {
  ls.to_light = light.to_light;
  ls.distance = std::numeric_limits<float>::infinity();
  ls.falloff = 1.0f;
  if (!light.directional) {
    const glm::vec3 d = light.position - hit.point;
    ls.distance = glm::length(d);
    const float inverse = 1.0f / ls.distance;  // one division for both
    ls.to_light = d * inverse;
    ls.falloff = inverse * inverse;
  }
  ls.lambert = glm::dot(hit.normal, ls.to_light);
  ls.lit = ls.lambert > 0.0f && glm::dot(hit.geometric_normal, ls.to_light) > 0.0f;
}

glm::vec3 Tracer::shade_lights(const Ray& ray, const Hit& hit, const ShadingMaterial& m,
                               const glm::vec3& albedo, const glm::vec3& shadow_origin,
                               RayCounts& counts, const Presampled& given) const {
  glm::vec3 color(0.0f);
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const ShadingLight& light = lights_[l];
    LightSample own;
    if (!given.lights) sample_light(light, hit, own);
    const LightSample& ls = given.lights ? given.lights[l] : own;
    if (!ls.lit) continue;
    if (light.shadows) {
      ++counts.shadow;
      const bool in_shadow = given.blocked
                                 ? given.blocked[l]
                                 : occluded({shadow_origin, ls.to_light, ray.time}, ls.distance);
      if (in_shadow) continue;
    }
    const glm::vec3 to_light = ls.to_light;
    const float lambert = ls.lambert;
    const glm::vec3 radiance = light.radiance * ls.falloff;
    color += m.diffuse * lambert * albedo * radiance;
    if (m.specular > 0) {
      const glm::vec3 half = glm::normalize(to_light - ray.direction);
      const float nh = std::max(0.0f, glm::dot(hit.normal, half));
      color += m.specular * std::pow(nh, m.shininess) * radiance;
    }
  }
  return color;
}

glm::vec3 Tracer::shade(const Ray& ray, const Hit& hit, int depth, RayCounts& counts,
                        const Presampled& given) const {
  const ShadingMaterial& m = materials_[hit.instance->material];
  const glm::vec3 albedo = surface_color(m, hit);
  const glm::vec3 shadow_origin = given.shadow_origin
                                      ? *given.shadow_origin
                                      : offset_origin(hit.point, hit.geometric_normal, true);
  glm::vec3 color =
      ambient_ * albedo + shade_lights(ray, hit, m, albedo, shadow_origin, counts, given);
  if (m.reflect > 0) {
    const glm::vec3 mirrored = glm::normalize(glm::reflect(ray.direction, hit.normal));
    glm::vec3 reflected;
    if (depth < max_depth_) {
      ++counts.reflection;
      reflected = trace({shadow_origin, mirrored, ray.time}, depth + 1, counts).color;
    } else {
      reflected = background_along(mirrored);
    }
    color = glm::mix(color, reflected, m.reflect);
  }
  return color + m.emission;
}

TraceResult Tracer::trace(const Ray& ray, int depth, RayCounts& counts) const {
  Hit hit;
  if (!intersect(ray, hit)) return {background_along(ray.direction), false};
  return {shade(ray, hit, depth, counts, Presampled{}), true};
}

glm::vec3 Tracer::gradient(double image_v) const {
  const auto t = static_cast<float>(glm::clamp(image_v, 0.0, 1.0));
  return glm::mix(glm::vec3(scene_.background.top), glm::vec3(scene_.background.bottom), t);
}

TraceResult Tracer::trace_camera(const Ray& ray, double image_v, RayCounts& counts) const {
  ++counts.camera;
  Hit hit;
  if (!intersect(ray, hit)) return {gradient(image_v), false};
  return {shade(ray, hit, 0, counts, Presampled{}), true};
}

}  // namespace quatray
