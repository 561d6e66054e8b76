// Motion blur: rotations sweep their true arcs, not chords; still objects stay sharp.
#include <cstring>

#include "render_support.hpp"

using namespace quatray;

namespace {

/// Renders with the shutter open over [open, close] (seconds), 100x100, showing [−2.5, 2.5]².
Image blurred(const std::string& nodes, double open, double close, int samples = 256) {
  const Scene scene = test::load(
      "camera: {position: [0, 0, 10], projection: orthographic, height: 5}\n"
      "lights: []\nambient: 1\nmaterials: {w: {color: [1, 1, 1]}}\n"
      "nodes:\n" +
      nodes);
  Device device;
  InstancedScene instances(device, scene, open, true);
  if (close > open) instances.pose_at(open, close - open);
  RenderSettings s{100, 100, samples, 0, true, 0};
  RenderStats stats;
  return render(scene, instances, s, stats);
}

float coverage_at(const Image& image, double x, double y) {
  return image.at(static_cast<int>((x + 2.5) / 5 * 100), static_cast<int>((2.5 - y) / 5 * 100)).a;
}

// A short bar, 0.3 wide, out at radius 1.7 .. 2.3 on an arm turning 90°/s about +Z.
const char* kLever =
    "  - name: arm\n"
    "    animate: {spin: {axis: [0, 0, 1], speed: 90}}\n"
    "    children: [{shape: box, material: w, translate: [2, 0, 0], scale: [0.6, 0.3, 0.3]}]\n";

}  // namespace

TEST_CASE("A blurred swing covers its arc, not the chord inside it", "[render][blur]") {
  const Image image = blurred(kLever, 0.0, 1.0);  // sweeps 0° to 90°
  // On the arc at 45°: partly covered (the bar passes by during part of the shutter).
  const double r = 2.0, c = std::cos(kPi / 4) * r;
  const float on_arc = coverage_at(image, c, c);
  CHECK(on_arc > 0.05f);  // about 0.3 / (π/2 · 2) ≈ 0.1 of the shutter
  CHECK(on_arc < 0.3f);
  // On the chord from (2, 0) to (0, 2), at its middle (1, 1): a chord interpolation
  // would sweep through here; the true arc never comes closer than radius 1.7.
  CHECK(coverage_at(image, 1.0, 1.0) == 0.0f);
  CHECK(coverage_at(image, 1.1, 1.1) == 0.0f);
  // Past the sweep's end nothing.
  CHECK(coverage_at(image, -1.4, 1.4) == 0.0f);
  // Along the whole arc the coverage is about the same (constant angular speed).
  const float at_20 = coverage_at(image, r * std::cos(0.35), r * std::sin(0.35));
  const float at_70 = coverage_at(image, r * std::cos(1.22), r * std::sin(1.22));
  CHECK(std::abs(at_20 - at_70) < 0.1f);
}

TEST_CASE("Fast spins get enough time steps to stay on the circle", "[render][blur]") {
  // 270° in one shutter: more than Embree's 180° per step, so steps must subdivide it.
  const Image image = blurred(kLever, 0.0, 3.0);
  CHECK(coverage_at(image, 0, 2.0) > 0.01f);       // 90°
  CHECK(coverage_at(image, -2.0, 0) > 0.01f);      // 180°
  CHECK(coverage_at(image, 0.02, -2.0) > 0.01f);   // 270°: the end
  CHECK(coverage_at(image, 1.41, -1.41) == 0.0f);  // 315°: never reached
  CHECK(coverage_at(image, 0, 0) == 0.0f);         // no chord through the middle
}

TEST_CASE("Still objects stay sharp under an open shutter", "[render][blur]") {
  const std::string still =
      "  - {shape: sphere, material: w, translate: [-1.2, -1.2, 0], scale: 0.8}\n";
  const Image open_shutter = blurred(still + kLever, 0.0, 1.0, 16);
  const Image closed = blurred(still + kLever, 0.0, 0.0, 16);
  for (int y = 60; y < 100; ++y)
    for (int x = 0; x < 40; ++x) REQUIRE(open_shutter.at(x, y) == closed.at(x, y));
}

TEST_CASE("Blur steps reproduce the pose at every moment of the shutter", "[render][blur]") {
  // A bar on an arm that spins (90°/s about +Z) while sliding at constant speed; the arm's
  // scale is non-uniform and the bar turned 30° inside it, so the bar's frame is skewed.
  // Its origin circles, but the arm's origin (the stiller pivot: it moves 2.2 during the
  // shutter, the bar's origin 6.2) moves on a straight line and the rotation is uniform
  // about a fixed axis: Embree's T·R·(U·p + shift), T lerped and R slerped, is then the
  // exact pose at every ray time, between the steps too. The shutter turns the bar's
  // frame from 75° to 255° (past 180°, where its canonical quaternion changes sign).
  const Scene scene = test::load(
      "camera: {position: [0, 0, 10]}\nlights: []\nmaterials: {w: {color: [1, 1, 1]}}\n"
      "nodes:\n"
      "  - name: arm\n"
      "    scale: [1, 2, 1]\n"
      "    animate:\n"
      "      spin: {axis: [0, 0, 1], speed: 90}\n"
      "      keys: [{time: 0, translate: [0, 0, 0]}, {time: 3, translate: [-3, -1.5, 0]}]\n"
      "    children:\n"
      "      - {name: bar, shape: box, material: w, translate: [2, 0, 0],\n"
      "         rotate: {axis: [0, 0, 1], angle: 30}, scale: [0.6, 0.3, 0.3]}\n");
  const double open = 0.5, close = 2.5;
  Device device;
  InstancedScene instances(device, scene, open, true);
  instances.pose_at(open, close - open);
  // No two steps more than 10° apart: 180° needs at least 19 steps.
  CHECK((instances.time_steps() - 1) * 10.0 >= 180.0 - 1e-9);
  REQUIRE(instances.instance_count() == 1);
  const InstanceInfo& info = instances.instance(0);
  REQUIRE(info.stepped);
  for (int i = 0; i <= 40; ++i) {
    const double tau = i / 40.0;
    const Mat4 exact = pose(scene, open + tau * (close - open))[info.node].world_from_local;
    const glm::mat4 embree(instances.frame_at(0, float(tau)));
    INFO("ray time " << tau);
    for (int c = 0; c < 4; ++c)
      REQUIRE(test::near(Vec3(glm::dvec4(embree[c])), Vec3(exact[c]), 2e-5));
  }
}

TEST_CASE("Blur steps count the turn of a copy as node · copy, not copy · node", "[render][blur]") {
  // A copy turned 90° about x spins about +y inside a node spinning about +z, both at
  // 90°/s. Its world rotation q_node(t) · q_copy(t) turns 120° over the shutter; the
  // other order, q_copy(t) · q_node(t) = R_y(t) R_x(90°) R_z(t), is the constant R_x(90°).
  Scene scene = test::load(
      "camera: {position: [0, 0, 10]}\nlights: []\nmaterials: {w: {color: [1, 1, 1]}}\n"
      "nodes:\n"
      "  - name: n\n"
      "    shape: box\n"
      "    material: w\n"
      "    animate: {spin: {axis: [0, 0, 1], speed: 90}}\n"
      "    scatter: {count: 1, seed: 1, within: [[-0.01, -0.01, -0.01], [0.01, 0.01, 0.01]], "
      "spin: 90}\n");
  REQUIRE(scene.instance_sets.size() == 1);
  InstanceSet& set = scene.instance_sets[0];
  set.rotations[0] = glm::quat(quat_from_axis_angle({1, 0, 0}, kPi / 2));
  set.spin_axes[0] = glm::vec3(0, 1, 0);
  const int node = test::index_named(scene, "n");
  auto world = [&](double t) {
    return pose(scene, t)[std::size_t(node)].world_rotation * copy_rotation(set, 0, t);
  };
  const Quat d = glm::inverse(world(0)) * world(1);
  const double turned =
      degrees_from_radians(2 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w)));
  REQUIRE(turned == Approx(120).margin(1e-3));
  Device device;
  InstancedScene instances(device, scene, 0, true);
  instances.pose_at(0, 1);
  // No two steps more than 10° apart.
  CHECK((instances.time_steps() - 1) * 10.0 >= turned);
}

TEST_CASE("A blurred skin sweeps its joint's arc: vertex time steps, not the opening pose",
          "[render][blur][skin]") {
  // The lever's bar as a still node skinned rigidly to the turning hub: only its
  // vertices move, so only Embree's vertex time steps can blur it.
  const Image image = blurred(
      "  - name: hub\n"
      "    animate: {spin: {axis: [0, 0, 1], speed: 90}}\n"
      "  - {name: bar, shape: box, material: w, translate: [2, 0, 0], scale: [0.6, 0.3, 0.3],\n"
      "     skin: {joints: [hub]}}\n",
      0.0, 1.0);
  const double r = 2.0, c = std::cos(kPi / 4) * r;
  const float on_arc = coverage_at(image, c, c);
  CHECK(on_arc > 0.05f);
  CHECK(on_arc < 0.3f);
  CHECK(coverage_at(image, 1.0, 1.0) == 0.0f);   // the chord's middle: never swept
  CHECK(coverage_at(image, -1.4, 1.4) == 0.0f);  // past the sweep's end
  CHECK(coverage_at(image, 0.02, 2.0) > 0.01f);  // the end of the sweep
  const float at_20 = coverage_at(image, r * std::cos(0.35), r * std::sin(0.35));
  const float at_70 = coverage_at(image, r * std::cos(1.22), r * std::sin(1.22));
  CHECK(std::abs(at_20 - at_70) < 0.1f);
}
