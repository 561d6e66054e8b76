#include "render/pick.hpp"

#include "render/camera.hpp"
#include "render/embree_rays.hpp"

namespace quatray {

std::optional<Pick> pick(const InstancedScene& instances, const Camera& camera, int width,
                         int height, double x, double y) {
  const Ray ray = CameraModel(camera, width, height).ray(x, y);
  const RTCRayHit rh = intersect_one(instances.scene(), ray);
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
