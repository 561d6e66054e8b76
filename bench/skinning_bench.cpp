// bench --skinning N: the per-frame cost of skin_vertices alone (no Embree), N vertices
// with 4 influences among 16 joints, each method, the median of 50 frames after 5 of
// warm-up, positions and normals written as the renderer writes them.
#include "skinning_bench.hpp"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "geometry/skinning.hpp"

namespace quatray::bench {

namespace {

SkinBinding random_binding(long n, int joints) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.05f, 1.0f);
  SkinBinding b;
  b.influences = 4;
  for (long v = 0; v < n; ++v) {
    b.rest_positions.emplace_back(unit(random), unit(random), unit(random));
    b.rest_normals.push_back(glm::normalize(glm::vec3(unit(random), unit(random), 1.0f)));
    float w[4], sum = 0;
    for (float& x : w) sum += x = positive(random);
    for (int i = 0; i < 4; ++i) {
      b.joints.push_back(static_cast<std::uint16_t>(random() % joints));
      b.weights.push_back(w[i] / sum);
    }
  }
  return b;
}

double median_ms(const SkinBinding& b, const SkinPose& pose, std::vector<glm::vec3>& p,
                 std::vector<glm::vec3>& n) {
  std::vector<double> ms;
  for (int frame = 0; frame < 55; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    skin_vertices(b, pose, p.data(), n.data());
    const double t =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (frame >= 5) ms.push_back(t);
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int run_skinning(long vertices) {
  constexpr int kJoints = 16;
  const SkinBinding b = random_binding(vertices, kJoints);
  std::vector<Mat4> world_from_bind;
  for (int j = 0; j < kJoints; ++j) {
    const Quat q = quat_from_axis_angle(Vec3(1, 2, 3), 0.2 * j);
    Mat4 m = glm::mat4_cast(q);
    m[3] = glm::dvec4(0.1 * j, 0.0, -0.05 * j, 1.0);
    world_from_bind.push_back(m);
  }
  std::vector<glm::vec3> p(b.size()), n(b.size());
  std::printf("skinning %ld vertices, 4 influences, %d joints, %d cores: median of 50 frames\n",
              vertices, kJoints, tbb::info::default_concurrency());
  for (SkinMethod method : {SkinMethod::Linear, SkinMethod::DualQuaternion}) {
    SkinPose pose;
    set_skin_pose(pose, method, world_from_bind, Mat4(1.0));
    std::printf("  %-16s %.2f ms a frame\n",
                method == SkinMethod::Linear ? "linear" : "dual_quaternion",
                median_ms(b, pose, p, n));
  }
  return 0;
}

}  // namespace quatray::bench
