#include "accel/device.hpp"

#include "geometry/stop.hpp"

#include <cstdlib>
#include <iostream>

namespace quatray {

namespace {
void report_error(void* /*user*/, RTCError code, const char* message) {
  if (code == RTC_ERROR_CANCELLED) return;  // a build stopped on request: commit_or_stop says so
  std::cerr << "quatray: embree error " << static_cast<int>(code) << ": "
            << (message ? message : "(no message)") << '\n';
}

/// The configuration with QUATRAY_EMBREE_CONFIG appended, so tests (and users) can run
/// everything through another of Embree's code paths, e.g. "isa=sse4.2".
std::string with_environment(const std::string& config) {
  const char* extra = std::getenv("QUATRAY_EMBREE_CONFIG");
  if (!extra || !*extra) return config;
  return config.empty() ? std::string(extra) : config + "," + extra;
}
}  // namespace

Device::Device(const std::string& requested) {
  const std::string config = with_environment(requested);
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device_) {
    throw AccelError("cannot create the Embree device (config \"" + config + "\"): error " +
                     std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))));
  }
  rtcSetDeviceErrorFunction(device_, report_error, nullptr);
}

Device::~Device() {
  rtcReleaseDevice(device_);
}

void Device::check(const char* what) const {
  const RTCError code = rtcGetDeviceError(device_);
  if (code != RTC_ERROR_NONE)
    throw AccelError(std::string("Embree failed to ") + what + " (error " +
                     std::to_string(static_cast<int>(code)) + ", see the message above)");
}

void commit_or_stop(RTCScene scene) {
  rtcSetSceneProgressMonitorFunction(
      scene, [](void*, double) { return !stop_requested(); }, nullptr);
  rtcCommitScene(scene);
  rtcSetSceneProgressMonitorFunction(scene, nullptr, nullptr);
  throw_if_stopped();
}

}  // namespace quatray
