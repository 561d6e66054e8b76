// bench --model FILE [FRAMES]: where a skinned model's frame goes. Each frame poses the
// scene, updates the instances (skinned prototypes deformed on all cores, refitted and
// re-committed, then the top level) and traces 1280x720 at 1 spp, as `animate` does
// for a sequence (minus writing the PNG); the medians over the frames after 3 of
// warm-up, and the frames per second they add up to.
#include "model_bench.hpp"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "accel/instances.hpp"
#include "load/gltf_document.hpp"
#include "load/loader.hpp"
#include "load/model_scene.hpp"
#include "render/renderer.hpp"

namespace quatray::bench {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int run_model(const std::string& path, int frames) {
  Scene scene;
  try {
    scene = gltf::is_gltf_path(path) ? load_model_file(path) : load_scene(path);
  } catch (const SceneError& e) {
    for (const auto& m : e.messages) std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  }
  std::size_t skinned = 0;
  for (const Node& node : scene.nodes) skinned += node.skin >= 0;
  const double fps = scene.animation.fps > 0 ? scene.animation.fps : 24;
  const double duration = scene.animation.duration > 0 ? scene.animation.duration : 1;
  Device device;
  InstancedScene instances(device, scene, 0.0, true);
  RenderSettings settings;
  settings.width = 1280, settings.height = 720, settings.samples = 1;
  std::vector<double> posing, skinning, tracing;
  constexpr int kWarmUp = 3;
  for (int f = 0; f < frames + kWarmUp; ++f) {
    const double t = std::fmod(f / fps, duration);
    auto start = Clock::now();
    instances.pose_at(t);
    const double pose_ms = 1000 * instances.times().pose;
    const double update_ms = ms_since(start) - pose_ms;
    start = Clock::now();
    RenderStats stats;
    const Image image = render(scene, instances, settings, stats);
    const double trace_ms = ms_since(start);
    if (f < kWarmUp) continue;
    posing.push_back(pose_ms), skinning.push_back(update_ms), tracing.push_back(trace_ms);
  }
  const double frame_ms = median(posing) + median(skinning) + median(tracing);
  std::printf(
      "%s: %zu skinned nodes, %zu nodes; %d frames at 1280x720, 1 spp, %d cores (medians)\n"
      "  pose %.3f ms, skin + refit + commit %.3f ms, trace %.1f ms: %.1f frames/s\n",
      path.c_str(), skinned, scene.nodes.size(), frames, tbb::info::default_concurrency(),
      median(posing), median(skinning), median(tracing), 1000.0 / frame_ms);
  return 0;
}

}  // namespace quatray::bench
