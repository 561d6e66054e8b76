// The numbers the lecture captions state, computed from the scenes themselves: a caption
// cannot drift from its picture without one of these failing.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "load/loader.hpp"
#include "loader_support.hpp"
#include "math/rotation.hpp"
#include "scene/label_text.hpp"
#include "scene/pose.hpp"

namespace quatray {
namespace {

std::string lecture(const std::string& name) {
  return std::string(QUATRAY_SOURCE_DIR) + "/scenes/lectures/" + name + ".yaml";
}

double param(const Scene& s, const std::string& name) {
  for (const Param& p : s.params)
    if (p.name == name) return p.value.at(0);
  FAIL("no parameter " << name);
  return 0;
}

/// How many copies of `node` put their tip (the arrow's +y) within `degrees` of world +y.
int tips_within(const Scene& s, const std::vector<PosedNode>& posed, const std::string& node,
                double degrees) {
  const int index = test::index_named(s, node);
  const InstanceSet& set = s.instance_sets.at(s.nodes[index].instance_set);
  const Quat world = posed[index].world_rotation;
  int inside = 0;
  for (std::size_t k = 0; k < set.rotations.size(); ++k) {
    const Vec3 tip = world * copy_rotation(set, k, 0.0) * Vec3(0, 1, 0);
    inside += tip.y > std::cos(degrees * kPi / 180);
  }
  return inside;
}

std::vector<std::string> texts(const Scene& s, double time) {
  return label_texts(s, pose(s, time), time, s.animation.fps);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("uniform-random: the ring holds the tips its caption expects, naive ones about 6x",
          "[lectures][captions]") {
  for (const char* lang : {"en", "uk"}) {
    LoadOptions options;
    options.language = lang;
    const Scene s = load_scene(lecture("uniform-random"), options);
    const double count = param(s, "count"), ring = param(s, "ring");
    const auto posed = pose(s, 0);
    const int uniform = tips_within(s, posed, "uniform", ring);
    const int naive = tips_within(s, posed, "naive", ring);
    // The figures docs/gallery.md and the scene's header quote, at the default seed.
    CHECK(uniform == 53);
    CHECK(naive == 278);
    // The caption's expectations: the cap's share of the sphere, and 2ρ/360° for heights
    // sin b of a uniform angle b; each measured count lies within 4 σ of its expectation.
    const double expect_uniform = count * (1 - std::cos(ring * kPi / 180)) / 2;
    const double expect_naive = count * ring / 180;
    CHECK(std::abs(uniform - expect_uniform) < 4 * std::sqrt(expect_uniform));
    CHECK(std::abs(naive - expect_naive) < 4 * std::sqrt(expect_naive));
    const auto t = texts(s, 0);
    INFO(t[2] << "\n" << t[3]);
    CHECK(contains(t[2], std::to_string(std::lround(expect_uniform))));
    CHECK(contains(t[3], std::to_string(std::lround(expect_naive))));
    char ratio[16];
    std::snprintf(ratio, sizeof ratio, "%.1f", expect_naive / expect_uniform);
    CHECK(contains(t[3], ratio));
    CHECK(std::string(ratio) == "6.1");
  }
  // The first angle (about y) never moves a tip: the arrow lies along y.
  LoadOptions a;
  a.sets = {"seed=8"};
  const Scene other = load_scene(lecture("uniform-random"), a);
  const int index = test::index_named(other, "naive");
  const InstanceSet& set = other.instance_sets.at(other.nodes[index].instance_set);
  for (std::size_t k = 0; k < 50; ++k) {
    const Quat q = copy_rotation(set, k, 0.0);
    const Vec3 e = euler_from_quat(q, EulerOrder::YXZ);  // [about X, about Y, about Z]
    const Vec3 without_y = quat_from_euler(Vec3(e.x, 0, e.z), EulerOrder::YXZ) * Vec3(0, 1, 0);
    CHECK(glm::length(q * Vec3(0, 1, 0) - without_y) < 1e-5);  // the copies are stored as floats
  }
}

TEST_CASE("hamilton: the captions print Hamilton's products ij = k, ji = -k, ii = -1",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("hamilton"));
  const double t = s.output.time;
  const auto posed = pose(s, t);
  const Quat i(0, 1, 0, 0), j(0, 0, 1, 0);  // glm: (w, x, y, z)
  const auto near = [](const Quat& a, const Quat& b) { return glm::length(a - b) < 1e-9; };
  CHECK(near(posed[test::index_named(s, "j_then_i")].world_rotation, i * j));
  CHECK(near(i * j, Quat(0, 0, 0, 1)));
  CHECK(near(posed[test::index_named(s, "i_then_j")].world_rotation, j * i));
  CHECK(near(j * i, Quat(0, 0, 0, -1)));
  CHECK(near(posed[test::index_named(s, "i_then_i")].world_rotation, Quat(-1, 0, 0, 0)));
  const auto text = texts(s, t);
  CHECK(contains(text[6], "[0.0, 0.0, 0.0, 1.0]"));
  CHECK(contains(text[7], "[0.0, 0.0, 0.0, -1.0]"));
  CHECK(contains(text[8], "[-1.0, 0.0, 0.0, 0.0]"));
}

TEST_CASE("conjugate: q V q-bar is |q|^2 times as long as V, q V q^-1 as long",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("conjugate"));
  const double t = s.output.time;
  const auto posed = pose(s, t);
  const auto tip = [&](const char* name) {
    return Vec3(posed[test::index_named(s, name)].world_from_local[3]) -
           Vec3(posed[test::index_named(s, "origin")].world_from_local[3]);
  };
  const double v = glm::length(tip("V_tip"));
  const double norm2 = std::pow(param(s, "s"), 2) + std::pow(param(s, "a"), 2) +
                       std::pow(param(s, "b"), 2) + std::pow(param(s, "c"), 2);
  CHECK(glm::length(tip("stretched_tip")) == Approx(norm2 * v));
  CHECK(glm::length(tip("turned_tip")) == Approx(v));
  CHECK(glm::length(tip("stretched_tip") - norm2 * tip("turned_tip")) < 1e-9);
  char factor[16];
  std::snprintf(factor, sizeof factor, "%.2f", norm2);
  CHECK(contains(texts(s, t)[2], factor));
}

TEST_CASE(
    "matrix-form: the printed L(q) is left multiplication by the object's q, L(q-bar) its "
    "transpose",
    "[lectures][captions]") {
  const Scene s = load_scene(lecture("matrix-form"));
  const double t = s.output.time;
  const auto posed = pose(s, t);
  const Quat q = posed[test::index_named(s, "object")].world_rotation;
  const Quat units[4] = {Quat(1, 0, 0, 0), Quat(0, 1, 0, 0), Quat(0, 0, 1, 0), Quat(0, 0, 0, 1)};
  const auto text = texts(s, t);
  // Labels 6-9 are L(q)'s columns and 12-15 L(q-bar)'s, between their brackets.
  for (int col = 0; col < 4; ++col) {
    const Quat image = q * units[col];  // column col of L(q): q times the col-th unit
    const Quat conj_image = glm::conjugate(q) * units[col];
    std::string expected, expected_conj;
    const double entries[4] = {image.w, image.x, image.y, image.z};
    const double conj_entries[4] = {conj_image.w, conj_image.x, conj_image.y, conj_image.z};
    for (int row = 0; row < 4; ++row) {
      expected += (row ? "\n" : "") + fixed(entries[row], 2);
      expected_conj += (row ? "\n" : "") + fixed(conj_entries[row], 2);
      // transposition: L(q-bar)[row][col] = L(q)[col][row]
      const Quat other = q * units[row];
      const double transposed[4] = {other.w, other.x, other.y, other.z};
      CHECK(conj_entries[row] == Approx(transposed[col]).margin(1e-12));
    }
    CHECK(text[6 + col] == expected);
    CHECK(text[12 + col] == expected_conj);
  }
}

TEST_CASE("oblique-sandwich: the proof's V' is the renderer's turn, at every frame checked",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("oblique-sandwich"));
  const Vec3 u = glm::normalize(Vec3(param(s, "ux"), param(s, "uy"), param(s, "uz")));
  const Vec3 v(param(s, "vx"), param(s, "vy"), param(s, "vz"));
  const Vec3 parallel = u * glm::dot(u, v), perpendicular = v - parallel, cross = glm::cross(u, v);
  CHECK(std::abs(glm::dot(perpendicular, u)) < 1e-12);
  CHECK(std::abs(glm::dot(perpendicular, cross)) < 1e-12);
  CHECK(glm::length(cross) == Approx(glm::length(perpendicular)));
  for (const int frame : s.check.frames) {
    const double t = frame / s.animation.fps;
    const auto posed = pose(s, t);
    const double ease = param(s, "ease"), x = std::min(std::max(t / ease, 0.0), 1.0);
    const double two_phi = 2 * param(s, "phi") * (3 * x * x - 2 * x * x * x) * kPi / 180;
    const Vec3 proof = std::cos(two_phi) * perpendicular + std::sin(two_phi) * cross + parallel;
    const Vec3 rendered(posed[test::index_named(s, "V_image_tip")].world_from_local[3]);
    CHECK(glm::length(proof - rendered) < 1e-9);
    // The caption's two lines print the same three numbers.
    const std::string text = texts(s, t)[1];
    const std::string numbers =
        fixed(proof.x, 2) + ", " + fixed(proof.y, 2) + ", " + fixed(proof.z, 2);
    CHECK(contains(text, "(" + numbers + ")"));
    CHECK(contains(text, "[" + numbers + "]"));
  }
}

TEST_CASE("skeleton-matrix: the printed M_upper M_forearm is the renderer's world matrix",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("skeleton-matrix"));
  for (const double t : {0.5, 1.5, s.output.time}) {
    const auto posed = pose(s, t);
    const Mat4& m = posed[test::index_named(s, "fore")].world_from_local;
    const auto text = texts(s, t);
    for (int col = 0; col < 4; ++col) {  // labels 6-9 are the matrix's columns
      std::string expected;
      for (int row = 0; row < 4; ++row) expected += (row ? "\n" : "") + fixed(m[col][row], 2);
      CHECK(text[6 + col] == expected);
    }
  }
}

TEST_CASE("quaternion-sum: v2 moved to v1's tip ends where the printed v1 + v2 does",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("quaternion-sum"));
  const double t = s.output.time, unit = 1.4;  // scene units per unit, as the scene draws
  const auto posed = pose(s, t);
  const auto at = [&](const char* name) {
    return Vec3(posed[test::index_named(s, name)].world_from_local[3]);
  };
  const Vec3 sum(param(s, "a1") + param(s, "a2"), param(s, "b1") + param(s, "b2"),
                 param(s, "c1") + param(s, "c2"));
  CHECK(glm::length(at("v_sum_tip") - unit * sum) < 1e-9);
  CHECK(glm::length(at("v2_tip") - unit * sum) < 1e-9);
  const Vec3 v1(param(s, "a1"), param(s, "b1"), param(s, "c1"));
  CHECK(glm::length(at("lam_v1_tip") - unit * param(s, "lam") * v1) < 1e-9);
  CHECK(contains(texts(s, t)[1], "[" + fixed(param(s, "s1") + param(s, "s2"), 2) + ", " +
                                     fixed(sum.x, 2) + ", " + fixed(sum.y, 2) + ", " +
                                     fixed(sum.z, 2) + "]"));
}

TEST_CASE("sandwich: V' is V turned by the 2φ its label prints, the grey arrow by φ",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("sandwich"));
  for (const int frame : s.check.frames) {
    const double t = frame / s.animation.fps;
    const auto posed = pose(s, t);
    const auto direction = [&](const char* name) {
      return Vec3(posed[test::index_named(s, name)].world_from_local[3]);
    };
    // About U = +y: the signed turn from V's horizontal part to another's.
    const auto turn = [&](const char* name) {
      const Vec3 a = direction("V_tip"), b = direction(name);
      return std::atan2(a.z * b.x - a.x * b.z, a.x * b.x + a.z * b.z) * 180 / kPi;
    };
    const auto text = texts(s, t);
    INFO("frame " << frame << ": " << text[7] << ", " << text[8]);
    CHECK(contains(text[8], "2φ = " + fixed(turn("V_image_tip"), 0) + "°"));
    CHECK(contains(text[7], "φ = " + fixed(turn("ghost_tip"), 0) + "°"));
    CHECK(turn("V_image_tip") == Approx(2 * turn("ghost_tip")));
    CHECK(direction("V_image_tip").y == Approx(direction("V_tip").y));  // V∥ stays
  }
}

TEST_CASE("complex-plane: the printed q is the renderer's, and z turns by the printed φ",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("complex-plane"));
  for (const int frame : s.check.frames) {
    const double t = frame / s.animation.fps;
    const auto posed = pose(s, t);
    const Quat q = posed[test::index_named(s, "after")].world_rotation;
    const Vec3 z(posed[test::index_named(s, "z_tip")].world_from_local[3]);
    const Vec3 turned(posed[test::index_named(s, "turned_tip")].world_from_local[3]);
    const double phi = std::atan2(z.x * turned.y - z.y * turned.x,
                                  glm::dot(Vec3(z.x, z.y, 0), Vec3(turned.x, turned.y, 0)));
    CHECK(q.w == Approx(std::cos(phi / 2)));
    CHECK(q.z == Approx(std::sin(phi / 2)));
    const auto text = texts(s, t);
    CHECK(contains(text[1], "φ = " + fixed(phi * 180 / kPi, 0) + "°"));
    CHECK(contains(text[2], "[" + fixed(q.w, 3) + ", 0, 0, " + fixed(q.z, 3) + "]"));
  }
}

TEST_CASE("double-cover: the pointers turn the θ and 360° − θ their captions print",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("double-cover"));
  const auto swept = [&](const char* node) {  // the pointer's signed turn about z, 0 to 3 s
    double total = 0, last = 0;
    for (int step = 0; step <= 600; ++step) {
      const Quat q = pose(s, step * 3.0 / 600)[test::index_named(s, node)].world_rotation;
      const Vec3 x = q * Vec3(1, 0, 0);
      const double angle = std::atan2(x.y, x.x);
      double d = angle - last;
      d -= 2 * kPi * std::round(d / (2 * kPi));
      total += step ? d : 0;
      last = angle;
    }
    return total * 180 / kPi;
  };
  const double theta = param(s, "theta");
  CHECK(swept("short_turn") == Approx(theta).margin(1e-6));
  CHECK(swept("long_turn") == Approx(-(360 - theta)).margin(1e-6));
  const auto text = texts(s, s.output.time);
  CHECK(contains(text[4], fixed(theta, 0) + "° counter-clockwise"));
  CHECK(contains(text[5], fixed(360 - theta, 0) + "° clockwise"));
}

TEST_CASE("gimbal-lock: (90°, 90°, 90°) ends as (0°, 90°, 0°), the slerp's one turn",
          "[lectures][captions]") {
  const Scene s = load_scene(lecture("gimbal-lock"));
  const auto posed = pose(s, 3.0);
  const Quat gimbal = posed[test::index_named(s, "euler_object")].world_rotation;
  const Quat end = posed[test::index_named(s, "slerp_end")].world_rotation;
  const Quat x90 = glm::angleAxis(kPi / 2, Vec3(1, 0, 0));
  CHECK(std::abs(glm::dot(gimbal, x90)) == Approx(1.0));
  CHECK(std::abs(glm::dot(end, x90)) == Approx(1.0));
  CHECK(contains(texts(s, 3.0).back(), "one turn of 90°\nabout [1.00, 0.00, 0.00], now at 90°"));
}

}  // namespace quatray
