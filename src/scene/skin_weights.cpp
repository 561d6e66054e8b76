#include "scene/skin_weights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quatray {

double chain_parameter(const std::vector<Vec3>& origins, const Vec3& p) {
  const std::size_t bones = origins.size() < 2 ? 0 : origins.size() - 1;
  double best_distance2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0, start = 0.0;
  for (std::size_t k = 0; k < bones; ++k) {
    const Vec3 a = origins[k], d = origins[k + 1] - a;
    const double length2 = glm::dot(d, d), length = std::sqrt(length2);
    const double t_free = glm::dot(p - a, d) / length2;
    // The parameter runs on past the chain's ends only on its first and last bones.
    const double t = std::clamp(t_free, k == 0 ? -std::numeric_limits<double>::infinity() : 0.0,
                                k + 1 == bones ? std::numeric_limits<double>::infinity() : 1.0);
    const Vec3 nearest = a + std::clamp(t, 0.0, 1.0) * d;
    const double distance2 = glm::dot(p - nearest, p - nearest);
    if (distance2 < best_distance2) {
      best_distance2 = distance2;
      best_s = start + t * length;
    }
    start += length;
  }
  return best_s;
}

ChainWeights chain_weights(const std::vector<Vec3>& origins, double blend, const Vec3& p) {
  const double s = chain_parameter(origins, p);
  ChainWeights w;
  const std::size_t n = origins.size();
  if (n < 2 || s < 0) return w;    // one joint, or before the first: joint 0
  std::vector<double> at(n, 0.0);  // s_j: the arc length at joint j
  for (std::size_t j = 1; j < n; ++j) at[j] = at[j - 1] + glm::distance(origins[j - 1], origins[j]);
  if (s > at[n - 1]) {
    w.joint[0] = static_cast<int>(n - 1);
    return w;
  }
  // Bone k holds s; the last bone keeps its end point.
  std::size_t k = 0;
  while (k + 2 < n && s >= at[k + 1]) ++k;
  w.joint[0] = static_cast<int>(k);
  // The blend region of the inner joint nearest s: joint k (from below) or k + 1 (above).
  for (std::size_t j : {k, k + 1}) {
    if (j < 1 || j + 1 >= n) continue;
    const double shorter = std::min(at[j] - at[j - 1], at[j + 1] - at[j]);
    const double h = blend * shorter / 2;
    if (h <= 0 || s < at[j] - h || s > at[j] + h) continue;
    const double toward_j = (s - (at[j] - h)) / (2 * h);
    w.joint = {static_cast<int>(j - 1), static_cast<int>(j)};
    w.weight = {1.0 - toward_j, toward_j};
    w.count = 2;
    return w;
  }
  return w;
}

}  // namespace quatray
