#include "render/pick.hpp"

#include <limits>

#include "render/camera.hpp"

namespace quatray {

std::optional<Pick> pick(const InstancedScene& instances, const Camera& camera, int width,
                         int height, double x, double y) {
  const Ray ray = CameraModel(camera, width, height).ray(x, y);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.time = 0.0f;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(instances.scene(), &context, &rh);
  // A hit through the top level always names its instance; a geometry hit without one
  // cannot happen (the top level holds only instances), but is not a node either.
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID)
    return std::nullopt;
  const InstanceInfo& info = instances.instance(rh.hit.instID[0]);
  Pick hit;
  hit.node = info.node;
  hit.copy = info.copy;
  hit.distance = rh.ray.tfar;
  hit.point = glm::dvec3(ray.origin) + hit.distance * glm::dvec3(ray.direction);
  return hit;
}

}  // namespace quatray
