// include: other files' materials, shapes, lights, params and output defaults, merged
// per name with the including file's own entries winning (scene format, "Includes").
#include <filesystem>

#include "load/loader.hpp"
#include "loader_support.hpp"

using namespace quatray;

namespace {

std::vector<std::string> load_errors(const std::string& path) {
  try {
    load_scene(path);
  } catch (const SceneError& e) {
    return e.messages;
  }
  return {};
}

int material_named(const Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.materials.size(); ++i)
    if (s.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST_CASE("Included entries merge per name; the including file wins, then later includes",
          "[includes]") {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("common"));
  dir.write("common/style.yaml",
            "params: {r: 0.5, phi: 10}\n"
            "materials: {red: {color: [1, 0, 0]}, blue: {color: [0, 0, 1]}}\n"
            "shapes: {ball: {type: sphere, radius: \"=r\"}}\n"
            "output: {width: 160, height: 90}\n"
            "lights: [{direction: [0, -1, -1]}]\n"
            "ambient: 0.3\n");
  dir.write("common/later.yaml", "materials: {red: {color: [0.5, 0, 0]}}\nambient: 0.2\n");
  const std::string scene =
      dir.write("fig.yaml",
                "include: [common/style.yaml, common/later.yaml]\nparams: {r: 2}\n"
                "materials: {blue: {color: [0, 1, 0]}}\noutput: {width: 200}\ncamera: {}\n"
                "nodes: [{shape: ball, material: red}]\n");
  const Scene s = load_scene(scene);
  CHECK(s.output.width == 200);  // its own
  CHECK(s.output.height == 90);  // the include's, per key
  CHECK(s.materials[material_named(s, "blue")].color == Color(0, 1, 0));
  CHECK(s.materials[material_named(s, "red")].color == Color(0.5, 0, 0));  // the later include
  CHECK(s.ambient == Color(0.2));
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].direction == Vec3(0, -1, -1));
  const ShapeDesc& ball = s.shapes[s.nodes[0].shape];
  CHECK(ball.radius == 2.0);  // the include's expression, with the scene's own r
  CHECK(s.input_files.size() == 3);
}

TEST_CASE("Include errors: cycles, keys an include may not hold, missing files, in their files",
          "[includes][errors]") {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("c"));
  dir.write("c/loop.yaml", "include: [../a.yaml]\n");
  const std::string a = dir.write("a.yaml", "include: c/loop.yaml\ncamera: {}\nnodes: []\n");
  auto errors = load_errors(a);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == dir.file("c/loop.yaml") +
                         ":1:11: error: including \"../a.yaml\" closes a cycle: a.yaml -> "
                         "loop.yaml -> a.yaml");
  dir.write("c/bad.yaml", "nodes: []\nmaterials: {m: {color: [1, 2]}}\n");
  const std::string b =
      dir.write("b.yaml", "camera: {}\ninclude: [c/bad.yaml, none.yaml]\nnodes: []\n");
  errors = load_errors(b);
  REQUIRE(errors.size() == 3);
  CHECK(errors[0].find(dir.file("c/bad.yaml") + ":1:1: error: \"nodes\" may not be in an "
                                                "included file") == 0);
  CHECK(errors[1] == dir.file("c/bad.yaml") +
                         ":2:24: error: \"color\" in material \"m\" must be a list of 3 numbers, "
                         "got 2");
  CHECK(errors[2].find(dir.file("b.yaml") + ":2:23: error: the included file \"none.yaml\"") == 0);
}

TEST_CASE("An included file is read only where the scene may read", "[includes][errors]") {
  test::TempDir outside, dir;
  outside.write("style.yaml", "ambient: 1\n");
  const std::string scene =
      dir.write("s.yaml", "include: [" + outside.file("style.yaml") + "]\ncamera: {}\nnodes: []\n");
  const auto errors = load_errors(scene);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].find("may not be read") != std::string::npos);
}
