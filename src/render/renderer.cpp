#include "render/renderer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>

#include "render/sampler.hpp"

namespace quatray {

namespace {

constexpr int kTileSize = 32;
/// Packets of camera rays pay off while their rays meet the same instances. Several
/// samples of one pixel always do (1 000 000 tori at 1280x720: 4 spp 18 % faster than
/// single rays, 16 spp 16 %). Single samples of 16 neighbouring pixels do only up to a
/// few hundred thousand instances: at 1 000 000 they were 3-16 % slower than single rays.
constexpr std::size_t kPacketInstanceLimit = 250000;

struct Tile {
  int x0, y0, x1, y1;
};

/// What every block of a frame is rendered with.
struct Frame {
  const Tracer& tracer;
  const CameraModel& camera;
  const SamplePattern& pattern;
  const RenderSettings& settings;
  PacketShape shape;
  bool blurred, packets;
};

/// The camera rays of one packet and where their samples go.
struct CameraPacket {
  Ray rays[16] = {};  // lanes outside the image stay defined: the packet reads every lane
  bool valid[16];     ///< inside the image
  int pixel[16];      ///< the lane's pixel in its 4x4 block: (y - y0) * 4 + (x - x0)
  double image_v[16];
};

/// Aims `packet` at samples first, first + 1, ... of the packet shape's pixels whose
/// top-left is (x0 + bx, y0 + by) in the 4x4 block at (x0, y0).
void aim_packet(const Frame& f, int x0, int y0, int x1, int y1, int bx, int by, int first,
                CameraPacket& packet) {
  const RenderSettings& s = f.settings;
  const double inverse_height = 1.0 / s.height;
  for (int k = 0; k < 16; ++k) {
    const PacketShape::Lane lane = f.shape.lane(k);
    const int x = x0 + bx + lane.dx, y = y0 + by + lane.dy, i = first + lane.sample;
    packet.pixel[k] = (y - y0) * 4 + (x - x0);
    packet.valid[k] = x < x1 && y < y1;
    if (!packet.valid[k]) continue;
    const glm::dvec2 offset = f.pattern.offset(x, y, i);
    const double px = x + offset.x, py = y + offset.y;
    packet.rays[k] = f.camera.ray(px, py);
    if (f.blurred) packet.rays[k].time = static_cast<float>(f.pattern.time(x, y, i, s.frame));
    packet.image_v[k] = py * inverse_height;
  }
}

/// The 4x4 pixel blocks of a tile, traced a packet at a time (see PacketShape), then
/// accumulated per pixel in sample order (so the sum, and the image, do not depend on
/// how tiles are scheduled or how samples share packets).
QUATRAY_WIDE_LANES void render_block(const Frame& f, int x0, int y0, int x1, int y1, Image& image,
                                     RayCounts& counts) {
  const RenderSettings& s = f.settings;
  CameraPacket packet;
  TraceResult results[16];
  glm::vec3 sums[16] = {};
  int covered[16] = {};
  for (int by = 0; by < 4; by += f.shape.height)
    for (int bx = 0; bx < 4; bx += f.shape.width)
      for (int first = 0; first < s.samples; first += f.shape.samples) {
        aim_packet(f, x0, y0, x1, y1, bx, by, first, packet);
        if (f.packets) {
          f.tracer.trace_camera_packet(packet.rays, packet.valid, packet.image_v, results, counts);
        } else {
          for (int k = 0; k < 16; ++k)
            if (packet.valid[k])
              results[k] = f.tracer.trace_camera(packet.rays[k], packet.image_v[k], counts);
        }
        // Lanes in order: a pixel's samples come in sample order.
        for (int k = 0; k < 16; ++k) {
          if (!packet.valid[k]) continue;
          if (results[k].hit) ++covered[packet.pixel[k]];
          if (results[k].hit || !s.alpha) sums[packet.pixel[k]] += results[k].color;
        }
      }
  const float inv = 1.0f / static_cast<float>(s.samples);
  for (int b = 0; b < 16; ++b) {
    const int x = x0 + b % 4, y = y0 + b / 4;
    if (x >= x1 || y >= y1) continue;
    const float alpha = s.alpha ? static_cast<float>(covered[b]) * inv : 1.0f;
    image.at(x, y) = glm::vec4(sums[b] * inv, alpha);
  }
}

}  // namespace

PacketShape packet_shape(int samples_per_pixel) {
  if (samples_per_pixel % 4 == 0) return {2, 2, 4};
  if (samples_per_pixel % 2 == 0) return {4, 2, 2};
  return {4, 4, 1};
}

std::size_t image_bytes(int width, int height) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  return pixels * (sizeof(glm::vec4) + 4);
}

std::string image_memory_problem(int width, int height, std::size_t available) {
  const std::size_t needed = image_bytes(width, height);
  if (needed <= available / 4 * 3) return "";
  char text[160];
  std::snprintf(text, sizeof text,
                "a %dx%d image needs %.1f GiB, more than this machine can spare (%.1f GiB)", width,
                height, needed / 1073741824.0, available / 1073741824.0);
  return text;
}

void check_camera_range(const Scene& scene, const Camera& c, int width, int height) {
  // Every camera ray starts within this of the origin (an orthographic camera's rays
  // start across its whole image plane), so it must stay within what Embree traces.
  const double aspect = static_cast<double>(width) / height;
  double reach = std::max(glm::length(c.position), glm::length(c.look_at));
  if (c.projection == Projection::Orthographic)
    reach = std::max(reach, glm::length(c.position) + c.height * std::max(1.0, aspect));
  if (reach <= kMaxTraceCoordinate) return;  // (false for NaN)
  char text[160];
  std::snprintf(text, sizeof text,
                "the camera reaches %g from the origin, beyond the %g single precision can trace",
                reach, kMaxTraceCoordinate);
  throw scene_error_at(scene, c.loc, text);
}

Image render(const Scene& scene, const InstancedScene& instances, const RenderSettings& s,
             RenderStats& stats, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  const Camera& at_moment = s.camera ? *s.camera : scene.camera;
  check_camera_range(scene, at_moment, s.width, s.height);
  const CameraModel camera(at_moment, s.width, s.height);
  const Tracer tracer(scene, instances, glm::normalize(at_moment.up), s.max_depth,
                      s.lights ? *s.lights : scene.lights);
  Image image{s.width, s.height,
              std::vector<glm::vec4>(static_cast<std::size_t>(s.width) * s.height)};

  std::vector<Tile> tiles;
  for (int y = 0; y < s.height; y += kTileSize)
    for (int x = 0; x < s.width; x += kTileSize)
      tiles.push_back({x, y, std::min(x + kTileSize, s.width), std::min(y + kTileSize, s.height)});

  const SamplePattern pattern(s.samples);
  const PacketShape frame_shape = packet_shape(s.samples);
  const Frame frame{tracer,
                    camera,
                    pattern,
                    s,
                    frame_shape,
                    instances.time_steps() > 1,
                    frame_shape.samples > 1 || instances.instance_count() <= kPacketInstanceLimit};
  std::mutex merge;
  std::atomic<int> done{0};
  RayCounts total;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t t = range.begin(); t != range.end(); ++t) {
                        if (s.stop && s.stop->load(std::memory_order_relaxed)) return;
                        RayCounts counts;
                        const Tile& tile = tiles[t];
                        for (int y = tile.y0; y < tile.y1; y += 4)
                          for (int x = tile.x0; x < tile.x1; x += 4)
                            render_block(frame, x, y, tile.x1, tile.y1, image, counts);
                        std::lock_guard<std::mutex> lock(merge);
                        total += counts;
                        ++done;
                        if (progress) progress(done, static_cast<int>(tiles.size()));
                      }
                    });
  if (s.stop && s.stop->load()) throw RenderInterrupted();
  stats.rays = total;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return image;
}

}  // namespace quatray
