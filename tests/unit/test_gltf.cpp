// glTF 2.0: importing hand-written files whose poses are known, glTF's quaternion
// order, composition, each interpolation kind checked against values worked out by
// hand, mesh instancing, the quick look, and bad files.
#include <algorithm>
#include <fstream>
#include <iterator>

#include "accel/instances.hpp"
#include "cli_support.hpp"
#include "geometry/shape_geometry.hpp"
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
  CHECK(test::same_rotation(n.parent_from_local.rotation, quat_from_axis_angle({0, 1, 0}, kPi / 2), 1e-7));
  CHECK(n.parent_from_local.translation == Vec3(1, 2, 3));
  CHECK(n.parent_from_local.scale == Vec3(2, 2, 2));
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

namespace {

/// `quatray render FILE` fails with exit 2 and `text` in its messages, writing nothing.
void refused(const TempDir& dir, const std::string& file, const std::string& text) {
  const auto r = quatray_cli("render " + file + " -o " + dir.file("out.png"), dir);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(text) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
}

/// `json` as a .glb holding only its JSON chunk.
std::string write_glb(const TempDir& dir, const std::string& name, std::string json) {
  while (json.size() % 4) json += ' ';
  const auto u32 = [](std::size_t v) {
    const uint32_t x = uint32_t(v);
    return std::string(reinterpret_cast<const char*>(&x), 4);
  };
  return dir.write(name,
                   "glTF" + u32(2) + u32(20 + json.size()) + u32(json.size()) + "JSON" + json);
}

void replace_in(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  std::ofstream(path) << text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("glTF JSON nested past 256 levels is refused before the parser recurses",
          "[gltf][errors]") {
  TempDir dir;
  const std::string head = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ";
  const std::string json = head + std::string(100000, '[') + std::string(100000, ']') + "}";
  const std::string expected =
      "deeper than 256 levels (line 1, column " + std::to_string(head.size() + 256) + ")";
  dir.write("deep.gltf", json);
  refused(dir, dir.file("deep.gltf"),
          "deep.gltf: error: the JSON nests arrays and objects " + expected);  // the quick look
  dir.write("import.yaml", "camera: {}\nnodes:\n  - {name: m, import: deep.gltf}\n");
  refused(dir, dir.file("import.yaml"), expected);
  dir.write("shape.yaml",
            "camera: {}\nshapes:\n  deep: {type: mesh, file: deep.gltf}\nnodes:\n"
            "  - {name: m, shape: deep}\n");
  refused(dir, dir.file("shape.yaml"), expected);
  write_glb(dir, "deep.glb", json);
  refused(dir, dir.file("deep.glb"), "deep.glb: error: the JSON nests arrays and objects");
  // Brackets inside strings (escaped quotes too) are not nesting.
  GltfBuilder b;
  b.write(dir.file(""), "strings",
          "\"nodes\": [{\"name\": \"\\\"" + std::string(300, '[') + "\"}], \"extras\": [[[1]]]");
  CHECK(
      test::node_named(importing(dir, "strings.gltf"), "model/\"" + std::string(300, '[')).parent >=
      0);
}

TEST_CASE("glTF nodes form strict trees: a second parent or a repeated root is an error",
          "[gltf][errors]") {
  TempDir dir;
  const auto file = [&](const std::string& name, const std::string& body) {
    return GltfBuilder().write(dir.file(""), name, body);
  };
  // Each node listing the next twice: 2^depth copies if read per path.
  refused(dir, file("twice", "\"nodes\": [{\"children\": [1, 1]}, {\"children\": [2, 2]}, {}]"),
          "twice.gltf: error: nodes[0] lists nodes[1] twice as a child");
  refused(dir,
          file("two",
               "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"children\": [2]}, "
               "{\"children\": [2]}, {}]"),
          "two.gltf: error: nodes[2] has two parents, nodes[0] and nodes[1]");
  refused(dir, file("roots", "\"scenes\": [{\"nodes\": [0, 1, 0]}], \"nodes\": [{}, {}]"),
          "roots.gltf: error: scenes[0] lists nodes[0] twice among its roots");
  refused(dir,
          file("inner", "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"children\": [1]}, {}]"),
          "inner.gltf: error: scenes[0] lists nodes[1] as a root, but it is a child of nodes[0]");
  refused(dir, file("far", "\"nodes\": [{\"children\": [7]}]"),
          "far.gltf: error: nodes[0].children refers to nodes[7], but the file has 1 nodes");
}

TEST_CASE("A glTF animation channel targeting a missing node is an error", "[gltf][errors]") {
  TempDir dir;
  GltfBuilder b;
  const int times = b.floats({0, 1}, "SCALAR");
  const int up = b.floats({0, 0, 0, 0, 1, 0}, "VEC3");
  b.write(dir.file(""), "lost",
          "\"nodes\": [{\"name\": \"n\"}], \"animations\": [{\"name\": \"rise\", \"samplers\": "
          "[{\"input\": " +
              std::to_string(times) + ", \"output\": " + std::to_string(up) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"translation\"}}, {\"sampler\": 0, \"target\": {\"node\": 5, \"path\": "
              "\"translation\"}}]}]");
  refused(dir, dir.file("lost.gltf"),
          "lost.gltf: error: animations[0].channels[1] (\"rise\") targets nodes[5], but the "
          "file has 1 nodes");
}

TEST_CASE("extensionsRequired: an extension quatray does not read is an error naming it",
          "[gltf][errors]") {
  TempDir dir;
  const auto requiring = [&](const std::string& extension) {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    return b.write(dir.file(""), "needs",
                   "\"extensionsUsed\": [\"" + extension + "\"], \"extensionsRequired\": [\"" +
                       extension + "\"], \"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
  };
  refused(dir, requiring("KHR_draco_mesh_compression"),
          "needs.gltf: error: the file requires the extension KHR_draco_mesh_compression "
          "(Draco-compressed meshes), which quatray does not read");
  refused(dir, requiring("EXT_meshopt_compression"),
          "the file requires the extension EXT_meshopt_compression (meshoptimizer-compressed "
          "buffers), which quatray does not read");
  refused(dir, requiring("EXT_made_up"),
          "the file requires the extension EXT_made_up, which quatray does not read");
  requiring("KHR_mesh_quantization");
  CHECK(load_gltf(dir.file("needs.gltf"), -1).parts.size() == 1);
}

TEST_CASE("A huge accessor count and a buffer uri naming a folder are located errors",
          "[gltf][errors]") {
  TempDir dir;
  {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "count", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    replace_in(path, "\"count\": 8", "\"count\": 4611686018427387904");  // 2^62
    refused(dir, path,
            "count.gltf: error: accessors[0] (meshes[0].primitives[0] POSITION) has count "
            "4611686018427387904, which needs more than 2^64 bytes of bufferViews[0], which "
            "has 96");
  }
  {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "dot", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    replace_in(path, "\"uri\": \"dot.bin\"", "\"uri\": \".\"");
    refused(dir, path, "dot.gltf: error: buffers[0]: its uri names ");
    refused(dir, path, ": it is a folder, not a regular file");
  }
}

TEST_CASE("glTF rotation keys as normalized integers: the spec's conversions",
          "[gltf][animation]") {
  TempDir dir;
  GltfBuilder b;
  const int times = b.floats({0, 1}, "SCALAR");
  // From no turn to 90° about z, and (signed) to −90° about z with the clamped −128.
  const int bytes = b.integers({0, 0, 0, 127, 0, 0, -128, 127}, 5120, "VEC4", true);
  const int ubytes = b.integers({0, 0, 0, 255, 0, 0, 255, 255}, 5121, "VEC4", true);
  const int shorts = b.integers({0, 0, 0, 32767, 0, 0, -32768, 32767}, 5122, "VEC4", true);
  const int ushorts = b.integers({0, 0, 0, 65535, 0, 0, 65535, 65535}, 5123, "VEC4", true);
  const int plain = b.integers({0, 0, 0, 1, 0, 0, 1, 1}, 5120, "VEC4", false);
  std::string samplers, channels, nodes;
  int i = 0;
  for (int output : {bytes, ubytes, shorts, ushorts, plain}) {
    samplers += std::string(i ? ", " : "") + "{\"input\": " + std::to_string(times) +
                ", \"output\": " + std::to_string(output) + "}";
    channels += std::string(i ? ", " : "") + "{\"sampler\": " + std::to_string(i) +
                ", \"target\": {\"node\": " + std::to_string(i) + ", \"path\": \"rotation\"}}";
    nodes += std::string(i ? ", " : "") + "{\"name\": \"n" + std::to_string(i) + "\"}";
    ++i;
  }
  const std::string body = "\"nodes\": [" + nodes + "], \"animations\": [{\"samplers\": [" +
                           samplers + "], \"channels\": [" + channels + "]}]";
  b.write(dir.file(""), "packed", body);
  // Not normalized: glTF 2.0 has no plain integers for rotations.
  refused(dir, dir.file("packed.gltf"),
          "packed.gltf: error: accessors[5] (animations[0].samplers[4] output) must hold floats "
          "or normalized bytes or shorts, got componentType 5120");
  replace_in(dir.file("packed.gltf"),
             ", {\"sampler\": 4, \"target\": {\"node\": 4, \"path\": "
             "\"rotation\"}}",
             "");
  const Scene s = importing(dir, "packed.gltf");
  const auto at = [&](double t, int n) {
    return local_pose(s, test::node_named(s, "model/n" + std::to_string(n)), t).local_rotation;
  };
  for (int n = 0; n < 4; ++n) {
    INFO("node " << n);
    CHECK(test::same_rotation(at(0, n), Quat(1, 0, 0, 0), 1e-7));
    const double sign = n % 2 ? 1 : -1;  // the signed types go to −90°
    CHECK(test::same_rotation(at(1, n), quat_from_axis_angle({0, 0, sign}, kPi / 2), 1e-7));
    CHECK(test::same_rotation(at(0.5, n), quat_from_axis_angle({0, 0, sign}, kPi / 4), 1e-7));
  }
}

TEST_CASE("KHR_mesh_quantization: integer positions and normalized normals", "[gltf]") {
  TempDir dir;
  GltfBuilder b;
  const int position = b.integers({0, 0, 0, 2, 0, 0, 0, -3, 0}, 5122, "VEC3", false);
  const int unit = b.integers({0, 0, 0, 255, 0, 0, 0, 255, 0}, 5121, "VEC3", true);
  const int normal = b.integers({0, 0, 127, 0, 0, -128, 0, 127, 0}, 5120, "VEC3", true);
  const auto write = [&](const std::string& name, const std::string& extension) {
    return b.write(dir.file(""), name,
                   extension +
                       "\"nodes\": [{\"mesh\": 0}, {\"mesh\": 1}], \"meshes\": [{\"primitives\": "
                       "[{\"attributes\": {\"POSITION\": " +
                       std::to_string(position) + ", \"NORMAL\": " + std::to_string(normal) +
                       "}}]}, {\"primitives\": [{\"attributes\": {\"POSITION\": " +
                       std::to_string(unit) + "}}]}]");
  };
  const ShapeGeometry g =
      load_gltf(write("packed",
                      "\"extensionsUsed\": [\"KHR_mesh_quantization\"], \"extensionsRequired\": "
                      "[\"KHR_mesh_quantization\"], "),
                -1);
  REQUIRE(g.parts.size() == 2);
  const TriangleMesh& m = g.parts[0].mesh;
  CHECK(m.positions == std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {0, -3, 0}});
  REQUIRE(m.normals.size() == 3);
  CHECK(m.normals[0] == glm::vec3(0, 0, 1));
  CHECK(m.normals[1] == glm::vec3(0, 0, -1));  // −128 clamps to −1
  CHECK(m.normals[2] == glm::vec3(0, 1, 0));
  CHECK(g.parts[1].mesh.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  // Without the extension, integers are not glTF 2.0 positions.
  CHECK_THROWS_WITH(load_gltf(write("plain", ""), -1),
                    Catch::Contains("plain.gltf: accessors[0] (meshes[0].primitives[0] "
                                    "POSITION) must hold floats, or bytes or shorts with "
                                    "KHR_mesh_quantization, got componentType 5122"));
}

TEST_CASE("A glTF file's buffers are read only where the scene may read", "[gltf][input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("scene"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  GltfBuilder b;
  const std::string mesh = cube_mesh(b);
  const std::string path =
      b.write(dir.file("scene"), "cube", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
  std::filesystem::rename(dir.file("scene/cube.bin"), dir.file("elsewhere/cube.bin"));
  replace_in(path, "\"uri\": \"cube.bin\"", "\"uri\": \"../elsewhere/cube.bin\"");
  const std::string imported =
      dir.write("scene/import.yaml", "camera: {}\nnodes: [{import: cube.gltf}]\n");
  const std::string shaped =
      dir.write("scene/shape.yaml",
                "camera: {}\nshapes: {c: {type: mesh, file: cube.gltf}}\nnodes: [{shape: c}]\n");
  for (const std::string& scene : {imported, shaped}) {
    const quatray::test::Run r = quatray::test::quatray_cli("explain " + scene, dir);
    CHECK(r.status == 2);
    CHECK(r.err.find("buffers[0]: its uri names ") != std::string::npos);
    CHECK(r.err.find("it is outside the folders a scene may read") != std::string::npos);
    CHECK(quatray::test::quatray_cli("explain " + scene + " --allow-path " + dir.file("elsewhere"),
                                     dir)
              .status == 0);
  }
}

TEST_CASE("A glTF node given by a matrix gets that matrix's T, R and S", "[gltf]") {
  TempDir dir;
  GltfBuilder b;
  // T(1, 2, 3) · R(90° about x) · S(2, 3, 4), column-major: R·S's columns are 2x, 3z, −4y.
  b.write(dir.file(""), "m",
          "\"scenes\": [{\"nodes\": [0]}], \"nodes\": [{\"name\": \"m\", \"matrix\": "
          "[2, 0, 0, 0, 0, 0, 3, 0, 0, -4, 0, 0, 1, 2, 3, 1]}]");
  const Scene s = importing(dir, "m.gltf");
  const Node& n = test::node_named(s, "model/m");
  CHECK(test::same_rotation(n.parent_from_local.rotation, quat_from_axis_angle({1, 0, 0}, kPi / 2), 1e-12));
  CHECK(test::near(n.parent_from_local.scale, Vec3(2, 3, 4), 1e-12));
  CHECK(test::near(n.parent_from_local.translation, Vec3(1, 2, 3), 1e-12));
  const auto p = pose(s, 0);
  const Mat4& m = posed(s, p, "model/m").world_from_local;
  CHECK(test::near(transform_vector(m, {0, 1, 0}), Vec3(0, 0, 3), 1e-12));
  CHECK(test::near(transform_vector(m, {0, 0, 1}), Vec3(0, -4, 0), 1e-12));
  CHECK(test::near(transform_point(m, {1, 0, 0}), Vec3(3, 2, 3), 1e-12));
}
