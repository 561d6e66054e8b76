#include "render/renderer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <mutex>

#include "render/sampler.hpp"

namespace quatray {

namespace {

constexpr int kTileSize = 32;

struct Tile {
  int x0, y0, x1, y1;
};

glm::vec4 render_pixel(const Tracer& tracer, const CameraModel& camera, const RenderSettings& s,
                       bool blurred, int x, int y, RayCounts& counts) {
  glm::vec3 sum(0.0f);
  int covered = 0;
  for (int i = 0; i < s.samples; ++i) {
    const glm::dvec2 offset = sample_offset(x, y, i, s.samples);
    const double px = x + offset.x, py = y + offset.y;
    Ray ray = camera.ray(px, py);
    if (blurred) ray.time = static_cast<float>(sample_time(x, y, i, s.samples, s.frame));
    const TraceResult r = tracer.trace_camera(ray, py / s.height, counts);
    if (r.hit) ++covered;
    if (r.hit || !s.alpha) sum += r.color;
  }
  const float inv = 1.0f / static_cast<float>(s.samples);
  const float alpha = s.alpha ? static_cast<float>(covered) * inv : 1.0f;
  return glm::vec4(sum * inv, alpha);
}

}  // namespace

Image render(const Scene& scene, const InstancedScene& instances, const RenderSettings& s,
             RenderStats& stats, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  const CameraModel camera(scene.camera, s.width, s.height);
  const Tracer tracer(scene, instances, glm::normalize(scene.camera.up), s.max_depth);
  Image image{s.width, s.height,
              std::vector<glm::vec4>(static_cast<std::size_t>(s.width) * s.height)};

  std::vector<Tile> tiles;
  for (int y = 0; y < s.height; y += kTileSize)
    for (int x = 0; x < s.width; x += kTileSize)
      tiles.push_back({x, y, std::min(x + kTileSize, s.width), std::min(y + kTileSize, s.height)});

  const bool blurred = instances.time_steps() > 1;
  std::mutex merge;
  std::atomic<int> done{0};
  RayCounts total;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t t = range.begin(); t != range.end(); ++t) {
                        RayCounts counts;
                        const Tile& tile = tiles[t];
                        for (int y = tile.y0; y < tile.y1; ++y)
                          for (int x = tile.x0; x < tile.x1; ++x)
                            image.at(x, y) = render_pixel(tracer, camera, s, blurred, x, y, counts);
                        std::lock_guard<std::mutex> lock(merge);
                        total += counts;
                        ++done;
                        if (progress) progress(done, static_cast<int>(tiles.size()));
                      }
                    });
  stats.rays = total;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return image;
}

}  // namespace quatray
