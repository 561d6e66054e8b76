// The quaternion algebra as defined in the literature, checked on GLM's dquat
// through quatray's conventions (scalar first, Hamilton product).
#include <glm/ext/quaternion_exponential.hpp>

#include <complex>

#include "test_support.hpp"

using namespace quatray;
using test::near;

namespace {
const Quat one = quat_wxyz(1, 0, 0, 0);
const Quat i = quat_wxyz(0, 1, 0, 0);
const Quat j = quat_wxyz(0, 0, 1, 0);
const Quat k = quat_wxyz(0, 0, 0, 1);

Vec3 vec(const Quat& q) {
  return {q.x, q.y, q.z};
}

/// Rodrigues' rotation formula: v turned about unit u by θ.
Vec3 rodrigues(const Vec3& u, const Vec3& v, double theta) {
  return v * std::cos(theta) + glm::cross(u, v) * std::sin(theta) +
         u * glm::dot(u, v) * (1 - std::cos(theta));
}

glm::dvec4 column(const Quat& q) {
  return {q.w, q.x, q.y, q.z};
}
}  // namespace

TEST_CASE("GLM's constructor is (w, x, y, z) while it stores x, y, z, w", "[algebra][glm]") {
  const Quat q = quat_wxyz(1, 2, 3, 4);
  CHECK(q.w == 1);
  CHECK(q.x == 2);
  CHECK(q.z == 4);
  CHECK(q[0] == 2);  // storage order: x first
  CHECK(q[3] == 1);
  CHECK(wxyz(q) == std::array<double, 4>{1, 2, 3, 4});
  // glm::angleAxis takes radians, not degrees.
  CHECK(near(glm::angleAxis(kPi / 2, Vec3(0, 0, 1)), quat_from_axis_angle({0, 0, 1}, kPi / 2)));
}

TEST_CASE("Hamilton's rules: i² = j² = k² = ijk = −1", "[algebra]") {
  CHECK(near(i * i, -one));
  CHECK(near(j * j, -one));
  CHECK(near(k * k, -one));
  CHECK(near(i * j * k, -one));
  CHECK(near(i * j, k));
  CHECK(near(j * k, i));
  CHECK(near(k * i, j));
  CHECK(near(j * i, -k));
  CHECK(near(k * j, -i));
  CHECK(near(i * k, -j));
}

TEST_CASE("Product Q1Q2 = s1s2 − v1·v2 + s1v2 + s2v1 + v1×v2", "[algebra]") {
  std::mt19937_64 rng(1843);
  for (int n = 0; n < 1000; ++n) {
    const Quat a = test::random_quat(rng), b = test::random_quat(rng);
    const Vec3 va = vec(a), vb = vec(b);
    const double s = a.w * b.w - glm::dot(va, vb);
    const Vec3 v = a.w * vb + b.w * va + glm::cross(va, vb);
    REQUIRE(near(a * b, quat_wxyz(s, v.x, v.y, v.z), 1e-12));
  }
}

TEST_CASE("Conjugate, norm and inverse: QQ̄ = |Q|², Q⁻¹ = Q̄/|Q|²", "[algebra]") {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = test::random_quat(rng);
    const Quat conj = glm::conjugate(q);
    CHECK(conj.w == q.w);
    CHECK(conj.x == -q.x);
    const double norm2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    REQUIRE(near(q * conj, quat_wxyz(norm2, 0, 0, 0), 1e-12));
    REQUIRE(near(conj * q, quat_wxyz(norm2, 0, 0, 0), 1e-12));
    REQUIRE(near(glm::inverse(q), conj / norm2, 1e-12));
    REQUIRE(near(q * glm::inverse(q), one, 1e-12));
    // |pq| = |p||q|
    const Quat p = test::random_quat(rng);
    REQUIRE(glm::length(p * q) == Approx(glm::length(p) * glm::length(q)).epsilon(1e-12));
  }
}

TEST_CASE("The 4x4 real matrix form is an algebra homomorphism", "[algebra]") {
  const Mat4 m = left_multiplication_matrix(quat_wxyz(1, 2, 3, 4));
  // [[s,−a,−b,−c],[a,s,−c,b],[b,c,s,−a],[c,−b,a,s]], rows written out (GLM: m[col][row]).
  CHECK(m[0][0] == 1);
  CHECK(m[1][0] == -2);
  CHECK(m[2][0] == -3);
  CHECK(m[3][0] == -4);
  CHECK(m[0][1] == 2);
  CHECK(m[2][1] == -4);
  CHECK(m[3][1] == 3);
  CHECK(m[1][3] == -3);
  std::mt19937_64 rng(11);
  for (int n = 0; n < 500; ++n) {
    const Quat p = test::random_quat(rng), q = test::random_quat(rng);
    const Mat4 lp = left_multiplication_matrix(p), lq = left_multiplication_matrix(q);
    const Mat4 sum = left_multiplication_matrix(p + q) - (lp + lq);
    const Mat4 product = left_multiplication_matrix(p * q) - lp * lq;
    const Mat4 conj = left_multiplication_matrix(glm::conjugate(p)) - glm::transpose(lp);
    for (int c = 0; c < 4; ++c) {
      REQUIRE(glm::length(sum[c]) < 1e-12);
      REQUIRE(glm::length(product[c]) < 1e-11);
      REQUIRE(glm::length(conj[c]) < 1e-12);
    }
    // The matrix acting on q's components is the product pq.
    REQUIRE(glm::length(lp * column(q) - column(p * q)) < 1e-11);
  }
}

TEST_CASE("A quaternion is a pair of complex numbers z1 + z2 j", "[algebra]") {
  // q = (w + x i) + (y + z i) j, since (y + z i) j = y j + z k. With j z = z̄ j:
  // (z1 + z2 j)(w1 + w2 j) = (z1 w1 − z2 w̄2) + (z1 w2 + z2 w̄1) j.
  using C = std::complex<double>;
  std::mt19937_64 rng(13);
  for (int n = 0; n < 500; ++n) {
    const Quat p = test::random_quat(rng), q = test::random_quat(rng);
    const C z1(p.w, p.x), z2(p.y, p.z), w1(q.w, q.x), w2(q.y, q.z);
    const C first = z1 * w1 - z2 * std::conj(w2);
    const C second = z1 * w2 + z2 * std::conj(w1);
    REQUIRE(
        near(p * q, quat_wxyz(first.real(), first.imag(), second.real(), second.imag()), 1e-11));
  }
}

TEST_CASE("e^{Uφ} = cos φ + U sin φ for a unit pure quaternion U (U² = −1)", "[algebra]") {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
  for (int n = 0; n < 500; ++n) {
    const Vec3 u = test::random_unit(rng);
    const double phi = angle(rng);
    const Quat U = quat_wxyz(0, u.x, u.y, u.z);
    REQUIRE(near(U * U, -one, 1e-12));
    const Quat expected =
        quat_wxyz(std::cos(phi), u.x * std::sin(phi), u.y * std::sin(phi), u.z * std::sin(phi));
    REQUIRE(near(glm::exp(U * phi), expected, 1e-9));
    REQUIRE(near(quat_from_axis_angle(u, 2 * phi), expected, 1e-12));
  }
}

TEST_CASE("The sandwich e^{Uφ} V e^{−Uφ} turns V about U by 2φ (Rodrigues)",
          "[algebra][property]") {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> length(0.1, 10);
  for (int n = 0; n < 10000; ++n) {
    const Vec3 u = test::random_unit(rng);
    const Vec3 v = test::random_unit(rng) * length(rng);
    const double phi = angle(rng);
    const Quat q =
        quat_wxyz(std::cos(phi), u.x * std::sin(phi), u.y * std::sin(phi), u.z * std::sin(phi));
    const Vec3 turned = sandwich(q, v);
    REQUIRE(near(turned, rodrigues(u, v, 2 * phi), 1e-11 * glm::length(v)));
    // GLM's q * v is the same rotation, and the 3x3 matrix agrees.
    REQUIRE(near(q * v, turned, 1e-11 * glm::length(v)));
    REQUIRE(near(rotation_matrix(q) * v, turned, 1e-11 * glm::length(v)));
    // The part along U stays; the perpendicular part turns, keeping its length.
    REQUIRE(glm::dot(turned, u) == Approx(glm::dot(v, u)).margin(1e-10));
    REQUIRE(glm::length(turned) == Approx(glm::length(v)).epsilon(1e-12));
  }
}

TEST_CASE("q and −q give the same rotation", "[algebra][property]") {
  std::mt19937_64 rng(5);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = glm::normalize(test::random_quat(rng));
    const Vec3 v = test::random_unit(rng);
    REQUIRE(near(sandwich(q, v), sandwich(-q, v), 1e-12));
    const Mat3 a = rotation_matrix(q), b = rotation_matrix(-q);
    for (int c = 0; c < 3; ++c) REQUIRE(near(a[c], b[c], 1e-12));
  }
}

TEST_CASE("Rotate by A, then by B is q_B q_A, and order matters", "[algebra][composition]") {
  std::mt19937_64 rng(99);
  for (int n = 0; n < 1000; ++n) {
    const Quat a = glm::normalize(test::random_quat(rng));
    const Quat b = glm::normalize(test::random_quat(rng));
    const Vec3 v = test::random_unit(rng);
    REQUIRE(near(sandwich(then(a, b), v), sandwich(b, sandwich(a, v)), 1e-12));
    REQUIRE(near(then(a, b), b * a, 0.0));
  }
  // Turning +Z: 90° about X then 90° about Y, against the reverse order.
  const Quat x90 = quat_from_axis_angle({1, 0, 0}, kPi / 2);
  const Quat y90 = quat_from_axis_angle({0, 1, 0}, kPi / 2);
  const Vec3 z(0, 0, 1);
  CHECK(near(sandwich(then(x90, y90), z), Vec3(0, -1, 0), 1e-15));  // X: z → −y; Y keeps −y
  CHECK(near(sandwich(then(y90, x90), z), Vec3(1, 0, 0), 1e-15));   // Y: z → x;  X keeps x
  CHECK_FALSE(test::same_rotation(then(x90, y90), then(y90, x90)));
}

TEST_CASE("The sandwich uses q⁻¹ = q̄/|q|²: every non-zero multiple of q is one rotation",
          "[algebra][property]") {
  // For |q| ≠ 1 the conjugate is not the inverse: q v q̄ = |q|² (q̂ v q̂⁻¹) would stretch v.
  std::mt19937_64 rng(1866);
  std::uniform_real_distribution<double> factor(0.05, 20);
  for (int n = 0; n < 1000; ++n) {
    const Quat q = test::random_quat(rng);  // components in [−3, 3]: not unit
    const Vec3 v = test::random_unit(rng) * 2.5;
    const Vec3 turned = sandwich(q, v);
    REQUIRE(near(turned, rotation_matrix(unit_quaternion(q)) * v, 1e-11));
    REQUIRE(glm::length(turned) == Approx(glm::length(v)).epsilon(1e-12));
    REQUIRE(near(sandwich(factor(rng) * q, v), turned, 1e-11));
    REQUIRE(near(sandwich(-q, v), turned, 1e-11));
  }
  // By hand: 2 + 2k = 2√2 (cos 45° + k sin 45°), a quarter turn about z of norm² 8.
  CHECK(near(sandwich(quat_wxyz(2, 0, 0, 2), {1, 0, 0}), Vec3(0, 1, 0), 1e-15));
  CHECK(near(sandwich(quat_wxyz(0, 0, 0, 5), {1, 2, 3}), Vec3(-1, -2, 3), 1e-14));  // 180° about z
}
