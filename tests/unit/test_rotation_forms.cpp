// The rotation forms a scene may use, against each other and against their definitions.
#include "test_support.hpp"

using namespace quatray;
using test::near;
using test::same_rotation;

TEST_CASE("axis-angle is cos(θ/2) + u sin(θ/2), with the axis normalised", "[forms]") {
  const Quat q = quat_from_axis_angle({0, 0, 2}, radians_from_degrees(-90));
  CHECK(near(q, quat_wxyz(std::cos(kPi / 4), 0, 0, -std::sin(kPi / 4)), 1e-15));
  // +X turned −90° about +Z goes to −Y (right-handed).
  CHECK(near(sandwich(q, {1, 0, 0}), Vec3(0, -1, 0), 1e-15));
}

TEST_CASE("axis Z −90°, its quaternion, euler [0, 0, −90] and its matrix agree", "[forms]") {
  const Quat from_axis = quat_from_axis_angle({0, 0, 1}, radians_from_degrees(-90));
  const Quat from_quat = quat_wxyz(std::cos(kPi / 4), 0, 0, -std::sin(kPi / 4));
  const Quat from_euler = quat_from_euler(glm::radians(Vec3(0, 0, -90)), EulerOrder::XYZ);
  // Columns are the images of x, y, z: x → −y, y → x, z → z.
  const Mat3 m = mat3_from_rows({{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
  REQUIRE_FALSE(rotation_matrix_problem(m).has_value());
  const Quat from_matrix = quat_from_rotation_matrix(m);
  CHECK(same_rotation(from_axis, from_quat, 1e-15));
  CHECK(same_rotation(from_axis, from_euler, 1e-15));
  CHECK(same_rotation(from_axis, from_matrix, 1e-15));
  const Mat3 back = rotation_matrix(from_axis);
  for (int c = 0; c < 3; ++c) CHECK(near(back[c], m[c], 1e-15));
}

TEST_CASE("Euler orders name the turns first to last about fixed axes", "[forms]") {
  const Vec3 deg(30, -45, 60);
  const Vec3 rad = glm::radians(deg);
  const Quat qx = quat_from_axis_angle({1, 0, 0}, rad.x);
  const Quat qy = quat_from_axis_angle({0, 1, 0}, rad.y);
  const Quat qz = quat_from_axis_angle({0, 0, 1}, rad.z);
  CHECK(near(quat_from_euler(rad, EulerOrder::XYZ), qz * qy * qx, 1e-15));
  CHECK(near(quat_from_euler(rad, EulerOrder::XZY), qy * qz * qx, 1e-15));
  CHECK(near(quat_from_euler(rad, EulerOrder::YXZ), qz * qx * qy, 1e-15));
  CHECK(near(quat_from_euler(rad, EulerOrder::YZX), qx * qz * qy, 1e-15));
  CHECK(near(quat_from_euler(rad, EulerOrder::ZXY), qy * qx * qz, 1e-15));
  CHECK(near(quat_from_euler(rad, EulerOrder::ZYX), qx * qy * qz, 1e-15));
  // XYZ about fixed axes equals the matrix product Rz Ry Rx.
  const Mat3 m = rotation_matrix(qz) * rotation_matrix(qy) * rotation_matrix(qx);
  const Mat3 e = rotation_matrix(quat_from_euler(rad, EulerOrder::XYZ));
  for (int c = 0; c < 3; ++c) CHECK(near(m[c], e[c], 1e-14));
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
    CHECK(euler_order_name(*euler_order_from_name(name)) == name);
  CHECK_FALSE(euler_order_from_name("XYX").has_value());
}

TEST_CASE("Matrices: rows as written, columns the images of the axes", "[forms]") {
  const Mat3 m = mat3_from_rows({{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}});
  CHECK(m[0][1] == 4);  // column 0, row 1
  CHECK(m[1][0] == 2);
  CHECK(m * Vec3(1, 0, 0) == Vec3(1, 4, 7));
}

TEST_CASE("Matrix to quaternion and back round-trips for random rotations", "[forms][property]") {
  std::mt19937_64 rng(3);
  for (int n = 0; n < 2000; ++n) {
    const Quat q = glm::normalize(test::random_quat(rng));
    const Quat back = quat_from_rotation_matrix(rotation_matrix(q));
    REQUIRE(same_rotation(q, back, 1e-12));
    REQUIRE(back.w >= 0);
  }
}

TEST_CASE("Improper and non-orthonormal matrices are told apart", "[forms]") {
  CHECK_FALSE(rotation_matrix_problem(Mat3(1.0)).has_value());
  const auto reflection =
      rotation_matrix_problem(mat3_from_rows({{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));
  REQUIRE(reflection.has_value());
  CHECK(std::string(*reflection).find("determinant") != std::string::npos);
  CHECK(rotation_matrix_problem(mat3_from_rows({{{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}})).has_value());
  CHECK(
      rotation_matrix_problem(mat3_from_rows({{{1, 0.001, 0}, {0, 1, 0}, {0, 0, 1}}})).has_value());
  CHECK_FALSE(rotation_matrix_problem(mat3_from_rows({{{1, 0.00001, 0}, {0, 1, 0}, {0, 0, 1}}}))
                  .has_value());
}

TEST_CASE("axis_angle reads q itself: −q gives 360° − θ about the opposite axis", "[forms]") {
  const Quat q = quat_from_axis_angle({0, 0, 1}, radians_from_degrees(-90));
  const AxisAngle a = axis_angle(q);
  CHECK(near(a.axis, Vec3(0, 0, -1), 1e-15));
  CHECK(degrees_from_radians(a.radians) == Approx(90));
  const AxisAngle b = axis_angle(-q);
  CHECK(near(b.axis, Vec3(0, 0, 1), 1e-15));
  CHECK(degrees_from_radians(b.radians) == Approx(270));
  const AxisAngle identity = axis_angle(quat_wxyz(1, 0, 0, 0));
  CHECK(identity.radians == 0);
  CHECK(near(identity.axis, Vec3(0, 0, 1)));
}

TEST_CASE("TRS matrix is T · R · S", "[forms][transform]") {
  Trs trs;
  trs.translation = {1, 2, 3};
  trs.rotation = quat_from_axis_angle({0, 0, 1}, kPi / 2);
  trs.scale = {2, 3, 4};
  const Mat4 m = matrix_from_trs(trs);
  // x: scaled to 2x, turned to +2y, moved by (1, 2, 3).
  CHECK(near(transform_point(m, {1, 0, 0}), Vec3(1, 4, 3), 1e-15));
  CHECK(near(transform_point(m, {0, 1, 0}), Vec3(-2, 2, 3), 1e-15));
  CHECK(near(transform_vector(m, {0, 0, 1}), Vec3(0, 0, 4), 1e-15));
}

TEST_CASE("split_rotation_scale: L = R · U, R proper, U upper triangular", "[forms][transform]") {
  std::mt19937_64 rng(1707);
  std::uniform_real_distribution<double> entry(-2, 2);
  int reflections = 0;
  for (int n = 0; n < 2000; ++n) {
    Mat3 l;
    for (int c = 0; c < 3; ++c) l[c] = Vec3(entry(rng), entry(rng), entry(rng));
    const double det = glm::determinant(l);
    if (std::abs(det) < 0.05) continue;
    reflections += det < 0;
    const RotationScaleSplit split = split_rotation_scale(l);
    INFO("matrix " << n);
    REQUIRE(glm::length(split.rotation) == Approx(1).margin(1e-12));
    const Mat3 r = rotation_matrix(split.rotation);
    REQUIRE_FALSE(rotation_matrix_problem(r, 1e-9).has_value());
    const Mat3 product = r * split.upper;
    for (int c = 0; c < 3; ++c) REQUIRE(near(product[c], l[c], 1e-9));
    for (int c = 0; c < 3; ++c)
      for (int row = c + 1; row < 3; ++row) REQUIRE(split.upper[c][row] == 0.0);
    // Gram-Schmidt's U has a positive diagonal, except that a reflection lives in the last.
    REQUIRE(split.upper[0][0] > 0);
    REQUIRE(split.upper[1][1] > 0);
    REQUIRE((split.upper[2][2] > 0) == (det > 0));
  }
  CHECK(reflections > 100);
  // By hand: turn 90° about z after scaling x by 2 and shearing y along x.
  const Mat3 sheared = rotation_matrix(quat_from_axis_angle({0, 0, 1}, kPi / 2)) *
                       mat3_from_rows({{{2, 1, 0}, {0, 3, 0}, {0, 0, 4}}});
  const RotationScaleSplit split = split_rotation_scale(sheared);
  CHECK(same_rotation(split.rotation, quat_from_axis_angle({0, 0, 1}, kPi / 2), 1e-12));
  CHECK(split.upper[0][0] == Approx(2));
  CHECK(split.upper[1][0] == Approx(1));  // column 1, row 0: the shear
  CHECK(split.upper[1][1] == Approx(3));
  CHECK(split.upper[2][2] == Approx(4));
}
