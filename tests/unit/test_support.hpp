#pragma once
// Helpers shared by the unit tests: approximate comparison of quaternions and vectors,
// seeded random rotations, and scenes written to temporary files.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "math/transform.hpp"

namespace quatray::test {

inline bool near(const Vec3& a, const Vec3& b, double eps = 1e-12) {
  return glm::length(a - b) <= eps;
}

inline bool near(const Quat& a, const Quat& b, double eps = 1e-12) {
  return std::abs(a.w - b.w) <= eps && std::abs(a.x - b.x) <= eps && std::abs(a.y - b.y) <= eps &&
         std::abs(a.z - b.z) <= eps;
}

/// Equal as rotations: q or −q.
inline bool same_rotation(const Quat& a, const Quat& b, double eps = 1e-9) {
  return near(a, b, eps) || near(a, -b, eps);
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do v = Vec3(n(rng), n(rng), n(rng));
  while (glm::length(v) < 1e-6);
  return glm::normalize(v);
}

inline Quat random_quat(std::mt19937_64& rng, double scale = 3.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return quat_wxyz(u(rng), u(rng), u(rng), u(rng));
}

/// A folder of its own under the system's temporary folder, removed at the end.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("quatray-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

}  // namespace quatray::test
