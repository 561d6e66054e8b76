#include "render/tracer.hpp"

#include <limits>

#include "render/embree_rays.hpp"
#include "render/shading.hpp"

namespace quatray {

Tracer::Tracer(const Scene& scene, const InstancedScene& instances, const glm::dvec3& camera_up,
               int max_depth, const std::vector<Light>& lights)
    : instances_(instances),
      background_top_(scene.background.top),
      background_bottom_(scene.background.bottom),
      shader_(std::make_unique<const Shader>(scene, instances, camera_up, max_depth, lights)) {}

Tracer::~Tracer() = default;

glm::vec3 Tracer::gradient(double image_v) const {
  const auto t = static_cast<float>(glm::clamp(image_v, 0.0, 1.0));
  return glm::mix(background_top_, background_bottom_, t);
}

TraceResult Tracer::trace_camera(const Ray& ray, double image_v, RayCounts& counts) const {
  ++counts.camera;
  const RTCRayHit rh = intersect_one(instances_.scene(), ray);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {gradient(image_v), false};
  HitLanes hits;
  hits.add(0, ray, rh);
  glm::vec3 color[kLanes];
  shader_->shade(hits, counts, color);
  return {color[0], true};
}

void Tracer::trace_camera_packet(const Ray (&rays)[16], const bool (&valid)[16],
                                 const double (&image_v)[16], TraceResult (&results)[16],
                                 RayCounts& counts) const {
  trace_packet(rays, valid, image_v, results, counts);
}

void Tracer::trace_packet(const Ray (&rays)[16], const bool (&valid)[16],
                          const double (&image_v)[16], TraceResult (&results)[16],
                          RayCounts& counts) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // samples of neighbouring pixels
  alignas(64) RTCRayHit16 packet;
  alignas(64) int mask[16];
  for (int k = 0; k < 16; ++k) {
    mask[k] = valid[k] ? -1 : 0;
    set_lane(packet.ray, k, valid[k], rays[k].origin, rays[k].direction,
             std::numeric_limits<float>::infinity(), rays[k].time);
    packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(mask, instances_.scene(), &context, &packet);
  HitLanes hits;
  hits.packet_shadows = true;  // neighbouring points towards one light: coherent too
  for (int k = 0; k < 16; ++k) {
    if (!valid[k]) continue;
    ++counts.camera;
    if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
      results[k] = {gradient(image_v[k]), false};
      continue;
    }
    hits.add(k, rays[k], packet.ray.tfar[k], packet.hit.u[k], packet.hit.v[k],
             {packet.hit.Ng_x[k], packet.hit.Ng_y[k], packet.hit.Ng_z[k]}, packet.hit.geomID[k],
             packet.hit.primID[k], packet.hit.instID[0][k]);
  }
  if (hits.count == 0) return;
  glm::vec3 color[kLanes];
  shader_->shade(hits, counts, color);
  // Field by field: a whole-struct copy went through the stack and stalled on
  // store forwarding (seen in perf).
  for (int i = 0; i < hits.count; ++i) {
    TraceResult& r = results[hits.slot[i]];
    r.color = color[i], r.hit = true;
  }
}

}  // namespace quatray
