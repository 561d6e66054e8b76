// glTF 2.0: importing hand-written files whose poses are known, glTF's quaternion
// order, composition, each interpolation kind checked against values worked out by
// hand, mesh instancing, the quick look, and bad files.
#include <algorithm>

#include "accel/instances.hpp"
#include "cli_support.hpp"
#include "gltf_support.hpp"
#include "loader_support.hpp"
#include "math/interpolation.hpp"
#include "render/renderer.hpp"

using namespace quatray;
using test::GltfBuilder;
using test::quatray_cli;
using test::TempDir;

namespace {

/// A unit cube's triangles (8 corners, 12 triangles), as a mesh JSON fragment.
std::string cube_mesh(GltfBuilder& b, int material = -1) {
  std::vector<float> corners;
  for (int i = 0; i < 8; ++i)
    corners.insert(corners.end(),
                   {i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f});
  const int position = b.floats(corners, "VEC3");
  const int index = b.indices({0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5});
  return "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(position) +
         "}, \"indices\": " + std::to_string(index) +
         (material >= 0 ? ", \"material\": " + std::to_string(material) : std::string()) + "}]}";
}

/// A scene importing `file` under a node named "model".
Scene importing(const TempDir& dir, const std::string& file, const std::string& extra = "") {
  const std::string scene = dir.write(
      "scene.yaml", "camera: {}\nnodes:\n  - {name: model, import: " + file + extra + "}\n");
  try {
    return load_scene(scene);
  } catch (const SceneError& e) {
    for (const auto& line : e.messages) UNSCOPED_INFO(line);
    throw;
  }
}

const PosedNode& posed(const Scene& s, const std::vector<PosedNode>& p, const std::string& name) {
  return p[std::size_t(test::index_named(s, name))];
}

}  // namespace

TEST_CASE("glTF rotations are [x, y, z, w]: scalar last", "[gltf]") {
  TempDir dir;
  GltfBuilder b;
  b.write(dir.file(""), "turn",
          "\"scenes\": [{\"nodes\": [0]}], \"nodes\": [{\"name\": \"quarter\", "
          "\"rotation\": [0, 0.7071068, 0, 0.7071068], \"translation\": [1, 2, 3], "
          "\"scale\": [2, 2, 2]}]");
  const Scene s = importing(dir, "turn.gltf");
  const Node& n = test::node_named(s, "model/quarter");
  CHECK(test::same_rotation(n.local.rotation, quat_from_axis_angle({0, 1, 0}, kPi / 2), 1e-7));
  CHECK(n.local.translation == Vec3(1, 2, 3));
  CHECK(n.local.scale == Vec3(2, 2, 2));
  CHECK(n.parent == test::index_named(s, "model"));
}

TEST_CASE("A three-level glTF hierarchy composes parent first", "[gltf]") {
  TempDir dir;
  GltfBuilder b;
  // A: 90° about z at (1, 0, 0); B: 90° about x at (0, 2, 0) in A; C: at (0, 0, 3) in B.
  b.write(dir.file(""), "chain",
          "\"scene\": 0, \"scenes\": [{\"nodes\": [0]}], \"nodes\": ["
          "{\"name\": \"A\", \"translation\": [1, 0, 0], \"rotation\": [0, 0, 0.7071068, "
          "0.7071068], \"children\": [1]},"
          "{\"name\": \"B\", \"translation\": [0, 2, 0], \"rotation\": [0.7071068, 0, 0, "
          "0.7071068], \"children\": [2]},"
          "{\"name\": \"C\", \"translation\": [0, 0, 3]}]");
  const Scene s = importing(dir, "chain.gltf");
  const auto p = pose(s, 0);
  // By hand: B's origin is A's (1,0,0) plus R_z(90°)(0,2,0) = (-2,0,0): (-1, 0, 0).
  // C's offset (0,0,3) turns by R_x(90°) to (0,-3,0), then by R_z(90°) to (3,0,0).
  CHECK(test::near(Vec3(posed(s, p, "model/B").world_from_local[3]), Vec3(-1, 0, 0), 1e-6));
  CHECK(test::near(Vec3(posed(s, p, "model/C").world_from_local[3]), Vec3(2, 0, 0), 1e-6));
  const Quat expected =
      quat_from_axis_angle({0, 0, 1}, kPi / 2) * quat_from_axis_angle({1, 0, 0}, kPi / 2);
  CHECK(test::same_rotation(posed(s, p, "model/C").world_rotation, expected, 1e-6));
}

TEST_CASE("glTF animation samplers: STEP, LINEAR, CUBICSPLINE against hand-worked values",
          "[gltf][animation]") {
  TempDir dir;
  GltfBuilder b;
  const int times3 = b.floats({0, 1, 2}, "SCALAR");
  const int times2 = b.floats({0, 2}, "SCALAR");
  const int step_values = b.floats({0, 0, 0, 5, 0, 0, 9, 0, 0}, "VEC3");
  const int linear_values = b.floats({0, 0, 0, 4, 8, 0, 4, 8, 4}, "VEC3");
  // From no rotation to −(90° about y): slerp must take the shorter arc (via +q).
  const int turn = b.floats({0, 0, 0, 1, 0, -0.7071068f, 0, -0.7071068f}, "VEC4");
  // Hermite from (0,0,0) to (1,0,0) over 2 s, out-tangent (1,0,0)/s, in-tangent 0:
  // each key as in-tangent, value, out-tangent.
  const int spline = b.floats({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");
  // A rotation spline: 0° to 90° about z, zero tangents, normalised at the end.
  const int spline_rotation = b.floats(
      {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.7071068f, 0.7071068f, 0, 0, 0, 0},
      "VEC4");
  char samplers[1024];
  std::snprintf(samplers, sizeof samplers,
                "[{\"input\": %d, \"output\": %d, \"interpolation\": \"STEP\"},"
                "{\"input\": %d, \"output\": %d},"
                "{\"input\": %d, \"output\": %d, \"interpolation\": \"LINEAR\"},"
                "{\"input\": %d, \"output\": %d, \"interpolation\": \"CUBICSPLINE\"},"
                "{\"input\": %d, \"output\": %d, \"interpolation\": \"CUBICSPLINE\"}]",
                times3, step_values, times3, linear_values, times2, turn, times2, spline, times2,
                spline_rotation);
  b.write(dir.file(""), "moves",
          "\"scenes\": [{\"nodes\": [0, 1, 2, 3, 4]}], \"nodes\": [{\"name\": \"step\"}, "
          "{\"name\": \"linear\"}, {\"name\": \"slerp\"}, {\"name\": \"spline\"}, "
          "{\"name\": \"spin\"}], \"animations\": [{\"name\": \"all\", \"samplers\": " +
              std::string(samplers) +
              ", \"channels\": ["
              "{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": \"translation\"}},"
              "{\"sampler\": 1, \"target\": {\"node\": 1, \"path\": \"translation\"}},"
              "{\"sampler\": 2, \"target\": {\"node\": 2, \"path\": \"rotation\"}},"
              "{\"sampler\": 3, \"target\": {\"node\": 3, \"path\": \"translation\"}},"
              "{\"sampler\": 4, \"target\": {\"node\": 4, \"path\": \"rotation\"}}]}]");
  const Scene s = importing(dir, "moves.gltf");
  const auto at = [&](double t, const std::string& name) {
    return local_pose(s, test::node_named(s, "model/" + name), t);
  };
  // STEP holds each key until the next; before the first and after the last, clamped.
  CHECK(at(0.99, "step").local_translation == Vec3(0, 0, 0));
  CHECK(at(1.0, "step").local_translation == Vec3(5, 0, 0));
  CHECK(at(1.5, "step").local_translation == Vec3(5, 0, 0));
  CHECK(at(7.0, "step").local_translation == Vec3(9, 0, 0));
  // LINEAR (the default) lerps: a quarter of the way, then half of the second interval.
  CHECK(test::near(at(0.25, "linear").local_translation, Vec3(1, 2, 0), 1e-6));
  CHECK(test::near(at(1.5, "linear").local_translation, Vec3(4, 8, 2), 1e-6));
  // LINEAR rotation: slerp along the shorter arc, so halfway is 45° about +y.
  CHECK(test::same_rotation(at(1.0, "slerp").local_rotation,
                            quat_from_axis_angle({0, 1, 0}, kPi / 4), 1e-6));
  // CUBICSPLINE: p(u) = h00 p0 + h10 Δt m0 + h01 p1 + h11 Δt m1 with Δt = 2: at u = 1/2,
  // 0.5·0 + 0.125·2·1 + 0.5·1 + (−0.125)·2·0 = 0.75; at u = 1/4: 0.84375·0 +
  // 0.140625·2 + 0.15625·1 = 0.4375.
  CHECK(at(1.0, "spline").local_translation.x == Approx(0.75).margin(1e-6));
  CHECK(at(0.5, "spline").local_translation.x == Approx(0.4375).margin(1e-6));
  // A rotation spline is normalised: zero tangents, halfway the lerp of the two
  // quaternions, made unit: 45° about z.
  const Quat mid = at(1.0, "spin").local_rotation;
  CHECK(glm::length(mid) == Approx(1.0));
  CHECK(test::same_rotation(mid, quat_from_axis_angle({0, 0, 1}, kPi / 4), 1e-6));
}

TEST_CASE("animation: NAME picks one of the file's animations; a wrong name is an error",
          "[gltf][animation]") {
  TempDir dir;
  GltfBuilder b;
  const int times = b.floats({0, 1}, "SCALAR");
  const int up = b.floats({0, 0, 0, 0, 1, 0}, "VEC3");
  const int right = b.floats({0, 0, 0, 1, 0, 0}, "VEC3");
  b.write(dir.file(""), "two",
          "\"nodes\": [{\"name\": \"n\"}], \"animations\": ["
          "{\"name\": \"rise\", \"samplers\": [{\"input\": " +
              std::to_string(times) + ", \"output\": " + std::to_string(up) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"translation\"}}]},"
              "{\"name\": \"slide\", \"samplers\": [{\"input\": " +
              std::to_string(times) + ", \"output\": " + std::to_string(right) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"translation\"}}]}]");
  const Scene s = importing(dir, "two.gltf", ", animation: rise");
  CHECK(local_pose(s, test::node_named(s, "model/n"), 1).local_translation == Vec3(0, 1, 0));
  try {
    importing(dir, "two.gltf", ", animation: rize");
    FAIL("a wrong animation name loaded");
  } catch (const SceneError& e) {
    CHECK(e.messages.front().find("no animation \"rize\" in ") != std::string::npos);
    CHECK(e.messages.front().find("(did you mean \"rise\"?)") != std::string::npos);
  }
}

TEST_CASE("A glTF mesh used by two nodes is one prototype, and renders with its colour",
          "[gltf][render]") {
  TempDir dir;
  GltfBuilder b;
  const std::string mesh = cube_mesh(b, 0);
  b.write(dir.file(""), "twins",
          "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"name\": \"left\", \"mesh\": 0, "
          "\"translation\": [-1, 0, 0]}, {\"name\": \"right\", \"mesh\": 0, \"translation\": "
          "[1, 0, 0]}], \"meshes\": [" +
              mesh +
              "], \"materials\": [{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0.9, 0.1, "
              "0.1, 1]}}]");
  const Scene s = load_scene(dir.write(
      "scene.yaml",
      "output: {width: 64, height: 32, samples: 1}\ncamera: {position: [0, 0, 6], fov: 40}\n"
      "ambient: 1\nlights: []\nnodes:\n  - {name: model, import: twins.gltf}\n"));
  const int left = test::node_named(s, "model/left").shape;
  CHECK(left >= 0);
  CHECK(test::node_named(s, "model/right").shape == left);
  CHECK(std::count_if(s.shapes.begin(), s.shapes.end(),
                      [](const ShapeDesc& d) { return d.gltf_mesh >= 0; }) == 1);
  Device device;
  InstancedScene instances(device, s, pose(s, 0));
  CHECK(instances.prototype_count() == 1);  // only the one mesh gets built
  RenderSettings settings{64, 32, 1, 0, false, 0};
  RenderStats stats;
  const Image image = render(s, instances, settings, stats);
  // The cubes' centres, x = ±1 at 6 units with a 40° fov (2.18 units up, 4.37 across
  // from the centre), land at pixels 32 ± 7.3.
  for (int x : {25, 39}) {
    const glm::vec4 p = image.at(x, 16);
    CHECK(p.r == Approx(0.9f).margin(0.01));  // base colour, lit by the ambient 1
    CHECK(p.g == Approx(0.1f).margin(0.01));
  }
  CHECK(image.at(32, 16).r == 0.0f);  // background between them
}

TEST_CASE("quatray explain/render model.gltf: the quick look", "[gltf][cli]") {
  TempDir dir;
  GltfBuilder b;
  const std::string mesh = cube_mesh(b);
  const int times = b.floats({0, 2}, "SCALAR");
  const int turn = b.floats({0, 0, 0, 1, 0, 0.7071068f, 0, 0.7071068f}, "VEC4");
  b.write(dir.file(""), "box",
          "\"nodes\": [{\"name\": \"box\", \"mesh\": 0}], \"meshes\": [" + mesh +
              "], \"animations\": [{\"samplers\": [{\"input\": " + std::to_string(times) +
              ", \"output\": " + std::to_string(turn) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"rotation\"}}]}]");
  const auto r = quatray_cli("explain " + dir.file("box.gltf") + " --time 1", dir);
  REQUIRE(r.status == 0);
  // Halfway through the animation: 45° about y.
  CHECK(r.out.find("box/box\n  local q = [0.923880, 0.000000, 0.382683, 0.000000]") !=
        std::string::npos);
  const auto still = quatray_cli(
      "render " + dir.file("box.gltf") + " -o " + dir.file("box.png") + " --width 96 --height 54",
      dir);
  CHECK(still.status == 0);
  CHECK(std::filesystem::exists(dir.file("box.png")));
  const auto moving = quatray_cli("animate " + dir.file("box.gltf") + " -o " +
                                      dir.file("f/f_##.png") + " --width 32 --height 18 --fps 2",
                                  dir);
  CHECK(moving.status == 0);
  CHECK(std::filesystem::exists(dir.file("f/f_03.png")));  // 2 s at 2 fps: frames 0-3
  CHECK_FALSE(std::filesystem::exists(dir.file("f/f_04.png")));
}

TEST_CASE("Bad glTF files name the file and the element, exit 2, write nothing", "[gltf][errors]") {
  TempDir dir;
  const auto fails_with = [&](const std::string& model, const std::string& text) {
    const auto r = quatray_cli("render " + model + " -o " + dir.file("out.png"), dir);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(text) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
  };
  {  // the .bin shorter than its buffer views
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    b.write(dir.file(""), "short", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]", 40);
    fails_with(dir.file("short.gltf"), "short.gltf: error: File size mismatch");
    fails_with(dir.file("short.gltf"), "short.bin, requestedBytes 168, but got 40");
  }
  {  // an index past the vertices
    GltfBuilder b;
    const int position = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int index = b.indices({0, 1, 7});
    b.write(dir.file(""), "index",
            "\"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": "
            "{\"POSITION\": " +
                std::to_string(position) + "}, \"indices\": " + std::to_string(index) + "}]}]");
    fails_with(dir.file("index.gltf"),
               "index.gltf: error: meshes[0].primitives[0] indices: index 7 is out of range "
               "(the primitive has 3 vertices)");
  }
  {  // an accessor of the wrong type for positions
    GltfBuilder b;
    const int position = b.floats({0, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
    b.write(dir.file(""), "type",
            "\"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": "
            "{\"POSITION\": " +
                std::to_string(position) + "}}]}]");
    fails_with(dir.file("type.gltf"),
               "type.gltf: error: accessors[0] (meshes[0].primitives[0] "
               "POSITION) must be of 3 components per element, but is VEC4");
  }
  {  // the .bin missing
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "lost", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    std::filesystem::remove(dir.file("lost.bin"));
    fails_with(path, "lost.gltf: error: ");
    fails_with(path, "lost.bin");
  }
  {  // in a scene's import: the glTF problem, then where the scene imports it
    dir.write("scene.yaml", "camera: {}\nnodes:\n  - {name: m, import: lost.gltf}\n");
    fails_with(dir.file("scene.yaml"), "scene.yaml:3:23: note: imported by node \"m\" here");
  }
}
