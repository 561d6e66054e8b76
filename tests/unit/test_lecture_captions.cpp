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

}  // namespace quatray
