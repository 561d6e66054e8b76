#pragma once
// The acceleration stage: Embree's device, one Embree scene per prototype, and a
// top-level scene of instances whose transforms are the posed world transforms.
//
// Embree here has one instance level, so the node hierarchy is composed by
// scene/pose before it reaches this stage; nothing here knows about nodes' parents.
// Depends on geometry/ and scene/; knows nothing about shading or images.

#include <embree3/rtcore.h>

#include <stdexcept>
#include <string>

namespace quatray {

/// An Embree failure, with Embree's own words.
struct AccelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Owns an RTCDevice; reports Embree's errors as AccelError.
class Device {
 public:
  /// `config` is Embree's device configuration string, e.g. "isa=avx2" or "threads=1";
  /// the environment's QUATRAY_EMBREE_CONFIG, if set, is appended.
  explicit Device(const std::string& config = "");
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  RTCDevice handle() const { return device_; }
  /// Throws AccelError if Embree reported an error since the last check.
  void check(const char* what) const;

 private:
  RTCDevice device_ = nullptr;
};

/// rtcCommitScene, cancelled through Embree's progress monitor when a stop is requested
/// (geometry/stop.hpp): a large BVH build then ends within a second and this throws
/// Interrupted.
void commit_or_stop(RTCScene scene);

}  // namespace quatray
