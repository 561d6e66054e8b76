#pragma once
// The tiled renderer: image tiles in parallel (TBB), each pixel computed on its own,
// so the pixels do not depend on the number of threads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "geometry/stop.hpp"
#include "render/image.hpp"
#include "render/tracer.hpp"

namespace quatray {

/// Thrown by render() when its stop flag was raised: the image is incomplete.
struct RenderInterrupted : Interrupted {};

struct RenderSettings {
  int width = 960;
  int height = 540;
  int samples = 16;
  int max_depth = 4;
  bool alpha = false;  ///< background samples add nothing and alpha is the coverage
  uint32_t frame = 0;  ///< varies the shutter times between frames of a sequence
  /// When set and raised (a signal handler does), remaining tiles are skipped and
  /// render() throws RenderInterrupted.
  const std::atomic<bool>* stop = nullptr;
  /// The camera and lights at the moment drawn, where expressions of t move them
  /// (scene/moment.hpp); unset: the scene's as loaded.
  const Camera* camera = nullptr;
  const std::vector<Light>* lights = nullptr;
};

struct RenderStats {
  RayCounts rays;
  double seconds = 0;
};

/// Called now and then with the number of finished and total tiles (from any thread,
/// one call at a time).
using ProgressCallback = std::function<void(int done, int total)>;

/// How the 16 rays of a camera packet are shared between pixels and samples: `samples`
/// consecutive samples of each pixel of a `width` x `height` block, lane k holding
/// sample k / (width · height) of pixel k % (width · height), row by row. Rays of one
/// pixel are more alike than rays of neighbouring pixels, so the fewer pixels a packet
/// spans, the more of its traversal its rays share: at 4 samples a pixel, 2x2 pixels
/// of 4 samples traced 28 % faster than 4x4 pixels of 1 through 100 000 instances
/// (bench/quatray_bench's bare loop).
struct PacketShape {
  int width, height, samples;
  struct Lane {
    int dx, dy;  ///< the lane's pixel, from the block's top-left
    int sample;  ///< from the packet's first sample
  };
  Lane lane(int k) const {
    const int pixels = width * height, p = k % pixels;
    return {p % width, p / width, k / pixels};
  }
};
PacketShape packet_shape(int samples_per_pixel);

/// Bytes a render of this size holds at once (the float image, plus an 8-bit copy
/// while it is encoded).
std::size_t image_bytes(int width, int height);

/// Why an image of this size cannot be rendered with `available` bytes of memory
/// (it would need more than 3/4 of them), or "" if it can.
std::string image_memory_problem(int width, int height, std::size_t available);

/// Throws SceneError (at the camera) when its rays would start beyond what single
/// precision can trace (kMaxTraceCoordinate): a far position, a huge orthographic height.
void check_camera_range(const Scene& scene, const Camera& camera, int width, int height);

Image render(const Scene& scene, const InstancedScene& instances, const RenderSettings& settings,
             RenderStats& stats, const ProgressCallback& progress = {});

}  // namespace quatray
