#include "math/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace quatray {

Vec3 unit_vector(const Vec3& v) {
  const Vec3 scaled = v / std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return scaled / glm::length(scaled);
}

Quat unit_quaternion(const Quat& q) {
  const Quat scaled = q / std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  return scaled / glm::length(scaled);
}

Quat quat_from_axis_angle(const Vec3& axis, double radians) {
  const Vec3 u = unit_vector(axis);
  const double half = 0.5 * radians;
  const double s = std::sin(half);
  return quat_wxyz(std::cos(half), u.x * s, u.y * s, u.z * s);
}

Vec3 sandwich(const Quat& q, const Vec3& v) {
  const Quat pure = quat_wxyz(0.0, v.x, v.y, v.z);
  const Quat r = q * pure * glm::inverse(q);
  return {r.x, r.y, r.z};
}

AxisAngle axis_angle(const Quat& q) {
  const Vec3 v(q.x, q.y, q.z);
  const double sin_half = glm::length(v);
  if (sin_half == 0.0) return {Vec3(0, 0, 1), 0.0};
  // atan2 stays accurate near 0 and π, where acos(w) loses digits.
  return {v / sin_half, 2.0 * std::atan2(sin_half, q.w)};
}

Mat3 rotation_matrix(const Quat& q) {
  return glm::mat3_cast(q);
}

Mat3 mat3_from_rows(const std::array<std::array<double, 3>, 3>& rows) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
  return m;
}

std::optional<std::string_view> rotation_matrix_problem(const Mat3& m, double tolerance) {
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const double expected = a == b ? 1.0 : 0.0;
      if (!(std::abs(glm::dot(m[a], m[b]) - expected) <= tolerance))
        return "its columns are not orthonormal";
    }
  }
  if (glm::determinant(m) < 0.0) return "its determinant is -1 (a reflection)";
  return std::nullopt;
}

Quat quat_from_rotation_matrix(const Mat3& m) {
  return canonical(glm::normalize(glm::quat_cast(m)));
}

namespace {
struct EulerName {
  EulerOrder order;
  std::string_view name;
};
constexpr EulerName kEulerNames[] = {
    {EulerOrder::XYZ, "XYZ"}, {EulerOrder::XZY, "XZY"}, {EulerOrder::YXZ, "YXZ"},
    {EulerOrder::YZX, "YZX"}, {EulerOrder::ZXY, "ZXY"}, {EulerOrder::ZYX, "ZYX"},
};
}  // namespace

std::optional<EulerOrder> euler_order_from_name(std::string_view name) {
  for (const auto& e : kEulerNames)
    if (e.name == name) return e.order;
  return std::nullopt;
}

std::string_view euler_order_name(EulerOrder order) {
  for (const auto& e : kEulerNames)
    if (e.order == order) return e.name;
  return "?";
}

Quat quat_from_euler(const Vec3& radians, EulerOrder order) {
  const std::string_view name = euler_order_name(order);
  Quat q(1, 0, 0, 0);
  for (char axis_name : name) {
    const int axis = axis_name - 'X';
    Vec3 unit(0.0);
    unit[axis] = 1.0;
    q = then(q, quat_from_axis_angle(unit, radians[axis]));
  }
  return q;
}

Vec3 euler_from_quat(const Quat& q, EulerOrder order) {
  // R = R_k R_j R_i for the turns i, j, k in the order applied (fixed axes). With s the
  // parity of (i, j, k), row k of R is [.., -s sin θj, ..] at column i, and rows j, k
  // and columns i give θi and θk (Shoemake, "Euler angle conversion", Graphics Gems IV).
  const std::string_view name = euler_order_name(order);
  const int i = name[0] - 'X', j = name[1] - 'X', k = name[2] - 'X';
  const double s = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
  const Mat3 m = rotation_matrix(unit_quaternion(q));
  const auto r = [&](int row, int column) { return m[column][row]; };
  const double cos_j = std::hypot(r(k, j), r(k, k));
  Vec3 angles(0.0);
  angles[j] = std::atan2(-s * r(k, i), cos_j);
  if (cos_j > 1e-9) {
    angles[i] = std::atan2(s * r(k, j), r(k, k));
    angles[k] = std::atan2(s * r(j, i), r(i, i));
  } else {
    // Gimbal lock: the first and last turns are about the same axis; all of it goes to
    // the first.
    angles[i] = std::atan2(-s * r(j, k), r(j, j));
  }
  return angles;
}

Mat4 left_multiplication_matrix(const Quat& q) {
  const double s = q.w, a = q.x, b = q.y, c = q.z;
  const double rows[4][4] = {{s, -a, -b, -c}, {a, s, -c, b}, {b, c, s, -a}, {c, -b, a, s}};
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) m[col][r] = rows[r][col];
  return m;
}

Quat canonical(const Quat& q) {
  return q.w < 0.0 ? -q : q;
}

}  // namespace quatray
