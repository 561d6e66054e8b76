#include "render/shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/embree_rays.hpp"

namespace quatray {

namespace {

/// glm::normalize's factor, 1 / sqrt(v · v), computed the same way.
float inverse_length(const glm::vec3& v) {
  return 1.0f / std::sqrt(glm::dot(v, v));
}

bool is_even(double cells) {
  return static_cast<int64_t>(std::floor(cells)) % 2 == 0;
}

/// Where a secondary ray starts: off the surface along its geometric normal, by an
/// amount that grows with the coordinates' magnitude (float spacing).
glm::vec3 offset_origin(const glm::vec3& p, const glm::vec3& n) {
  const float largest = std::max(std::max(std::abs(p.x), std::abs(p.y)), std::abs(p.z));
  const float scale = 1e-4f * std::max(1.0f, largest);
  return p + scale * n;
}

}  // namespace

/// The hits' surfaces in world space, and what shading needs of their materials.
struct Shader::SurfaceLanes {
  Lanes3 point, geometric_normal, normal;  ///< normals unit, facing the ray
  Lanes3 frame[4];     ///< world_from_local's columns (linear part, then the origin)
  Lanes3 cofactor[3];  ///< of the linear part, by columns: its inverse is cofactorᵀ / det
  Lanes3 shadow_origin, albedo, emission;
  const ShadingMaterial* material[kLanes];
  const PrototypePart* part[kLanes];
  /// The material's numbers again, lane by lane, for the loops that vectorise.
  float diffuse[kLanes], specular[kLanes], shininess[kLanes], reflect[kLanes];
};

/// Where one light is seen from each hit, whether it lights the surface at all, and
/// whether its shadow ray was blocked.
struct Shader::LightLanes {
  Lanes3 to_light;
  float distance[kLanes], falloff[kLanes], lambert[kLanes];
  int lit[kLanes], blocked[kLanes];  ///< 0 or 1: ints keep lane loops in one width
};

Shader::Shader(const Scene& scene, const InstancedScene& instances, const glm::dvec3& camera_up,
               int max_depth, const std::vector<Light>& lights)
    : scene_(scene),
      instances_(instances),
      ambient_(scene.ambient),
      camera_up_(camera_up),
      max_depth_(max_depth) {
  for (const Light& l : lights)
    lights_.push_back({l.type == LightType::Directional, -glm::normalize(glm::vec3(l.direction)),
                       glm::vec3(l.position), glm::vec3(l.color) * static_cast<float>(l.intensity),
                       l.shadows});
  for (const Material& m : scene.materials)
    materials_.push_back({glm::vec3(m.color), glm::vec3(m.color2), glm::vec3(m.emission),
                          static_cast<float>(m.diffuse), static_cast<float>(m.specular),
                          static_cast<float>(m.shininess), static_cast<float>(m.reflect),
                          static_cast<float>(m.pattern_scale), m.pattern});
}

void Shader::gather_frames(const HitLanes& hits, SurfaceLanes& s, Lanes3& raw_shading) const {
  for (int i = 0; i < hits.count; ++i) {
    const InstanceInfo& inst = instances_.instance(hits.inst[i]);
    const Prototype& proto = instances_.prototype(inst.prototype);
    // A moving, blurred instance is where it was at the ray's time.
    const glm::mat4x3 frame =
        inst.stepped ? instances_.frame_at(hits.inst[i], hits.time[i]) : inst.world_from_local;
    for (int c = 0; c < 4; ++c) s.frame[c].set(i, frame[c]);
    const ShadingMaterial& m = materials_[inst.material];
    s.material[i] = &m;
    s.diffuse[i] = m.diffuse, s.specular[i] = m.specular, s.shininess[i] = m.shininess;
    s.reflect[i] = m.reflect;
    s.emission.set(i, m.emission);
    // A flat part's shading normal is its geometric one: resolving Ng twice gives
    // the geometric normal bit for bit, and the loop there has no branch.
    const glm::vec3 ng = hits.local_normal[i];
    s.part[i] = &proto.part(hits.geom[i]);
    raw_shading.set(i, proto.shading_normal(hits.geom[i], hits.prim[i], hits.u[i], hits.v[i], ng,
                                            hits.time[i]));
  }
}

void Shader::resolve(const HitLanes& hits, SurfaceLanes& s) const {
  Lanes3 raw_shading;
  gather_frames(hits, s, raw_shading);
  for (int i = 0; i < hits.count; ++i) {
    const glm::vec3 a = s.frame[0][i], b = s.frame[1][i], c = s.frame[2][i];
    // Normals go to world space by the inverse transpose, so non-uniform scales shade
    // right; the cofactor matrix is that up to a factor, which normalising removes.
    const glm::mat3 cofactor(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
    for (int k = 0; k < 3; ++k) s.cofactor[k].set(i, cofactor[k]);
    const glm::vec3 direction = hits.direction[i];
    s.point.set(i, hits.origin[i] + hits.t[i] * direction);
    // Orientation by multiplying with ±1 (exact) rather than branching: the loop then
    // runs several lanes an instruction.
    const glm::vec3 raw_geometric = cofactor * hits.local_normal[i];
    glm::vec3 geometric = raw_geometric * inverse_length(raw_geometric);
    geometric *= glm::dot(geometric, direction) > 0 ? -1.0f : 1.0f;
    s.geometric_normal.set(i, geometric);
    const glm::vec3 raw_normal = cofactor * raw_shading[i];
    glm::vec3 normal = raw_normal * inverse_length(raw_normal);
    normal *= glm::dot(normal, geometric) < 0 ? -1.0f : 1.0f;
    s.normal.set(i, normal);
    s.shadow_origin.set(i, offset_origin(s.point[i], geometric));
  }
}

void Shader::find_albedo(const HitLanes& hits, SurfaceLanes& s) const {
  for (int i = 0; i < hits.count; ++i) {
    const ShadingMaterial& m = *s.material[i];
    const PrototypePart& part = *s.part[i];
    glm::vec3 albedo = m.color;
    if (part.fixed_color) {
      albedo = glm::vec3(*part.fixed_color);
    } else if (m.pattern != Pattern::None) {
      // On a skin, where the hit was at rest: the pattern moves with the skin.
      const glm::vec3 local =
          part.rest_positions.empty()
              ? local_point(hits, s, i)
              : instances_.prototype(instances_.instance(hits.inst[i]).prototype)
                    .rest_point(hits.geom[i], hits.prim[i], hits.u[i], hits.v[i]);
      const glm::dvec3 p = glm::dvec3(local) * static_cast<double>(m.pattern_scale);
      const bool even = m.pattern == Pattern::Checker
                            ? is_even(std::floor(p.x) + std::floor(p.y) + std::floor(p.z))
                            : is_even(p.x);
      albedo = even ? m.color : m.color2;
    }
    s.albedo.set(i, albedo);
  }
}

/// The hit point in the shape's object space, read a hair below the visible surface so
/// that a face lying exactly on a pattern cell boundary (a plane at y = 0) shows one
/// cell instead of float noise. Only patterns need it.
glm::vec3 Shader::local_point(const HitLanes& hits, const SurfaceLanes& s, int i) {
  const glm::mat3 cofactor(s.cofactor[0][i], s.cofactor[1][i], s.cofactor[2][i]);
  const glm::mat3 inverse =
      glm::transpose(cofactor) * (1.0f / glm::dot(s.frame[0][i], cofactor[0]));
  const glm::vec3 local = inverse * (s.point[i] - s.frame[3][i]);
  const glm::vec3 local_direction = inverse * hits.direction[i];
  glm::vec3 inward = glm::normalize(hits.local_normal[i]);
  if (glm::dot(inward, local_direction) < 0) inward = -inward;
  return local + 1e-4f * inward;
}

void Shader::sample_light(const ShadingLight& light, const SurfaceLanes& s, int count,
                          LightLanes& ls) {
  if (light.directional) {
    for (int i = 0; i < count; ++i) {
      ls.to_light.set(i, light.to_light);
      ls.distance[i] = std::numeric_limits<float>::infinity(), ls.falloff[i] = 1.0f;
    }
  } else {
    for (int i = 0; i < count; ++i) {
      const glm::vec3 d = light.position - s.point[i];
      const float distance = glm::length(d);
      const float inverse = 1.0f / distance;  // one division for both
      ls.to_light.set(i, d * inverse);
      ls.distance[i] = distance, ls.falloff[i] = inverse * inverse;
    }
  }
  for (int i = 0; i < count; ++i) {
    const glm::vec3 to_light = ls.to_light[i];
    const float lambert = glm::dot(s.normal[i], to_light);
    ls.lambert[i] = lambert;
    ls.lit[i] = (lambert > 0.0f) & (glm::dot(s.geometric_normal[i], to_light) > 0.0f);
    ls.blocked[i] = 0;  // until find_blocked says otherwise
  }
}

void Shader::find_blocked(const HitLanes& hits, const SurfaceLanes& s, LightLanes& ls,
                          RayCounts& counts) const {
  for (int i = 0; i < hits.count; ++i) counts.shadow += ls.lit[i];
  if (!hits.packet_shadows) {
    for (int i = 0; i < hits.count; ++i) {
      if (!ls.lit[i]) continue;
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      RTCRay ray =
          embree_ray({s.shadow_origin[i], ls.to_light[i], hits.time[i]}, ls.distance[i]).ray;
      rtcOccluded1(instances_.scene(), &context, &ray);
      ls.blocked[i] = ray.tfar < 0.0f;  // Embree marks an occluded ray with tfar = -inf
    }
    return;
  }
  alignas(64) RTCRay16 shadow;
  alignas(64) int mask[kLanes];
  int any = 0;
  for (int k = 0; k < hits.count; ++k) {
    any |= ls.lit[k];
    mask[k] = ls.lit[k] ? -1 : 0;
    set_lane(shadow, k, ls.lit[k], s.shadow_origin[k], ls.to_light[k], ls.distance[k],
             hits.time[k]);
  }
  for (int k = hits.count; k < kLanes; ++k) mask[k] = 0, set_lane(shadow, k, false, {}, {}, 0, 0);
  if (!any) return;
  // Not RTC_INTERSECT_CONTEXT_FLAG_COHERENT, though these rays are: with it, Embree
  // 3.13.5's AVX-512 code never returns from the first shadow packet (nor with quad
  // prototypes, flag or not); AVX2 and SSE4.2 finish. Seen on a torus over a floor.
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded16(mask, instances_.scene(), &context, &shadow);
  for (int k = 0; k < hits.count; ++k)
    if (mask[k]) ls.blocked[k] = shadow.tfar[k] < 0.0f;
}

void Shader::add_light(const ShadingLight& light, const HitLanes& hits, const SurfaceLanes& s,
                       const LightLanes& ls, Lanes3& color) {
  int open[kLanes];  // lit and not in shadow
  Lanes3 radiance;
  for (int i = 0; i < hits.count; ++i) {
    open[i] = ls.lit[i] & !ls.blocked[i];
    radiance.set(i, light.radiance * ls.falloff[i]);
    const glm::vec3 c = color[i] + s.diffuse[i] * ls.lambert[i] * s.albedo[i] * radiance[i];
    color.set(i, open[i] ? c : color[i]);
  }
  // Blinn-Phong highlights: the cosines in one loop, std::pow alone in the next. The
  // compiler calls std::pow for every lane and selects after (it has no side effects),
  // so lanes without highlights are skipped here, where most materials have none.
  int shiny = 0;
  for (int i = 0; i < hits.count; ++i) shiny |= open[i] & (s.specular[i] > 0);
  if (!shiny) return;
  float highlight[kLanes];
  for (int i = 0; i < hits.count; ++i) {
    const glm::vec3 half = glm::normalize(ls.to_light[i] - hits.direction[i]);
    highlight[i] = std::max(0.0f, glm::dot(s.normal[i], half));
  }
  for (int i = 0; i < hits.count; ++i)
    if (open[i] && s.specular[i] > 0) highlight[i] = std::pow(highlight[i], s.shininess[i]);
  for (int i = 0; i < hits.count; ++i) {
    const glm::vec3 c = color[i] + s.specular[i] * highlight[i] * radiance[i];
    color.set(i, open[i] && s.specular[i] > 0 ? c : color[i]);
  }
}

void Shader::add_reflections(const HitLanes& hits, const SurfaceLanes& s, int depth,
                             RayCounts& counts, Lanes3& color) const {
  HitLanes mirrored_hits;
  glm::vec3 reflected[kLanes];
  for (int i = 0; i < hits.count; ++i) {
    if (s.reflect[i] <= 0) continue;
    const glm::vec3 mirrored = glm::normalize(glm::reflect(hits.direction[i], s.normal[i]));
    reflected[i] = background_along(mirrored);
    if (depth >= max_depth_) continue;
    ++counts.reflection;
    const Ray ray{s.shadow_origin[i], mirrored, hits.time[i]};
    const RTCRayHit rh = intersect_one(instances_.scene(), ray);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) mirrored_hits.add(i, ray, rh);
  }
  if (mirrored_hits.count > 0) {
    glm::vec3 shaded[kLanes];
    shade_lanes(mirrored_hits, depth + 1, counts, shaded);
    for (int j = 0; j < mirrored_hits.count; ++j) reflected[mirrored_hits.slot[j]] = shaded[j];
  }
  for (int i = 0; i < hits.count; ++i) {
    if (s.reflect[i] > 0) color.set(i, glm::mix(color[i], reflected[i], s.reflect[i]));
  }
}

void Shader::shade(const HitLanes& hits, RayCounts& counts, glm::vec3 (&colors)[kLanes]) const {
  shade_lanes(hits, 0, counts, colors);
}

void Shader::shade_lanes(const HitLanes& hits, int depth, RayCounts& counts,
                         glm::vec3 (&colors)[kLanes]) const {
  SurfaceLanes s;
  resolve(hits, s);
  find_albedo(hits, s);
  Lanes3 lit;
  for (int i = 0; i < hits.count; ++i) lit.set(i, glm::vec3(0.0f));
  for (const ShadingLight& light : lights_) {
    LightLanes ls;
    sample_light(light, s, hits.count, ls);
    if (light.shadows) find_blocked(hits, s, ls, counts);
    add_light(light, hits, s, ls, lit);
  }
  Lanes3 color;
  for (int i = 0; i < hits.count; ++i) color.set(i, ambient_ * s.albedo[i] + lit[i]);
  add_reflections(hits, s, depth, counts, color);
  for (int i = 0; i < hits.count; ++i) colors[i] = color[i] + s.emission[i];
}

glm::vec3 Shader::background_along(const glm::vec3& direction) const {
  const float t = 0.5f * (1.0f + glm::clamp(glm::dot(direction, camera_up_), -1.0f, 1.0f));
  return glm::mix(glm::vec3(scene_.background.bottom), glm::vec3(scene_.background.top), t);
}

}  // namespace quatray
