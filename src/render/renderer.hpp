#pragma once
// The tiled renderer: image tiles in parallel (TBB), each pixel computed on its own,
// so the pixels do not depend on the number of threads.

#include <cstdint>
#include <functional>

#include "render/image.hpp"
#include "render/shading.hpp"

namespace quatray {

struct RenderSettings {
  int width = 960;
  int height = 540;
  int samples = 16;
  int max_depth = 4;
  bool alpha = false;  ///< background samples add nothing and alpha is the coverage
  uint32_t frame = 0;  ///< varies the sample pattern between frames of a sequence
};

struct RenderStats {
  RayCounts rays;
  double seconds = 0;
};

/// Called now and then with the number of finished and total tiles (from any thread,
/// one call at a time).
using ProgressCallback = std::function<void(int done, int total)>;

Image render(const Scene& scene, const InstancedScene& instances, const RenderSettings& settings,
             RenderStats& stats, const ProgressCallback& progress = {});

}  // namespace quatray
