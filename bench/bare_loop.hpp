#pragma once
// The floor under quatray's frame time: the same camera and shadow rays traced
// through the same Embree scene with nothing else, as single rays and as packets.

#include "accel/instances.hpp"
#include "render/renderer.hpp"

namespace quatray::bench {

struct BareTimes {
  double single_seconds = 0;  ///< camera rays one at a time, plus shadow rays
  double packet_seconds = 0;  ///< camera rays in packets of 16 shaped as quatray's (PacketShape),
                              ///< shadow rays in packets too
  long long camera_rays = 0, shadow_rays = 0;
  double best() const { return std::min(single_seconds, packet_seconds); }
};

/// Traces every camera sample of the frame and, at each hit, one shadow ray per light.
BareTimes bare_frame(const Scene& scene, const InstancedScene& instances,
                     const RenderSettings& settings);

}  // namespace quatray::bench
