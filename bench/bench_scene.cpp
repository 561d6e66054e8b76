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

double side_for(long count) {
  return 3.0 * std::cbrt(static_cast<double>(std::max(1L, count)));
}

std::string common(long count, int samples, bool spinning) {
  const double side = side_for(count);
  const double cy = side / 2 + 1, d = 1.1 * side + 4;
  std::ostringstream f;
  f << "output: {width: 1280, height: 720, samples: " << samples << ", max_depth: 0}\n";
  if (spinning) f << "animation: {duration: 10, fps: 24}\n";
  f << "camera: {position: [" << 0.55 * d << ", " << cy + 0.45 * d << ", " << d
    << "], look_at: [0, " << cy << ", 0], fov: 45}\n";
  f << "lights:\n  - {type: directional, direction: [-1, -2, -1.5]}\n";
  f << "  - {type: point, position: [" << side << ", " << 2 * side + 4 << ", " << side
    << "], intensity: " << (side + 4) * (side + 4) << "}\n";
  f << "materials:\n  check: {color: [0.9, 0.5, 0.2], color2: [0.2, 0.3, 0.8], pattern: checker, "
       "scale: 4}\n";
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
    << ", seed: 42, within: [[" << -h << ", 1.25, " << -h << "], [" << h << ", " << 2 * h + 1.25
    << ", " << h << "]]" << (spinning ? ", spin: 90" : "") << "}\n";
  return f.str();
}

std::string node_scene(long count) {
  const double h = side_for(count) / 2;
  ScatterSpec spec;
  spec.count = count, spec.seed = 42, spec.low = Vec3(-h, 1.25, -h),
  spec.high = Vec3(h, 2 * h + 1.25, h);
  const InstanceSet set = scatter_instances(spec);
  std::string text = common(count, 4, false);
  char line[256];
  for (std::size_t k = 0; k < set.size(); ++k) {
    const auto& p = set.positions[k];
    const auto& q = set.rotations[k];
    std::snprintf(
        line, sizeof line,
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

namespace quatray::bench {

namespace {

/// POV-Ray is left-handed: mirroring z (M' = S M S, S = diag(1, 1, −1)) shows the same
/// picture. POV's matrix takes rows = images of the axes (row vectors).
std::string pov_matrix(const glm::vec3& p, const glm::quat& q) {
  glm::mat3 m = glm::mat3_cast(q);
  const glm::mat3 s(1, 0, 0, 0, 1, 0, 0, 0, -1);
  m = s * m * s;
  char text[256];
  std::snprintf(text, sizeof text,
                "matrix <%.6f,%.6f,%.6f, %.6f,%.6f,%.6f, %.6f,%.6f,%.6f, %.5f,%.5f,%.5f>", m[0][0],
                m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2], p.x, p.y,
                -p.z);
  return text;
}

std::string pov_header(long count) {
  const double side = side_for(count), cy = side / 2 + 1, d = 1.1 * side + 4;
  std::ostringstream f;
  f << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light 0 }\n";
  f << "camera { perspective location <" << 0.55 * d << ", " << cy + 0.45 * d << ", " << -d
    << "> look_at <0, " << cy << ", 0> right x*1280/720 angle "
    << 2 * std::atan(std::tan(45.0 * kPi / 360) * 1280 / 720) * 180 / kPi << " }\n";
  f << "light_source { <1, 2, -1.5>*100000 color rgb 1 parallel point_at <0, 0, 0> }\n";
  // fade_distance 1, fade_power 2 attenuates by 2 / (1 + d²): half quatray's intensity / d².
  f << "light_source { <" << side << ", " << 2 * side + 4 << ", " << -side << "> color rgb "
    << (side + 4) * (side + 4) / 2 << " fade_distance 1 fade_power 2 }\n";
  const double floor = 5 * (side / 2 + 10);  // quatray's 10 x 10 plane, scaled
  f << "box { <" << -floor << ", -0.01, " << -floor << ">, <" << floor << ", 0, " << floor
    << "> pigment { color rgb 0.6 } finish { diffuse 0.9 ambient 0.05 } }\n";
  f << "#declare Check = texture { pigment { checker color rgb <0.9, 0.5, 0.2> color rgb <0.2, "
       "0.3, 0.8> scale 0.25 } "
       "finish { diffuse 0.9 ambient 0.05 } }\n";
  return f.str();
}

std::string pov_torus_mesh() {
  // The same tessellation quatray uses: 48 around, 24 across.
  std::ostringstream f;
  const int around = 48, across = 24;
  f << "#declare Ring = mesh2 {\n  vertex_vectors { " << around * across;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < across; ++j) {
      const double phi = 2 * kPi * i / around, theta = 2 * kPi * j / across;
      const double r = 1 + 0.25 * std::cos(theta);
      f << ", <" << r * std::cos(phi) << ", " << 0.25 * std::sin(theta) << ", " << r * std::sin(phi)
        << ">";
    }
  f << " }\n  face_indices { " << 2 * around * across;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < across; ++j) {
      const int a = i * across + j, b = ((i + 1) % around) * across + j;
      const int c = ((i + 1) % around) * across + (j + 1) % across,
                d = i * across + (j + 1) % across;
      f << ", <" << a << "," << b << "," << c << ">, <" << a << "," << c << "," << d << ">";
    }
  f << " }\n}\n";
  return f.str();
}

}  // namespace

int write_instance_files(long count, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const double h = side_for(count) / 2;
  ScatterSpec spec;
  spec.count = count, spec.seed = 42, spec.low = Vec3(-h, 1.25, -h),
  spec.high = Vec3(h, 2 * h + 1.25, h);
  const InstanceSet set = scatter_instances(spec);
  std::ofstream csv(fs::path(dir) / "tori.csv");
  std::ofstream native(fs::path(dir) / "native.pov"), mesh(fs::path(dir) / "mesh.pov");
  csv << "x,y,z,qw,qx,qy,qz\n";
  native << pov_header(count);
  mesh << pov_header(count) << pov_torus_mesh();
  char line[160];
  for (std::size_t k = 0; k < set.size(); ++k) {
    const auto& p = set.positions[k];
    const auto& q = set.rotations[k];
    std::snprintf(line, sizeof line, "%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f\n", p.x, p.y, p.z, q.w,
                  q.x, q.y, q.z);
    csv << line;
    const std::string m = pov_matrix(p, q);
    native << "torus { 1, 0.25 texture { Check } " << m << " }\n";
    mesh << "object { Ring texture { Check } " << m << " }\n";
  }
  std::string scene = scatter_scene(count);
  const auto at = scene.find("  - name: tori");
  scene = scene.substr(0, at) +
          "  - {name: tori, shape: ring, material: check, instances: {file: tori.csv}}\n";
  std::ofstream(fs::path(dir) / "quatray.yaml") << scene;
  return 0;
}

}  // namespace quatray::bench
