#pragma once
// Filling Embree's ray structures, shared by the tracer's camera rays and the shading's
// shadow and reflection rays (private to render/).

#include <embree3/rtcore.h>

#include <limits>

#include "render/camera.hpp"

namespace quatray {

/// Sets lane k of a packet: a ray from `origin` along `direction` up to `tfar` when
/// `active`, else parked (finite values, tnear > tfar: Embree's narrower code paths
/// split a 16-packet and may look at every lane, so none may hold garbage). With
/// selects rather than a branch, so that a loop over the lanes writes each field in
/// whole vectors (see wide_lanes.hpp).
template <typename Packet>
void set_lane(Packet& ray, int k, bool active, const glm::vec3& origin, const glm::vec3& direction,
              float tfar, float time) {
  ray.org_x[k] = active ? origin.x : 0.0f;
  ray.org_y[k] = active ? origin.y : 0.0f;
  ray.org_z[k] = active ? origin.z : 0.0f;
  ray.dir_x[k] = active ? direction.x : 0.0f;
  ray.dir_y[k] = active ? direction.y : 0.0f;
  ray.dir_z[k] = active ? direction.z : 1.0f;
  ray.tnear[k] = active ? 0.0f : 1.0f;
  ray.tfar[k] = active ? tfar : 0.0f;
  ray.time[k] = active ? time : 0.0f;
  ray.mask[k] = active ? ~0u : 0u;
  ray.id[k] = 0, ray.flags[k] = 0;
}

inline RTCRayHit embree_ray(const Ray& ray, float tfar) {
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

/// The nearest hit of a single ray (geomID RTC_INVALID_GEOMETRY_ID: none).
inline RTCRayHit intersect_one(RTCScene scene, const Ray& ray) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = embree_ray(ray, std::numeric_limits<float>::infinity());
  rtcIntersect1(scene, &context, &rh);
  return rh;
}

}  // namespace quatray
