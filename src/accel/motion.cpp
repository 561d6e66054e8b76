// Motion blur that follows the arc: time steps of quaternion decompositions.
//
// Embree interpolates a quaternion decomposition p' = T · R · (U · p + shift) step
// by step: T, U and shift linearly, R by slerp along the shorter way. A point
// swinging round a pivot must therefore not put its lever arm into T (which would
// cut the chord): each instance is decomposed about a pivot c that stays (nearly)
// still during the shutter, M p = M c + R U (p − c), so T = M c barely moves and the
// swing lives in R. Candidate pivots are the instance's own origin and the world
// origins of its node and the node's ancestors; the stillest wins. Steps are spaced
// so that no moving instance turns more than kMaxStepDegrees between two of them,
// which also keeps every step far below Embree's 180° limit. All steps use the
// quaternion form: Embree must not mix it with matrices.
#include <chrono>
#include <cmath>

#include "accel/instances.hpp"

namespace quatray {

namespace {

constexpr double kMaxStepDegrees = 10.0;
constexpr unsigned kMaxTimeSteps = 65;
constexpr int kProbeSteps = 8;

double rotation_angle(const Quat& a, const Quat& b) {
  const Quat d = glm::inverse(a) * b;
  return 2 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w));
}

RTCQuaternionDecomposition decomposition(const Mat4& m, const Vec3& pivot, Quat& previous,
                                         bool first) {
  RotationScaleSplit split = split_rotation_scale(Mat3(m));
  // Consecutive steps agree in sign, so Embree's shorter-way slerp is the motion's way.
  if (!first && glm::dot(previous, split.rotation) < 0) split.rotation = -split.rotation;
  previous = split.rotation;
  const Vec3 shift = -(split.upper * pivot);
  const Vec3 t = transform_point(m, pivot);
  const Mat3& u = split.upper;
  RTCQuaternionDecomposition qd;
  rtcInitQuaternionDecomposition(&qd);
  rtcQuaternionDecompositionSetScale(&qd, float(u[0][0]), float(u[1][1]), float(u[2][2]));
  rtcQuaternionDecompositionSetSkew(&qd, float(u[1][0]), float(u[2][0]), float(u[2][1]));
  rtcQuaternionDecompositionSetShift(&qd, float(shift.x), float(shift.y), float(shift.z));
  rtcQuaternionDecompositionSetQuaternion(&qd, float(split.rotation.w), float(split.rotation.x),
                                          float(split.rotation.y), float(split.rotation.z));
  rtcQuaternionDecompositionSetTranslation(&qd, float(t.x), float(t.y), float(t.z));
  return qd;
}

}  // namespace

void InstancedScene::update_shutter(double open, double close) {
  const auto start = std::chrono::steady_clock::now();
  // posed_ is the scene at the opening.
  const auto posed_at = [&](double t) { return t == open ? posed_ : pose(scene_, t); };
  // How far does the fastest moving instance, or skin joint, turn during the shutter?
  std::vector<int> joints;
  for (const SkinnedShape& skin : skins_)
    for (int j : scene_.skins[scene_.nodes[skin.node()].skin].joints) joints.push_back(j);
  std::vector<double> travelled(moving_.size() + joints.size(), 0.0);
  std::vector<PosedNode> previous = posed_at(open);
  for (int k = 1; k <= kProbeSteps; ++k) {
    const double t0 = open + (close - open) * (k - 1) / kProbeSteps;
    const double t1 = open + (close - open) * k / kProbeSteps;
    std::vector<PosedNode> now = posed_at(t1);
    for (std::size_t m = 0; m < moving_.size(); ++m) {
      const InstanceInfo& info = instances_[moving_[m]];
      travelled[m] +=
          rotation_angle(world_rotation(info, previous, t0), world_rotation(info, now, t1));
    }
    for (std::size_t j = 0; j < joints.size(); ++j)
      travelled[moving_.size() + j] +=
          rotation_angle(previous[joints[j]].world_rotation, now[joints[j]].world_rotation);
    previous = std::move(now);
  }
  double most = 0;
  for (double a : travelled) most = std::max(most, a);
  const unsigned steps = std::min<unsigned>(
      kMaxTimeSteps, 2 + static_cast<unsigned>(degrees_from_radians(most) / kMaxStepDegrees));
  std::vector<double> times;
  std::vector<std::vector<PosedNode>> poses;
  for (unsigned k = 0; k < steps; ++k) {
    times.push_back(open + (close - open) * k / (steps - 1));
    poses.push_back(posed_at(times.back()));
  }
  // Skins first: the top level's commit needs its prototypes committed.
  if (!skins_.empty()) deform_skins(poses);
  for (unsigned id : moving_) set_motion_steps(id, poses, times);
  times_.transforms =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  time_steps_ = steps;
  commit_top_level();
}

void InstancedScene::set_motion_steps(unsigned id, const std::vector<std::vector<PosedNode>>& poses,
                                      const std::vector<double>& times) {
  InstanceInfo& info = instances_[id];
  // Embree interpolates between the steps and inverts the result at the ray's time:
  // an instance that is zero-size at some step is not drawn during this shutter.
  std::vector<Mat4> steps;
  bool drawn = true;
  for (unsigned k = 0; k < times.size(); ++k) {
    steps.push_back(world_from_local(info, poses[k], times[k]));
    drawn = traceable(info, steps.back(), times[k]) && drawn;
  }
  set_hidden(id, !drawn);
  if (!drawn) return;
  const Mat4& first = steps.front();
  const Mat4& last = steps.back();
  info.world_from_local = glm::mat4x3(glm::mat4(first));
  // The pivot: of the instance's origin and its node's and ancestors' origins (at the
  // opening), the one the instance's own motion displaces least.
  const Mat4 first_inverse = glm::inverse(first);
  Vec3 pivot(0.0);
  double best = glm::length(Vec3(last[3]) - Vec3(first[3]));
  for (int n = info.node; n >= 0; n = scene_.nodes[n].parent) {
    const Vec3 local = transform_point(first_inverse, Vec3(poses.front()[n].world_from_local[3]));
    const double moved = glm::length(transform_point(last, local) - transform_point(first, local));
    if (moved < best - 1e-12) best = moved, pivot = local;
  }
  RTCGeometry g = rtcGetGeometry(top_, id);
  rtcSetGeometryTimeStepCount(g, static_cast<unsigned>(times.size()));
  Quat previous(1, 0, 0, 0);
  for (unsigned k = 0; k < times.size(); ++k) {
    const RTCQuaternionDecomposition qd = decomposition(steps[k], pivot, previous, k == 0);
    rtcSetGeometryTransformQuaternion(g, k, &qd);
  }
  rtcCommitGeometry(g);
  info.stepped = true;
}

glm::mat4x3 InstancedScene::frame_at(unsigned id, float time) const {
  glm::mat4x3 m;
  rtcGetGeometryTransform(rtcGetGeometry(top_, id), time, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR,
                          &m[0][0]);
  return m;
}

}  // namespace quatray
