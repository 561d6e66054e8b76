#pragma once
// Rotation mathematics for quatray: unit quaternions and the other forms a
// scene may use (axis-angle, Euler angles, rotation matrices).
//
// Depends on GLM only. Conventions, stated once for the whole project:
// - Quaternions are Hamilton's: q = w + x i + y j + z k, with i² = j² = k² = ijk = −1.
// - Files and printed output are scalar first, [w, x, y, z]. GLM stores x, y, z, w
//   but its constructor is Quat(w, x, y, z): always go through quat_wxyz()/wxyz().
// - A unit q rotates v to q v q⁻¹. "A, then B" is q_B q_A (see then()).
// - Angles are radians everywhere inside; degrees only in files and printed output.
// - Matrices act on column vectors (v ↦ M v). GLM indexes m[column][row].
// - Embree's quaternion order (r, i, j, k) is also scalar first.

#include <array>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatray {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

constexpr double kPi = 3.14159265358979323846;

constexpr double radians_from_degrees(double degrees) {
  return degrees * (kPi / 180.0);
}
constexpr double degrees_from_radians(double radians) {
  return radians * (180.0 / kPi);
}

/// The quaternion w + x i + y j + z k (scalar first, unlike GLM's storage).
inline Quat quat_wxyz(double w, double x, double y, double z) {
  return Quat(w, x, y, z);
}
/// Components scalar first: {w, x, y, z}.
inline std::array<double, 4> wxyz(const Quat& q) {
  return {q.w, q.x, q.y, q.z};
}

/// v / |v| for any finite non-zero v, without overflow or underflow: v is divided by
/// its largest |component| first, so [1e200, 0, 0] and [0, 0, 1e-200] give unit vectors
/// as [1, 0, 0] does (glm::normalize squares them to infinity or zero).
Vec3 unit_vector(const Vec3& v);
/// q / |q| for any finite non-zero q, likewise.
Quat unit_quaternion(const Quat& q);
/// True only when every component is exactly zero: the one vector with no direction.
inline bool is_zero(const Vec3& v) {
  return v.x == 0 && v.y == 0 && v.z == 0;
}
inline bool is_zero(const Quat& q) {
  return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0;
}

/// cos(θ/2) + u sin(θ/2) for u = unit_vector(axis); the axis must be non-zero.
Quat quat_from_axis_angle(const Vec3& axis, double radians);

/// "Rotate by first, then by second": second · first.
inline Quat then(const Quat& first, const Quat& second) {
  return second * first;
}

/// q v q⁻¹ computed with Hamilton products (valid for any non-zero q).
Vec3 sandwich(const Quat& q, const Vec3& v);

/// Rotation angle in [0, 2π] and unit axis of a unit quaternion, read off q itself
/// (so q and −q give angles θ and 2π − θ about opposite axes). The identity gives
/// angle 0 about +Z.
struct AxisAngle {
  Vec3 axis;
  double radians;
};
AxisAngle axis_angle(const Quat& q);

/// The 3x3 rotation matrix of a unit quaternion (acts on column vectors).
Mat3 rotation_matrix(const Quat& q);

/// A 3x3 matrix from its rows, as scenes write it.
Mat3 mat3_from_rows(const std::array<std::array<double, 3>, 3>& rows);

/// Why a matrix is not a proper rotation, or nothing if it is one within tolerance
/// (orthonormal columns and determinant +1).
std::optional<std::string_view> rotation_matrix_problem(const Mat3& m, double tolerance = 1e-4);

/// The unit quaternion (w ≥ 0) of a proper rotation matrix.
Quat quat_from_rotation_matrix(const Mat3& m);

/// The six orders of three turns about the fixed (parent) axes X, Y and Z.
/// The name lists the turns in the order they are applied: XYZ is X, then Y, then Z.
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };
std::optional<EulerOrder> euler_order_from_name(std::string_view name);
std::string_view euler_order_name(EulerOrder order);

/// Turns by angles.x about X, angles.y about Y and angles.z about Z (radians), applied in
/// the given order about fixed axes: XYZ gives q_Z q_Y q_X.
Quat quat_from_euler(const Vec3& radians, EulerOrder order);
/// The inverse of quat_from_euler: angles (radians) about X, Y and Z with
/// quat_from_euler(angles, order) = ±q. The middle turn lies in [−π/2, π/2], the
/// others in [−π, π]; at gimbal lock (middle turn ±π/2) the last turn is 0.
Vec3 euler_from_quat(const Quat& q, EulerOrder order);

/// The 4x4 real matrix of left multiplication by q = s + a i + b j + c k:
/// [[s,−a,−b,−c],[a,s,−c,b],[b,c,s,−a],[c,−b,a,s]] acting on [w, x, y, z] columns
/// (returned in GLM's column-major layout).
Mat4 left_multiplication_matrix(const Quat& q);

/// q or −q, whichever has w ≥ 0 (the same rotation).
Quat canonical(const Quat& q);

}  // namespace quatray
