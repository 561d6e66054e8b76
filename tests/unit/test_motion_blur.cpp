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
  InstancedScene instances(device, scene, pose(scene, open), open, true);
  if (close > open) instances.update_shutter([&](double t) { return pose(scene, t); }, open, close);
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
