#include "cli/version.hpp"

#include <embree3/rtcore.h>
#include <oneapi/tbb/version.h>
#include <pango/pango.h>
#include <yaml.h>

#include <exception>

#include "image/oiio_module.hpp"
#include "quatray_git_commit.hpp"

namespace quatray {

namespace {

std::string embree_version() {
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) return "unavailable (no device)";
  const long v = static_cast<long>(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION));
  rtcReleaseDevice(device);
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

/// The code path Embree takes on this CPU when nothing forces one: the widest of those
/// Debian's Embree is built with (SSE2, SSE4.2, AVX, AVX2, AVX-512) whose instructions
/// this CPU has, as Embree's own selection does. `--isa` and QUATRAY_EMBREE_CONFIG
/// override it for a run.
std::string embree_isa() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl"))
    return "avx512";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
      __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2"))
    return "avx2";
  if (__builtin_cpu_supports("avx")) return "avx";
  if (__builtin_cpu_supports("sse4.2")) return "sse4.2";
  return "sse2";
}

std::string openimageio_version() {
  try {
    const std::string version = oiio::api().library_version();
    const std::string path = oiio::module_path();
    return path.empty() ? version : version + " (through " + path + ")";
  } catch (const std::exception& e) {
    return std::string("not loaded: ") + e.what();
  }
}

}  // namespace

std::string version_report() {
  return std::string("quatray ") + QUATRAY_VERSION + "\n" +  //
         "commit: " + QUATRAY_GIT_COMMIT + "\n" +            //
         "Embree: " + embree_version() + "\n" +              //
         "Embree ISA on this CPU: " + embree_isa() + "\n" +  //
         "OpenImageIO: " + openimageio_version() + "\n" +    //
         "TBB: " + TBB_runtime_version() + "\n" +            //
         "libyaml: " + yaml_get_version_string() + "\n" +    //
         "Pango: " + pango_version_string();
}

}  // namespace quatray
