#include "geometry/skinning.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "scene/skin_weights.hpp"

namespace quatray {

namespace {

/// Vertices per task: enough to amortise TBB's scheduling, few enough to balance.
constexpr std::size_t kGrain = 2048;

glm::vec3 rotated(const glm::quat& q, const glm::vec3& v) {
  // v + 2 q.xyz × (q.xyz × v + w v): a unit quaternion's sandwich without a matrix.
  const glm::vec3 u(q.x, q.y, q.z);
  return v + 2.0f * glm::cross(u, glm::cross(u, v) + q.w * v);
}

/// n made unit; where blending cancelled it (a waist collapsed by LBS), `fallback`.
glm::vec3 unit_or(const glm::vec3& n, const glm::vec3& fallback) {
  const float length = glm::length(n);
  return length > 1e-12f ? n / length : fallback;
}

/// The sandwich of a unit dual quaternion applied to a point: R p + 2 (w_r d − w_d r + r × d),
/// r and d the real and dual parts' vectors (Kavan et al. 2007, algorithm 1).
glm::vec3 applied(const DualQuat& q, const glm::vec3& p) {
  const glm::vec3 r(q.real.x, q.real.y, q.real.z), d(q.dual.x, q.dual.y, q.dual.z);
  return rotated(q.real, p) + 2.0f * (q.real.w * d - q.dual.w * r + glm::cross(r, d));
}

void skin_linear(const SkinBinding& b, const SkinPose& pose, std::size_t v, glm::vec3* positions,
                 glm::vec3* normals) {
  const int k = b.influences;
  const std::uint16_t* joint = &b.joints[v * k];
  const float* weight = &b.weights[v * k];
  glm::mat4x3 m = weight[0] * pose.local_from_bind[joint[0]];
  for (int i = 1; i < k; ++i) m += weight[i] * pose.local_from_bind[joint[i]];
  positions[v] = m * glm::vec4(b.rest_positions[v], 1.0f);
  if (!normals) return;
  glm::mat3 n = weight[0] * pose.normal_from_bind[joint[0]];
  for (int i = 1; i < k; ++i) n += weight[i] * pose.normal_from_bind[joint[i]];
  normals[v] = unit_or(n * b.rest_normals[v], b.rest_normals[v]);
}

void skin_dual_quaternion(const SkinBinding& b, const SkinPose& pose, std::size_t v,
                          glm::vec3* positions, glm::vec3* normals) {
  const int k = b.influences;
  const std::uint16_t* joint = &b.joints[v * k];
  const float* weight = &b.weights[v * k];
  const glm::quat first = pose.rigid[joint[0]].real;
  glm::vec4 real(0.0f), dual(0.0f);
  for (int i = 0; i < k; ++i) {
    const DualQuat& q = pose.rigid[joint[i]];
    // q and −q are the same motion: blend each on the first influence's side.
    const float w = glm::dot(q.real, first) < 0 ? -weight[i] : weight[i];
    real += w * glm::vec4(q.real.x, q.real.y, q.real.z, q.real.w);
    dual += w * glm::vec4(q.dual.x, q.dual.y, q.dual.z, q.dual.w);
  }
  const float inverse_norm = 1.0f / glm::length(real);
  DualQuat blended;
  blended.real = glm::quat(real.w, real.x, real.y, real.z) * inverse_norm;
  blended.dual = glm::quat(dual.w, dual.x, dual.y, dual.z) * inverse_norm;
  glm::vec3 p = b.rest_positions[v];
  glm::vec3 n = normals ? b.rest_normals[v] : glm::vec3(0.0f);
  if (pose.stretched) {  // Kavan et al.: the non-rigid parts first, blended linearly
    glm::mat3 u = weight[0] * pose.stretch[joint[0]];
    glm::mat3 un = weight[0] * pose.stretch_normals[joint[0]];
    for (int i = 1; i < k; ++i) {
      u += weight[i] * pose.stretch[joint[i]];
      un += weight[i] * pose.stretch_normals[joint[i]];
    }
    p = u * p;
    n = un * n;
  }
  positions[v] = pose.local_from_world * glm::vec4(applied(blended, p), 1.0f);
  if (normals)
    normals[v] =
        unit_or(pose.local_normals_from_world * rotated(blended.real, n), b.rest_normals[v]);
}

}  // namespace

SkinBinding bind_to_chain(const TriangleMesh& mesh, const Mat4& world_from_mesh,
                          const std::vector<Vec3>& joint_origins, double blend) {
  SkinBinding b;
  b.influences = joint_origins.size() > 1 ? 2 : 1;
  const std::size_t n = mesh.positions.size();
  b.joints.resize(n * b.influences);
  b.weights.resize(n * b.influences);
  b.rest_positions.resize(n);
  const Mat3 normal_matrix = glm::transpose(glm::inverse(Mat3(world_from_mesh)));
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3 p = transform_point(world_from_mesh, Vec3(mesh.positions[v]));
    b.rest_positions[v] = glm::vec3(p);
    const ChainWeights w = chain_weights(joint_origins, blend, p);
    for (int i = 0; i < b.influences; ++i) {
      // A single joint of weight 1 repeats itself with weight 0: one loop for all.
      b.joints[v * b.influences + i] = static_cast<std::uint16_t>(w.joint[i < w.count ? i : 0]);
      b.weights[v * b.influences + i] = static_cast<float>(i < w.count ? w.weight[i] : 0.0);
    }
  }
  if (mesh.normals.size() == n) {
    b.rest_normals.resize(n);
    for (std::size_t v = 0; v < n; ++v)
      b.rest_normals[v] = glm::vec3(glm::normalize(normal_matrix * Vec3(mesh.normals[v])));
  }
  return b;
}

DualQuat dual_quat_of(const Quat& rotation, const Vec3& translation) {
  const Quat real = glm::normalize(rotation);
  const Quat dual = 0.5 * (Quat(0.0, translation.x, translation.y, translation.z) * real);
  return {glm::quat(real), glm::quat(dual)};
}

void set_skin_pose(SkinPose& pose, SkinMethod method, const std::vector<Mat4>& world_from_bind,
                   const Mat4& world_from_local) {
  pose.method = method;
  const std::size_t n = world_from_bind.size();
  const Mat4 local_from_world = glm::inverse(world_from_local);
  if (method == SkinMethod::Linear) {
    pose.local_from_bind.resize(n);
    pose.normal_from_bind.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const Mat4 m = local_from_world * world_from_bind[j];
      pose.local_from_bind[j] = glm::mat4x3(glm::mat4(m));
      pose.normal_from_bind[j] = glm::mat3(glm::transpose(glm::inverse(Mat3(m))));
    }
    return;
  }
  pose.rigid.resize(n);
  pose.stretch.resize(n);
  pose.stretch_normals.resize(n);
  pose.stretched = false;
  for (std::size_t j = 0; j < n; ++j) {
    const Mat4& m = world_from_bind[j];
    const RotationScaleSplit split = split_rotation_scale(Mat3(m));
    pose.rigid[j] = dual_quat_of(split.rotation, Vec3(m[3]));
    pose.stretch[j] = glm::mat3(split.upper);
    pose.stretch_normals[j] = glm::mat3(glm::transpose(glm::inverse(split.upper)));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (std::abs(split.upper[c][r] - (c == r ? 1.0 : 0.0)) > 1e-6) pose.stretched = true;
  }
  pose.local_from_world = glm::mat4x3(glm::mat4(local_from_world));
  pose.local_normals_from_world = glm::mat3(glm::transpose(Mat3(world_from_local)));
}

void skin_vertices(const SkinBinding& binding, const SkinPose& pose, glm::vec3* positions,
                   glm::vec3* normals) {
  if (binding.rest_normals.size() != binding.size()) normals = nullptr;
  const bool linear = pose.method == SkinMethod::Linear;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, binding.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t v = range.begin(); v < range.end(); ++v) {
                        if (linear)
                          skin_linear(binding, pose, v, positions, normals);
                        else
                          skin_dual_quaternion(binding, pose, v, positions, normals);
                      }
                    });
}

}  // namespace quatray
