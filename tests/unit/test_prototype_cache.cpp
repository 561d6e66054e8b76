// The prototypes serve keeps between reloads of a scene (accel/prototype_cache.hpp).
#include <catch2/catch.hpp>

#include "accel/instances.hpp"
#include "loader_support.hpp"

using namespace quatray;

namespace {

const char* kScene =
    "camera: {position: [0, 0, 10]}\n"
    "params:\n  r: 1\n  a: 10\n"
    "shapes:\n  tube: {type: cylinder, radius: \"=r\", height: 2}\n"
    "nodes:\n"
    "  - {name: ball, shape: sphere, rotate: {axis: [0, 0, 1], angle: \"=a\"}}\n"
    "  - {name: block, shape: box, translate: [2, 0, 0], rotate: {axis: [0, 1, 0], angle: "
    "\"=a\"}}\n"
    "  - {name: tube, shape: tube, translate: [-2, 0, 0]}\n";

Scene with(const std::string& r, const std::string& a) {
  std::string yaml = kScene;
  yaml.replace(yaml.find("r: 1"), 4, "r: " + r);
  yaml.replace(yaml.find("a: 10"), 5, "a: " + a);
  return test::load(yaml);
}

}  // namespace

TEST_CASE("A reload whose shapes did not change reuses their prototypes", "[serve][accel]") {
  Device device;
  PrototypeCache cache;
  const Scene first = with("1", "10");
  auto one = std::make_unique<InstancedScene>(device, first, 0.0, false, &cache);
  CHECK(cache.size() == 3);
  CHECK(cache.reused() == 0);

  // Another angle moves nodes only: every prototype is the one already built.
  const Scene turned = with("1", "40");
  InstancedScene two(device, turned, 0.0, false, &cache);
  CHECK(cache.reused() == 3);
  for (int p = 0; p < 3; ++p) CHECK(&two.prototype(p) == &one->prototype(p));

  // Another radius changes the tube's triangles: it alone is built again.
  const Scene wider = with("1.5", "40");
  InstancedScene three(device, wider, 0.0, false, &cache);
  CHECK(cache.reused() == 5);
  CHECK(cache.size() == 4);
  CHECK(&three.prototype(0) == &two.prototype(0));
  CHECK(&three.prototype(2) != &two.prototype(2));

  // What no scene holds any more is forgotten.
  one.reset();
  cache.drop_unused();
  CHECK(cache.size() == 4);  // two still holds the narrow tube
}
