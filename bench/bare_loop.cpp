#include "bare_loop.hpp"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <limits>

#include "render/sampler.hpp"

namespace quatray::bench {

namespace {

using Clock = std::chrono::steady_clock;

struct Counts {
  std::atomic<long long> camera{0}, shadow{0};
};

/// Per-block tallies, merged once per block (an atomic per ray would be the bottleneck).
struct Tally {
  long long camera = 0, shadow = 0;
  void merge_into(Counts& c) const { c.camera += camera, c.shadow += shadow; }
};

/// The unit direction towards a light from p, and how far a shadow ray may go.
std::pair<glm::vec3, float> towards(const Light& light, const glm::vec3& p) {
  if (light.type == LightType::Directional)
    return {-glm::normalize(glm::vec3(light.direction)), std::numeric_limits<float>::infinity()};
  const glm::vec3 d = glm::vec3(light.position) - p;
  const float length = glm::length(d);
  return {d / length, length * 0.999f};
}

/// Shadow rays from a hit point towards every light in front of the surface (what
/// quatray traces too). The bench's scales are uniform, so L·Ng points along the normal.
void shadow_rays(const Scene& scene, const InstancedScene& instances, const glm::vec3& p,
                 unsigned inst, const glm::vec3& ng_local, const glm::vec3& dir, Tally& counts) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  glm::vec3 n = glm::mat3(instances.instance(inst).world_from_local) * ng_local;
  if (glm::dot(n, dir) > 0) n = -n;
  for (const Light& light : scene.lights) {
    RTCRay r{};
    const auto [d, far] = towards(light, p);
    if (glm::dot(n, d) <= 0) continue;
    const glm::vec3 o = p + 1e-3f * d;
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z, r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tnear = 0, r.tfar = far, r.mask = ~0u;
    rtcOccluded1(instances.scene(), &context, &r);
    counts.shadow += 1;
  }
}

RTCRayHit camera_ray(const CameraModel& camera, const SamplePattern& pattern, int x, int y, int i) {
  const glm::dvec2 o = pattern.offset(x, y, i);
  const Ray ray = camera.ray(x + o.x, y + o.y);
  RTCRayHit rh{};
  rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = 0, rh.ray.tfar = std::numeric_limits<float>::infinity(), rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

double single(const Scene& scene, const InstancedScene& instances, const CameraModel& camera,
              const RenderSettings& s, Counts& c) {
  RTCScene top = instances.scene();
  const SamplePattern pattern(s.samples);  // as quatray's renderer has it
  const auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range2d<int>(0, s.height, 32, 0, s.width, 32), [&](const auto& r) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    Tally tally;
    for (int y = r.rows().begin(); y < r.rows().end(); ++y)
      for (int x = r.cols().begin(); x < r.cols().end(); ++x)
        for (int i = 0; i < s.samples; ++i) {
          RTCRayHit rh = camera_ray(camera, pattern, x, y, i);
          rtcIntersect1(top, &context, &rh);
          ++tally.camera;
          if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
            const glm::vec3 d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
            const glm::vec3 p =
                glm::vec3(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z) + rh.ray.tfar * d;
            shadow_rays(scene, instances, p, rh.hit.instID[0],
                        {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, d, tally);
          }
        }
    tally.merge_into(c);
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double packets(const Scene& scene, const InstancedScene& instances, const CameraModel& camera,
               const RenderSettings& s, Counts& c) {
  RTCScene top = instances.scene();
  const SamplePattern pattern(s.samples);  // as quatray's renderer has it
  const auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range2d<int>(0, s.height, 32, 0, s.width, 32), [&](const auto& r) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    Tally tally;
    // Lanes shared between pixels and samples as quatray's renderer shares them.
    const PacketShape shape = packet_shape(s.samples);
    for (int y0 = r.rows().begin(); y0 < r.rows().end(); y0 += shape.height)
      for (int x0 = r.cols().begin(); x0 < r.cols().end(); x0 += shape.width)
        for (int first = 0; first < s.samples; first += shape.samples) {
          alignas(64) RTCRayHit16 packet;
          alignas(64) int valid[16];
          for (int k = 0; k < 16; ++k) {
            const PacketShape::Lane lane = shape.lane(k);
            const int x = x0 + lane.dx, y = y0 + lane.dy;
            valid[k] = x < r.cols().end() && y < r.rows().end() ? -1 : 0;
            const RTCRayHit one = camera_ray(camera, pattern, std::min(x, s.width - 1),
                                             std::min(y, s.height - 1), first + lane.sample);
            packet.ray.org_x[k] = one.ray.org_x, packet.ray.org_y[k] = one.ray.org_y,
            packet.ray.org_z[k] = one.ray.org_z;
            packet.ray.dir_x[k] = one.ray.dir_x, packet.ray.dir_y[k] = one.ray.dir_y,
            packet.ray.dir_z[k] = one.ray.dir_z;
            packet.ray.tnear[k] = 0, packet.ray.tfar[k] = one.ray.tfar, packet.ray.mask[k] = ~0u;
            packet.ray.time[k] = 0, packet.ray.flags[k] = 0;
            packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          }
          rtcIntersect16(valid, top, &context, &packet);
          // Shadow rays as packets too, one per light, from the lanes that hit.
          glm::vec3 points[16], normals[16];
          bool hit[16];
          for (int k = 0; k < 16; ++k) {
            hit[k] = valid[k] && packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
            if (valid[k]) ++tally.camera;
            if (!hit[k]) continue;
            const glm::vec3 d(packet.ray.dir_x[k], packet.ray.dir_y[k], packet.ray.dir_z[k]);
            points[k] = glm::vec3(packet.ray.org_x[k], packet.ray.org_y[k], packet.ray.org_z[k]) +
                        packet.ray.tfar[k] * d;
            normals[k] = glm::mat3(instances.instance(packet.hit.instID[0][k]).world_from_local) *
                         glm::vec3(packet.hit.Ng_x[k], packet.hit.Ng_y[k], packet.hit.Ng_z[k]);
            if (glm::dot(normals[k], d) > 0) normals[k] = -normals[k];
          }
          for (const Light& light : scene.lights) {
            alignas(64) RTCRay16 shadow;
            alignas(64) int mask[16];
            for (int k = 0; k < 16; ++k) {
              mask[k] = 0;
              // Inactive lanes hold finite values with tnear > tfar: Embree's narrower
              // code paths may look at them.
              shadow.org_x[k] = shadow.org_y[k] = shadow.org_z[k] = 0,
              shadow.dir_x[k] = shadow.dir_y[k] = 0;
              shadow.dir_z[k] = 1, shadow.tnear[k] = 1, shadow.tfar[k] = 0, shadow.time[k] = 0;
              shadow.mask[k] = 0, shadow.flags[k] = 0, shadow.id[k] = 0;
              if (!hit[k]) continue;
              const auto [d, far] = towards(light, points[k]);
              if (glm::dot(normals[k], d) <= 0) continue;
              mask[k] = -1;
              ++tally.shadow;
              const glm::vec3 o = points[k] + 1e-3f * d;
              shadow.org_x[k] = o.x, shadow.org_y[k] = o.y, shadow.org_z[k] = o.z;
              shadow.dir_x[k] = d.x, shadow.dir_y[k] = d.y, shadow.dir_z[k] = d.z;
              shadow.tnear[k] = 0, shadow.tfar[k] = far, shadow.mask[k] = ~0u;
              shadow.time[k] = 0, shadow.flags[k] = 0, shadow.id[k] = 0;
            }
            RTCIntersectContext shadow_context;
            rtcInitIntersectContext(&shadow_context);
            rtcOccluded16(mask, top, &shadow_context, &shadow);
          }
        }
    tally.merge_into(c);
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

BareTimes bare_frame(const Scene& scene, const InstancedScene& instances, const RenderSettings& s) {
  const CameraModel camera(scene.camera, s.width, s.height);
  BareTimes t;
  Counts single_counts, packet_counts;
  t.single_seconds = single(scene, instances, camera, s, single_counts);
  t.packet_seconds = packets(scene, instances, camera, s, packet_counts);
  t.camera_rays = single_counts.camera, t.shadow_rays = single_counts.shadow;
  return t;
}

}  // namespace quatray::bench
