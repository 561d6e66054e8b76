// quatray_bench --moment SCENE...: how long evaluating a scene at one moment takes (its
// expressions and keys posed into every node, the camera, lights and labels placed), the
// work done per frame before any ray is traced. The figure the issue asks for: under
// 1 ms for the lecture scenes.
#include "moment_bench.hpp"

#include <chrono>
#include <cstdio>

#include "load/loader.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"
#include "scene/moment.hpp"
#include "scene/pose.hpp"

namespace quatray::bench {

namespace {

/// Everything a frame evaluates from the scene description, label texts included;
/// returns a checksum of it.
double evaluate_moment(const Scene& scene, double t) {
  const std::vector<PosedNode> posed = pose(scene, t);
  const Camera camera = camera_at(scene, t, posed);
  double sum = camera.position.x + camera.fov_degrees;
  for (const Light& l : lights_at(scene, t)) sum += l.intensity;
  for (const Label& label : scene.labels) sum += label_at(scene, label, t).size;
  for (const std::string& text : label_texts(scene, posed, t, scene.animation.fps))
    sum += static_cast<double>(text.size());
  for (const PosedNode& p : posed) sum += p.world_from_local[3].x;
  return sum;
}

}  // namespace

std::optional<Scene> load_or_report(const std::string& path) {
  try {
    return load_scene(path);
  } catch (const SceneError& e) {
    for (const auto& m : e.messages) std::fprintf(stderr, "%s\n", m.c_str());
    return std::nullopt;
  }
}

int run_moments(const std::vector<std::string>& scenes) {
  std::printf("%-44s %7s %7s %7s %12s\n", "scene", "nodes", "exprs", "labels", "us / moment");
  for (const std::string& path : scenes) {
    const std::optional<Scene> loaded = load_or_report(path);
    if (!loaded) return 1;
    const Scene& scene = *loaded;
    const double duration = scene.animation.duration > 0 ? scene.animation.duration : 1.0;
    constexpr int kMoments = 2000;
    volatile double checksum = 0;  // kept, so the work cannot be optimised away
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kMoments; ++i) checksum += evaluate_moment(scene, duration * i / kMoments);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-44s %7zu %7zu %7zu %12.1f\n", path.c_str(), scene.nodes.size(),
                scene.expressions.size(), scene.labels.size(), 1e6 * seconds / kMoments);
  }
  return 0;
}

}  // namespace quatray::bench
