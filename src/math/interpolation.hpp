#pragma once
// Interpolating rotations between keyframes, the right ways (slerp, squad, nlerp,
// step) and, for teaching, the wrong ones (component-wise Euler angles, entry-wise
// matrices). Keys are unit quaternions at strictly increasing times.

#include <optional>
#include <vector>

#include "math/rotation.hpp"

namespace quatray {

enum class Interpolation { Slerp, Squad, Nlerp, Step, Euler, Matrix };
enum class Ease { Linear, Smooth };

struct RotationKey {
  double time = 0;                ///< seconds
  Quat rotation{1, 0, 0, 0};      ///< unit
  std::optional<Vec3> euler_xyz;  ///< radians, when the file wrote XYZ Euler angles
};

struct VectorKey {
  double time = 0;
  Vec3 value{0.0};
};

/// A rotation sampled from keys: the 3x3 matrix that moves the object (a rotation,
/// except under Interpolation::Matrix) and the nearest unit quaternion.
struct RotationSample {
  Quat rotation{1, 0, 0, 0};
  Mat3 matrix{1.0};
};

/// Where t falls among key times: segment i (between keys i and i+1) at local
/// parameter u in [0, 1], eased. Before the first key: (0, 0); after the last: (n−1, 0).
struct KeySpan {
  std::size_t index = 0;
  double u = 0;
};
KeySpan key_span(const std::vector<double>& times, double t, Ease ease);

/// Spherical linear interpolation along the shorter arc: constant angular speed.
Quat slerp_shorter(const Quat& a, const Quat& b, double u);
/// Normalised linear interpolation along the shorter arc.
Quat nlerp_shorter(const Quat& a, const Quat& b, double u);

/// The rotation vector's half: log of a unit quaternion, u·θ/2 for q = cos(θ/2) + u sin(θ/2).
Vec3 log_unit(const Quat& q);
/// exp of a pure quaternion (0, v): cos|v| + v̂ sin|v|. (glm::exp drops a real part.)
Quat exp_pure(const Vec3& v);

/// XYZ Euler angles (q = q_Z q_Y q_X), radians; in gimbal lock Z is taken as 0.
Vec3 euler_xyz_from_quat(const Quat& q);

/// The rotation at time t. Keys must be non-empty with strictly increasing times.
/// One property animated by a glTF sampler, with glTF 2.0's semantics: before the
/// first key the first value holds, after the last the last; STEP holds each key;
/// LINEAR lerps vectors and slerps rotations (shorter arc); CUBICSPLINE is the cubic
/// Hermite spline through the values, with each key's in- and out-tangents scaled by
/// the length of the key interval, and rotations normalised afterwards.
struct SampledTrack {
  enum class Mode { Step, Linear, CubicSpline } mode = Mode::Linear;
  std::vector<double> times;            ///< seconds, increasing
  std::vector<glm::dvec4> values;       ///< xyz (w unused), or a quaternion as (x, y, z, w)
  std::vector<glm::dvec4> in_tangents;  ///< CubicSpline only, like values
  std::vector<glm::dvec4> out_tangents;
};
glm::dvec3 sample_track_vector(const SampledTrack& track, double t);
Quat sample_track_rotation(const SampledTrack& track, double t);

/// With shorter_arc false, slerp, nlerp and squad follow the keys' quaternions as
/// written: from q towards −q' (the same orientation as q') they turn the long way.
RotationSample sample_rotation(const std::vector<RotationKey>& keys, double t, Interpolation method,
                               Ease ease, bool shorter_arc = true);
/// A translation or scale at time t (linear between keys, eased).
Vec3 sample_vector(const std::vector<VectorKey>& keys, double t, Ease ease);

}  // namespace quatray
