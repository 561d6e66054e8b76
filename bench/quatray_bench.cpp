// Benchmark: N instanced tori with random orientations at 1280x720, 4 samples per
// pixel, on a checkered floor lit by a directional and a point light with shadows.
// Not a test: it prints figures. Each N runs in a process of its own, so the peak
// memory reported is that N's.
//
//   quatray_bench                 N = 1, 1000, 100000
//   quatray_bench 1 1000 1000000  chosen N
//   quatray_bench --count N       one N, one line (what the driver runs)
//   quatray_bench --animate N F   F frames of N spinning tori through `quatray animate`
//                                 (frames/s and the share of update, trace and write)
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "accel/instances.hpp"
#include "render/renderer.hpp"
#include "scene/loader.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// Writes the scene as YAML, so loading is measured too. With `spinning`, every torus
/// turns about its own random axis at 90°/s and the scene has an animation block.
std::string write_scene(long count, bool spinning = false) {
  const double side = 3.0 * std::cbrt(static_cast<double>(count));
  const double cx = 0, cy = side / 2 + 1, cz = 0;
  const double d = 1.1 * side + 4;
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("quatray-bench-" + std::to_string(count) + "-" + std::to_string(::getpid()) + ".yaml"))
          .string();
  std::ofstream f(path);
  f << "output: {width: 1280, height: 720, samples: 4, max_depth: 0}\n";
  if (spinning) f << "animation: {duration: 10, fps: 24}\n";
  f << "camera: {position: [" << cx + 0.55 * d << ", " << cy + 0.45 * d << ", " << cz + d
    << "], look_at: [" << cx << ", " << cy << ", " << cz << "], fov: 45}\n";
  f << "lights:\n  - {type: directional, direction: [-1, -2, -1.5]}\n";
  f << "  - {type: point, position: [" << side << ", " << 2 * side + 4 << ", " << side
    << "], intensity: " << (side + 4) * (side + 4) << "}\n";
  f << "materials:\n  check: {color: [0.9, 0.5, 0.2], color2: [0.2, 0.3, 0.8], pattern: checker, "
       "scale: 4}\n";
  f << "  floor: {color: [0.6, 0.6, 0.6]}\n";
  f << "shapes:\n  ring: {type: torus, major: 1, minor: 0.25, segments: [48, 24]}\n";
  f << "nodes:\n  - {name: floor, shape: plane, material: floor, scale: " << side / 2 + 10 << "}\n";
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  char line[256];
  for (long i = 0; i < count; ++i) {
    const double u1 = u(rng), u2 = u(rng), u3 = u(rng);  // Shoemake's uniform rotation
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t1 = 2 * M_PI * u2, t2 = 2 * M_PI * u3;
    std::snprintf(line, sizeof line,
                  "  - {shape: ring, material: check, translate: [%.4f, %.4f, %.4f], rotate: "
                  "{quaternion: [%.6f, %.6f, %.6f, %.6f]}",
                  cx + (u(rng) - 0.5) * side, 1.25 + u(rng) * side, cz + (u(rng) - 0.5) * side,
                  a * std::sin(t1), a * std::cos(t1), b * std::sin(t2), b * std::cos(t2));
    f << line;
    if (spinning) {
      std::snprintf(line, sizeof line, ", animate: {spin: {axis: [%.4f, %.4f, %.4f], speed: 90}}",
                    u(rng) - 0.5, u(rng) - 0.5, u(rng) + 0.1);
      f << line;
    }
    f << "}\n";
  }
  return path;
}

double peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

int run_one(long count) {
  const std::string path = write_scene(count);
  auto t = Clock::now();
  const quatray::Scene scene = quatray::load_scene(path);
  const double load = since(t);
  std::filesystem::remove(path);
  quatray::Device device;
  quatray::InstancedScene instances(device, scene, quatray::pose(scene, 0));
  quatray::RenderSettings s{1280, 720, 4, 0, false, 0};
  quatray::RenderStats stats;
  quatray::render(scene, instances, s, stats);
  const double rate = stats.rays.total() / stats.seconds;
  std::printf("%9ld %8.3f %9.3f %9.3f %8.3f %10.2f %10.2f %10.2f %10.1f\n", count, load,
              instances.prototype_seconds(), instances.top_level_seconds(), stats.seconds,
              stats.rays.camera / stats.seconds / 1e6, stats.rays.shadow / stats.seconds / 1e6,
              rate / 1e6, peak_mib());
  return 0;
}

}  // namespace

int run_animation(long count, int frames) {
  const std::string scene = write_scene(count, true);
  const std::string folder = std::filesystem::temp_directory_path() / ("quatray-bench-frames-" + std::to_string(::getpid()));
  std::printf("animate: %ld spinning tori, %d frames, 1280x720, 4 spp\n", count, frames);
  std::fflush(stdout);
  const std::string command = std::string("/usr/bin/time -f '  peak %M KiB' \"") + QUATRAY_BINARY +
                              "\" animate " + scene + " --frames 0-" + std::to_string(frames - 1) + " -o " +
                              folder + "/f_####.png 2>&1 | grep -v '^animate: frame'";
  const int status = std::system(command.c_str());
  std::filesystem::remove_all(folder);
  std::filesystem::remove(scene);
  return status == 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--count") return run_one(std::stol(argv[2]));
  if (argc == 4 && std::string(argv[1]) == "--animate") return run_animation(std::stol(argv[2]), std::stoi(argv[3]));
  std::vector<std::string> counts;
  for (int i = 1; i < argc; ++i) counts.push_back(argv[i]);
  if (counts.empty()) counts = {"1", "1000", "100000"};
  std::printf("1280x720, 4 spp, tori of 2304 triangles, %u hardware threads\n",
              std::thread::hardware_concurrency());
  std::printf("%9s %8s %9s %9s %8s %10s %10s %10s %10s\n", "N", "load s", "protos s", "top s",
              "render s", "cam Mray/s", "shd Mray/s", "all Mray/s", "peak MiB");
  std::fflush(stdout);
  for (const auto& n : counts) {
    const std::string command = std::string("\"") + argv[0] + "\" --count " + n;
    if (std::system(command.c_str()) != 0) return 1;
  }
  return 0;
}
