#include "bench_scene.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "scene/scatter.hpp"

namespace quatray::bench {

namespace {

double side_for(long count) { return 3.0 * std::cbrt(static_cast<double>(std::max(1L, count))); }

std::string common(long count, int samples, bool spinning) {
  const double side = side_for(count);
  const double cy = side / 2 + 1, d = 1.1 * side + 4;
  std::ostringstream f;
  f << "output: {width: 1280, height: 720, samples: " << samples << ", max_depth: 0}\n";
  if (spinning) f << "animation: {duration: 10, fps: 24}\n";
  f << "camera: {position: [" << 0.55 * d << ", " << cy + 0.45 * d << ", " << d << "], look_at: [0, " << cy
    << ", 0], fov: 45}\n";
  f << "lights:\n  - {type: directional, direction: [-1, -2, -1.5]}\n";
  f << "  - {type: point, position: [" << side << ", " << 2 * side + 4 << ", " << side
    << "], intensity: " << (side + 4) * (side + 4) << "}\n";
  f << "materials:\n  check: {color: [0.9, 0.5, 0.2], color2: [0.2, 0.3, 0.8], pattern: checker, scale: 4}\n";
  f << "  floor: {color: [0.6, 0.6, 0.6]}\n";
  f << "shapes:\n  ring: {type: torus, major: 1, minor: 0.25, segments: [48, 24]}\n";
  f << "nodes:\n  - {name: floor, shape: plane, material: floor, scale: " << side / 2 + 10 << "}\n";
  return f.str();
}

}  // namespace

std::string scatter_scene(long count, bool spinning, int samples) {
  const double h = side_for(count) / 2;
  std::ostringstream f;
  f << common(count, samples, spinning);
  f << "  - name: tori\n    shape: ring\n    material: check\n    scatter: {count: " << count
    << ", seed: 42, within: [[" << -h << ", 1.25, " << -h << "], [" << h << ", " << 2 * h + 1.25 << ", " << h
    << "]]" << (spinning ? ", spin: 90" : "") << "}\n";
  return f.str();
}

std::string node_scene(long count) {
  const double h = side_for(count) / 2;
  ScatterSpec spec;
  spec.count = count, spec.seed = 42, spec.low = Vec3(-h, 1.25, -h), spec.high = Vec3(h, 2 * h + 1.25, h);
  const InstanceSet set = scatter_instances(spec);
  std::string text = common(count, 4, false);
  char line[256];
  for (std::size_t k = 0; k < set.size(); ++k) {
    const auto& p = set.positions[k];
    const auto& q = set.rotations[k];
    std::snprintf(line, sizeof line,
                  "  - {name: t%zu, shape: ring, material: check, translate: [%.5f, %.5f, %.5f], rotate: "
                  "{quaternion: [%.6f, %.6f, %.6f, %.6f]}}\n",
                  k, p.x, p.y, p.z, q.w, q.x, q.y, q.z);
    text += line;
  }
  return text;
}

std::string temporary_file(const std::string& stem, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("quatray-bench-" + stem + "-" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace quatray::bench
