// Loading valid scenes: every key of the format's static part, defaults, inheritance.
#include "loader_support.hpp"

using namespace quatray;
using test::load;
using test::near;
using test::same_rotation;

TEST_CASE("Defaults of the format", "[loader]") {
  const Scene s = load("camera: {}\nnodes: []\n");
  CHECK(s.format == 1);
  CHECK(s.output.width == 960);
  CHECK(s.output.height == 540);
  CHECK(s.output.samples == 16);
  CHECK(s.output.max_depth == 4);
  CHECK_FALSE(s.output.alpha);
  CHECK(s.camera.position == Vec3(0, 0, 10));
  CHECK(s.camera.fov_degrees == 40);
  CHECK(s.camera.projection == Projection::Perspective);
  CHECK(s.camera.height == 10);
  CHECK(s.ambient == Color(0.05));
  CHECK(s.background.top == Color(0.0));
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].type == LightType::Directional);
  CHECK(s.lights[0].direction == Vec3(-1, -2, -1.5));
  CHECK(s.lights[0].intensity == 1);
  CHECK(s.lights[0].shadows);
  REQUIRE(s.materials.size() == 1);
  CHECK(s.materials[0].name == "default");
  CHECK(s.materials[0].diffuse == 0.9);
  CHECK(s.materials[0].shininess == 32);
  CHECK(s.name == "test");
}

TEST_CASE("Every top-level and camera key is read", "[loader]") {
  const Scene s = load(R"(
format: 1
output: {width: 320, height: 200, samples: 4, max_depth: 2, file: out/x.png, frames: out/x/f_##.png, alpha: true}
background: {top: [0.1, 0.2, 0.3], bottom: [0.4, 0.5, 0.6]}
ambient: [0.1, 0.2, 0.3]
camera: {position: [1, 2, 3], look_at: [0, 1, 0], up: [0, 0, 1], fov: 55, projection: orthographic, height: 6, shutter: 0.5}
lights:
  - {type: point, position: [1, 5, 2], color: [1, 0.5, 0.25], intensity: 20, shadows: false}
  - {type: directional, direction: [0, -1, 0]}
animation: {duration: 2, fps: 30}
nodes: []
)");
  CHECK(s.output.width == 320);
  CHECK(s.output.samples == 4);
  CHECK(s.output.max_depth == 2);
  CHECK(s.output.file == "out/x.png");
  CHECK(s.output.frames == "out/x/f_##.png");
  CHECK(s.output.alpha);
  CHECK(s.background.bottom == Color(0.4, 0.5, 0.6));
  CHECK(s.ambient == Color(0.1, 0.2, 0.3));
  CHECK(s.camera.up == Vec3(0, 0, 1));
  CHECK(s.camera.fov_degrees == 55);
  CHECK(s.camera.projection == Projection::Orthographic);
  CHECK(s.camera.height == 6);
  CHECK(s.camera.shutter == 0.5);
  REQUIRE(s.lights.size() == 2);
  CHECK(s.lights[0].type == LightType::Point);
  CHECK(s.lights[0].color == Color(1, 0.5, 0.25));
  CHECK_FALSE(s.lights[0].shadows);
  CHECK(s.lights[1].direction == Vec3(0, -1, 0));
  CHECK(s.animation.duration == 2);
  CHECK(s.animation.fps == 30);
}

TEST_CASE("A plain background colour and a number for ambient; lights: [] means none", "[loader]") {
  const Scene s =
      load("background: [0.2, 0.3, 0.4]\nambient: 0.25\nlights: []\ncamera: {}\nnodes: []\n");
  CHECK(s.background.top == Color(0.2, 0.3, 0.4));
  CHECK(s.background.bottom == Color(0.2, 0.3, 0.4));
  CHECK(s.ambient == Color(0.25));
  CHECK(s.lights.empty());
}

TEST_CASE("Materials and shapes by name; built-ins always exist", "[loader]") {
  const Scene s = load(R"(
camera: {}
materials:
  red: {color: [1, 0, 0], diffuse: 0.7, specular: 0.3, shininess: 8, reflect: 0.5, pattern: checker, color2: [0, 0, 1], scale: 4}
  default: {color: [0.5, 0.5, 0.5]}
shapes:
  ring: {type: torus, major: 2, minor: 0.1, segments: [64, 16]}
  slab: {type: box, size: [2, 0.5, 1]}
  pole: {type: cylinder, radius: 0.1, height: 3, segments: 32}
nodes:
  - {name: a, shape: ring, material: red}
  - {name: b, shape: slab}
  - {name: c, shape: torus}
  - {name: d, shape: axes}
)");
  const Material& red = s.materials[test::node_named(s, "a").material];
  CHECK(red.name == "red");
  CHECK(red.reflect == 0.5);
  CHECK(red.pattern == Pattern::Checker);
  CHECK(red.color2 == Color(0, 0, 1));
  CHECK(red.pattern_scale == 4);
  CHECK(s.materials[test::node_named(s, "b").material].color == Color(0.5));  // redefined default
  const ShapeDesc& ring = s.shapes[test::node_named(s, "a").shape];
  CHECK(ring.type == ShapeType::Torus);
  CHECK(ring.major == 2);
  CHECK(ring.segments == std::array<int, 2>{64, 16});
  CHECK(s.shapes[test::node_named(s, "b").shape].size == Vec3(2, 0.5, 1));
  CHECK(s.shapes[test::node_named(s, "c").shape].name == "torus");
  CHECK(s.shapes[test::node_named(s, "d").shape].type == ShapeType::Axes);
}

TEST_CASE("Children inherit the material of the nearest parent that names one", "[loader]") {
  const Scene s = load(R"(
camera: {}
materials: {red: {color: [1, 0, 0]}, blue: {color: [0, 0, 1]}}
nodes:
  - name: root
    material: red
    children:
      - name: kid
        shape: sphere
        children:
          - {name: grandkid, shape: box, material: blue, children: [{name: leaf, shape: cone}]}
  - {name: plain, shape: sphere}
)");
  CHECK(s.materials[test::node_named(s, "kid").material].name == "red");
  CHECK(s.materials[test::node_named(s, "grandkid").material].name == "blue");
  CHECK(s.materials[test::node_named(s, "leaf").material].name == "blue");
  CHECK(s.materials[test::node_named(s, "plain").material].name == "default");
}

TEST_CASE("Unnamed nodes are named by their path", "[loader]") {
  const Scene s = load("camera: {}\nnodes:\n  - {}\n  - {}\n  - children: [{}, {shape: sphere}]\n");
  REQUIRE(s.nodes.size() == 5);
  CHECK(s.nodes[2].name == "nodes[2]");
  CHECK(s.nodes[4].name == "nodes[2].children[1]");
  CHECK(s.nodes[4].parent == 2);
}

TEST_CASE("All rotation forms give the same world transform as their equivalents",
          "[loader][forms]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - {name: axis, rotate: {axis: [0, 0, 1], angle: -90}}
  - {name: quat, rotate: {quaternion: [0.7071067811865476, 0, 0, -0.7071067811865476]}}
  - {name: quatmap, rotate: {quaternion: {w: 0.7071067811865476, x: 0, y: 0, z: -0.7071067811865476}}}
  - {name: unnormalised, rotate: {quaternion: [2, 0, 0, -2]}}
  - {name: euler, rotate: {euler: [0, 0, -90]}}
  - {name: matrix, rotate: {matrix: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}}
  - {name: listed, rotate: [{axis: [0, 0, 1], angle: -30}, {euler: [0, 0, -60], order: ZYX}]}
)");
  const auto posed = pose(s, 0);
  const Mat4 reference = posed[0].world_from_local;
  for (std::size_t n = 1; n < s.nodes.size(); ++n) {
    INFO(s.nodes[n].name);
    CHECK(same_rotation(s.nodes[n].parent_from_local.rotation, s.nodes[0].parent_from_local.rotation, 1e-12));
    for (int c = 0; c < 4; ++c)
      CHECK(near(Vec3(posed[n].world_from_local[c]), Vec3(reference[c]), 1e-12));
  }
}

TEST_CASE("A rotation list applies first to last; Euler orders differ", "[loader][forms]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - {name: ab, rotate: [{axis: [1, 0, 0], angle: 90}, {axis: [0, 1, 0], angle: 90}]}
  - {name: xyz, rotate: {euler: [90, 90, 0]}}
  - {name: zyx, rotate: {euler: [90, 90, 0], order: ZYX}}
)");
  const Quat x90 = quat_from_axis_angle({1, 0, 0}, kPi / 2),
             y90 = quat_from_axis_angle({0, 1, 0}, kPi / 2);
  CHECK(same_rotation(test::node_named(s, "ab").parent_from_local.rotation, y90 * x90));
  CHECK(same_rotation(test::node_named(s, "xyz").parent_from_local.rotation, y90 * x90));
  CHECK(same_rotation(test::node_named(s, "zyx").parent_from_local.rotation, x90 * y90));
}

TEST_CASE("Node transforms are T · R · S and world = parent · local", "[loader][hierarchy]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - name: parent
    translate: [1, 0, 0]
    rotate: {axis: [0, 0, 1], angle: 90}
    scale: 2
    children:
      - {name: child, translate: [1, 0, 0], rotate: {axis: [1, 0, 0], angle: 90}, scale: [1, 2, 3]}
)");
  const auto posed = pose(s, 0);
  const int child = test::index_named(s, "child");
  // The child's origin: (1,0,0) scaled by 2 → (2,0,0), turned 90° about z → (0,2,0), + (1,0,0).
  CHECK(near(Vec3(posed[child].world_from_local[3]), Vec3(1, 2, 0), 1e-12));
  CHECK(same_rotation(posed[child].world_rotation, quat_from_axis_angle({0, 0, 1}, kPi / 2) *
                                                       quat_from_axis_angle({1, 0, 0}, kPi / 2)));
  // The child's local z axis (scale 3), turned 90° about x → −y·3, scaled 2, turned about z → +x·6.
  CHECK(near(transform_vector(posed[child].world_from_local, {0, 0, 1}), Vec3(6, 0, 0), 1e-12));
}

TEST_CASE("JSON scenes load through the same loader", "[loader][json]") {
  const Scene s = test::load(R"({
  "format": 1,
  "camera": {"position": [0, 0, 5], "fov": 30},
  "materials": {"m": {"color": [1, 0, 0]}},
  "nodes": [{"name": "ball", "shape": "sphere", "material": "m", "rotate": {"axis": [0, 1, 0], "angle": 45}}]
})");
  CHECK(s.camera.fov_degrees == 30);
  CHECK(same_rotation(s.nodes[0].parent_from_local.rotation, quat_from_axis_angle({0, 1, 0}, kPi / 4)));
}

TEST_CASE("YAML anchors and aliases repeat a value", "[loader]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - {name: a, rotate: &tilt {axis: [1, 0, 0], angle: 30}, translate: &up [0, 1, 0]}
  - {name: b, rotate: *tilt, translate: *up}
)");
  CHECK(same_rotation(s.nodes[0].parent_from_local.rotation, s.nodes[1].parent_from_local.rotation, 0));
  CHECK(s.nodes[1].parent_from_local.translation == Vec3(0, 1, 0));
}

TEST_CASE("Mesh files resolve against the scene's folder", "[loader][mesh]") {
  test::TempDir dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path =
      dir.write("scene.yaml",
                "camera: {}\nshapes: {tri: {type: mesh, file: tri.obj}}\nnodes: [{shape: tri}]\n");
  const Scene s = load_scene(path);
  CHECK(s.shapes[s.nodes[0].shape].file == dir.file("tri.obj"));
}

TEST_CASE("Extensions for lecture scenes: output.time, shorter_arc, euler_order", "[loader]") {
  const Scene s = test::load(
      "output: {time: 1.5}\ncamera: {}\nnodes:\n"
      "  - {name: a, animate: {keys: [{time: 0, rotate: {axis: [0, 1, 0], angle: 0}}], "
      "shorter_arc: false}}\n"
      "  - {name: b, shape: arrow, scatter: {count: 2, within: [[0, 0, 0], [0, 0, 0]], "
      "orientation: euler, euler_order: YXZ}}\n");
  CHECK(s.output.time == 1.5);
  CHECK_FALSE(s.motions.at(0).shorter_arc);
  CHECK(s.instance_sets.at(0).size() == 2);
  CHECK(s.instance_sets[0].positions[1] == glm::vec3(0.0f));  // an empty box is one point
}
