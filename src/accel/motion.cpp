// Motion blur that follows the arc: time steps of quaternion decompositions.
//
// Embree interpolates a quaternion decomposition p' = T · R · (U · p + shift) step
// by step: T, U and shift linearly, R by slerp along the shorter way. A point
// swinging round a pivot must therefore not put its lever arm into T (which would
// cut the chord): each instance is decomposed about a pivot c that stays (nearly)
// still during the shutter, M p = M c + R U (p − c), so T = M c barely moves and the
// swing lives in R. Candidate pivots are the world origins of the instance's own
// node and its ancestors; the stillest wins. Steps are spaced so that no moving
// instance turns more than kMaxStepDegrees between two of them, which also keeps
// every step far below Embree's 180° limit. All steps use the quaternion form:
// Embree must not mix it with matrices.
#include <cmath>
#include <limits>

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

}  // namespace

void InstancedScene::update_shutter(const std::function<std::vector<PosedNode>(double)>& posed_at,
                                    double open, double close) {
  // How far does the fastest moving instance turn during the shutter?
  std::vector<double> travelled(moving_.size(), 0.0);
  std::vector<PosedNode> previous = posed_at(open);
  for (int k = 1; k <= kProbeSteps; ++k) {
    std::vector<PosedNode> now = posed_at(open + (close - open) * k / kProbeSteps);
    for (std::size_t m = 0; m < moving_.size(); ++m) {
      const int node = instances_[moving_[m]].node;
      travelled[m] += rotation_angle(previous[node].world_rotation, now[node].world_rotation);
    }
    previous = std::move(now);
  }
  double most = 0;
  for (double a : travelled) most = std::max(most, a);
  const unsigned steps = std::min<unsigned>(
      kMaxTimeSteps, 2 + static_cast<unsigned>(degrees_from_radians(most) / kMaxStepDegrees));

  std::vector<std::vector<PosedNode>> poses;
  for (unsigned k = 0; k < steps; ++k)
    poses.push_back(posed_at(open + (close - open) * k / (steps - 1)));
  const std::vector<PosedNode>& last = poses.back();

  for (unsigned id : moving_) {
    InstanceInfo& info = instances_[id];
    info.frame = frame_of(poses[0][info.node].world_from_local);
    // The pivot: the world origin (at the opening) of this node or an ancestor that
    // the instance's own motion displaces least.
    const Mat4 first = poses[0][info.node].world_from_local;
    const Mat4 first_inverse = glm::inverse(first);
    const Mat4 final = last[info.node].world_from_local;
    Vec3 pivot(0.0);
    double best = std::numeric_limits<double>::infinity();
    for (int n = info.node; n >= 0; n = node_parents_[n]) {
      const Vec3 local = transform_point(first_inverse, Vec3(poses[0][n].world_from_local[3]));
      const double moved =
          glm::length(transform_point(final, local) - transform_point(first, local));
      if (moved < best - 1e-12) best = moved, pivot = local;
    }
    RTCGeometry g = rtcGetGeometry(top_, id);
    rtcSetGeometryTimeStepCount(g, steps);
    Quat previous_rotation(1, 0, 0, 0);
    for (unsigned k = 0; k < steps; ++k) {
      const Mat4& m = poses[k][info.node].world_from_local;
      RotationScaleSplit split = split_rotation_scale(Mat3(m));
      // Consecutive steps agree in sign, so Embree's shorter-way slerp is the motion's way.
      if (k > 0 && glm::dot(previous_rotation, split.rotation) < 0)
        split.rotation = -split.rotation;
      previous_rotation = split.rotation;
      const Vec3 shift = -(split.upper * pivot);
      const Vec3 t = transform_point(m, pivot);
      RTCQuaternionDecomposition qd;
      rtcInitQuaternionDecomposition(&qd);
      rtcQuaternionDecompositionSetScale(&qd, float(split.upper[0][0]), float(split.upper[1][1]),
                                         float(split.upper[2][2]));
      rtcQuaternionDecompositionSetSkew(&qd, float(split.upper[1][0]), float(split.upper[2][0]),
                                        float(split.upper[2][1]));
      rtcQuaternionDecompositionSetShift(&qd, float(shift.x), float(shift.y), float(shift.z));
      rtcQuaternionDecompositionSetQuaternion(&qd, float(split.rotation.w), float(split.rotation.x),
                                              float(split.rotation.y), float(split.rotation.z));
      rtcQuaternionDecompositionSetTranslation(&qd, float(t.x), float(t.y), float(t.z));
      rtcSetGeometryTransformQuaternion(g, k, &qd);
    }
    rtcCommitGeometry(g);
    info.stepped = true;
  }
  time_steps_ = steps;
  commit_top_level();
}

InstanceFrame InstancedScene::frame_at(unsigned id, float time) const {
  float xfm[12];
  rtcGetGeometryTransform(rtcGetGeometry(top_, id), time, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  Mat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = xfm[3 * c + r];
  return frame_of(m);
}

}  // namespace quatray
