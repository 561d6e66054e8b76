#pragma once
#include <tbb/global_control.h>

#include "accel/instances.hpp"
#include "loader_support.hpp"
#include "render/renderer.hpp"

namespace quatray::test {

/// Renders a scene given as text with its own output settings, optionally on a
/// fixed number of threads.
inline Image render_scene(const std::string& yaml, int threads = 0) {
  const Scene scene = load(yaml);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  Device device(threads > 0 ? "threads=" + std::to_string(threads) : "");
  InstancedScene instances(device, scene);
  RenderSettings s;
  s.width = scene.output.width;
  s.height = scene.output.height;
  s.samples = scene.output.samples;
  s.max_depth = scene.output.max_depth;
  s.alpha = scene.output.alpha;
  RenderStats stats;
  return render(scene, instances, s, stats);
}

inline bool covered(const Image& image, int x, int y) {
  return image.at(x, y).a > 0.5f;
}

}  // namespace quatray::test
