// glTF 2.0, in process: importing hand-written files whose poses are known, glTF's
// quaternion order, composition, each interpolation kind checked against values worked
// out by hand, picking an animation, mesh instancing, quantized meshes, matrix nodes.
// What the command line reports of bad files: tests/cli/test_cli_gltf.cpp.
#include <algorithm>

#include "accel/instances.hpp"
#include "geometry/shape_geometry.hpp"
#include "gltf_support.hpp"
#include "loader_support.hpp"
#include "math/interpolation.hpp"
#include "render/renderer.hpp"

using namespace quatray;
using test::cube_mesh;
using test::GltfBuilder;
using test::importing;
using test::TempDir;

namespace {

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
  CHECK(test::same_rotation(n.parent_from_local.rotation, quat_from_axis_angle({0, 1, 0}, kPi / 2),
                            1e-7));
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
  InstancedScene instances(device, s);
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

TEST_CASE("A glTF node given by a matrix gets that matrix's T, R and S", "[gltf]") {
  TempDir dir;
  GltfBuilder b;
  // T(1, 2, 3) · R(90° about x) · S(2, 3, 4), column-major: R·S's columns are 2x, 3z, −4y.
  b.write(dir.file(""), "m",
          "\"scenes\": [{\"nodes\": [0]}], \"nodes\": [{\"name\": \"m\", \"matrix\": "
          "[2, 0, 0, 0, 0, 0, 3, 0, 0, -4, 0, 0, 1, 2, 3, 1]}]");
  const Scene s = importing(dir, "m.gltf");
  const Node& n = test::node_named(s, "model/m");
  CHECK(test::same_rotation(n.parent_from_local.rotation, quat_from_axis_angle({1, 0, 0}, kPi / 2),
                            1e-12));
  CHECK(test::near(n.parent_from_local.scale, Vec3(2, 3, 4), 1e-12));
  CHECK(test::near(n.parent_from_local.translation, Vec3(1, 2, 3), 1e-12));
  const auto p = pose(s, 0);
  const Mat4& m = posed(s, p, "model/m").world_from_local;
  CHECK(test::near(transform_vector(m, {0, 1, 0}), Vec3(0, 0, 3), 1e-12));
  CHECK(test::near(transform_vector(m, {0, 0, 1}), Vec3(0, -4, 0), 1e-12));
  CHECK(test::near(transform_point(m, {1, 0, 0}), Vec3(3, 2, 3), 1e-12));
}
