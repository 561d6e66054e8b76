// Hardening of the scene loader (issue 18): YAML alias bombs, long mappings, locations
// through aliases and after syntax errors, numbers at the ends of double precision, Euler
// unwrapping along the whole key list and the order of a scattered copy's spin.
#include <regex>

#include "gltf_support.hpp"
#include "loader_support.hpp"
#include "math/interpolation.hpp"

using namespace quatray;
using test::errors_of;
using test::first_error;
using test::near;
using test::same_rotation;

namespace {

/// A "billion laughs": anchor a0 holds ten scalars, each a(k) ten aliases of a(k−1), one
/// level a line from line `first_line`, under `key` (and `nodes` given).
std::string alias_bomb(int levels, const std::string& key) {
  std::string text =
      "camera: {}\nnodes: []\n" + key + ":\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < levels; ++k) {
    text += "  a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", *a" : "*a") + std::to_string(k - 1);
    text += "]\n";
  }
  return text;
}

Vec3 z_axis() {
  return {0, 0, 1};
}

}  // namespace

TEST_CASE("Aliases that expand far beyond the text are refused at the alias", "[yaml][limits]") {
  // 10⁶ repeated events from 70 written ones: refused at the third alias of line 8,
  // where the repeats pass 100 000, before any of the work; also under an unknown key.
  // Without the budget this test does not end (and would exhaust memory first).
  for (const std::string key : {"bomb", "labels"}) {
    const auto errors = errors_of(alias_bomb(6, key));
    const std::string refused =
        "test.yaml:8:22: error: alias *a3 expands too far: the aliases "
        "would repeat more than 100000 events";
    REQUIRE_FALSE(errors.empty());
    CHECK(std::any_of(errors.begin(), errors.end(),
                      [&](const std::string& e) { return e.rfind(refused, 0) == 0; }));
  }
  // Seven levels (10⁷ events from 500 bytes) stop as soon.
  CHECK(errors_of(alias_bomb(7, "bomb")).back().rfind("test.yaml:8:22: error: alias *a3", 0) == 0);
}

TEST_CASE("The alias budget grows with the text", "[yaml][limits]") {
  // 20 000 nodes repeating a rotation: 200 000 repeated events, more than the floor of
  // 100 000 but less than 10 per event written.
  std::string text = "camera: {}\nnodes:\n  - {name: n, rotate: &r {axis: [0, 0, 1], angle: 30}}\n";
  for (int i = 0; i < 20000; ++i) text += "  - {name: n" + std::to_string(i) + ", rotate: *r}\n";
  const Scene s = test::load(text);
  CHECK(s.nodes.size() == 20001);
  CHECK(same_rotation(s.nodes.back().parent_from_local.rotation,
                      quat_from_axis_angle(z_axis(), kPi / 6)));
}

TEST_CASE("Duplicate keys in a long mapping are found in linear time", "[errors][limits]") {
  // 100 000 materials (quadratic, this took about 30 s), the last a duplicate.
  std::string text = "camera: {}\nnodes: []\nmaterials:\n";
  for (int i = 0; i < 100000; ++i) text += "  m" + std::to_string(i) + ": {}\n";
  text += "  m77: {}\n";
  // No time is asserted (speed belongs in bench/): a quadratic check shows as this
  // test's time in CTest's report.
  const auto errors = errors_of(text);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "test.yaml:100004:3: error: duplicate key \"m77\" in materials");
  // Short mappings keep the same message.
  CHECK(first_error("camera: {fov: 30, fov: 40}\nnodes: []\n") ==
        "test.yaml:1:19: error: duplicate key \"fov\" in camera");
}

TEST_CASE("Many parameters, and many uses of them, load in linear time", "[errors][limits]") {
  // 100 000 params, each used by $NAME and in an expression, the last declared twice:
  // merging them, substituting and binding names scanned every parameter per one
  // (80 000 took 35 s). As above, the time shows in CTest's report, not in a check.
  constexpr int kCount = 100000;
  std::string text = "params:\n";
  for (int i = 0; i < kCount; ++i)
    text += "  p" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  text += "  p5: 1\ncamera: {}\nnodes:\n";
  for (int i = 0; i < kCount; i += 1000)
    text +=
        "  - {translate: [$p" + std::to_string(i) + ", \"=p" + std::to_string(i + 1) + "\", 0]}\n";
  const auto errors = errors_of(text);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "test.yaml:" + std::to_string(kCount + 2) +
                         ":3: error: duplicate key \"p5\" in \"params\"");
}

TEST_CASE("A duplicate node made through an alias is reported at the alias", "[errors][yaml]") {
  const auto errors = errors_of("camera: {}\nnodes:\n  - &n {name: a, shape: sphere}\n  - *n\n");
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "test.yaml:4:5: error: duplicate node name \"a\"");
  CHECK(errors[1] == "test.yaml:3:15: note: node \"a\" is first defined here");
}

TEST_CASE("Every error after a syntax error has a location", "[errors][yaml]") {
  // A tab-indented list: libyaml stops at the tab; what the loader then misses (the list)
  // is reported at the same place, not as "test.yaml: error: ...".
  for (const std::string text :
       {"camera: {}\nnodes:\n\t- {name: a}\n", "camera: {}\nnodes:\n  - {name: a}\n\t- b\n",
        "camera: {fov: [1, 2\n"}) {
    const auto errors = errors_of(text);
    REQUIRE_FALSE(errors.empty());
    for (const auto& e : errors) {
      INFO(e);
      CHECK(std::regex_search(e, std::regex("^test\\.yaml:[0-9]+:[0-9]+: error: ")));
    }
  }
  CHECK(errors_of("camera: {}\nnodes:\n\t- {name: a}\n").at(0) ==
        "test.yaml:3:1: error: YAML syntax: while scanning for the next token: found character "
        "that cannot start any token");
}

TEST_CASE("Axes and quaternions at the ends of double precision", "[rotation][limits]") {
  CHECK(near(unit_vector({1e200, 0, 0}), {1, 0, 0}, 0));
  CHECK(near(unit_vector({0, 0, 1e-200}), {0, 0, 1}, 0));
  CHECK(near(unit_vector({0, 5e-324, 0}), {0, 1, 0}, 0));  // the smallest subnormal
  CHECK(near(unit_vector({-3e300, 4e300, 0}), {-0.6, 0.8, 0}, 1e-15));
  CHECK(near(unit_quaternion(quat_wxyz(1e160, 0, 0, 1e160)), quat_wxyz(1, 0, 0, 1) / std::sqrt(2.0),
             1e-15));

  const auto rotation_of = [](const std::string& rotate) {
    const Scene s = test::load("camera: {}\nnodes:\n  - {name: a, rotate: " + rotate + "}\n");
    return s.nodes.at(0).parent_from_local.rotation;
  };
  const Quat big = rotation_of("{axis: [1e155, 2e155, 0], angle: 90}");
  CHECK(std::abs(glm::length(big) - 1) < 1e-15);
  CHECK(near(big, quat_from_axis_angle({1, 2, 0}, kPi / 2), 1e-15));
  CHECK(near(rotation_of("{axis: [0, 0, 1e-200], angle: 90}"),
             quat_from_axis_angle(z_axis(), kPi / 2), 1e-15));
  CHECK(near(rotation_of("{quaternion: [1e160, 0, 0, 1e160]}"),
             quat_from_axis_angle(z_axis(), kPi / 2), 1e-15));
  CHECK(near(rotation_of("{quaternion: [1e-300, 0, 0, 0]}"), Quat(1, 0, 0, 0), 0));
  CHECK(near(rotation_of("[{axis: [0, 0, 1e300], angle: 30}, {axis: [0, 0, 1e-300], angle: 60}]"),
             quat_from_axis_angle(z_axis(), kPi / 2), 1e-15));
  // Only an exactly zero axis or quaternion has no direction.
  CHECK(
      first_error("camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, -0.0, 0], angle: 10}}\n") ==
      "test.yaml:3:30: error: rotation axis in rotate of node \"a\" is zero");

  // Spin axes and rotation keys.
  const Scene s = test::load(
      "camera: {}\nnodes:\n"
      "  - {name: spun, animate: {spin: {axis: [1e200, 0, 0], speed: 90}}}\n"
      "  - {name: tiny, animate: {spin: {axis: [0, 1e-200, 0], speed: 90}}}\n"
      "  - {name: keyed, animate: {keys: [{time: 0, rotate: {quaternion: [1e-200, 0, 0, 0]}}, "
      "{time: 1, rotate: {axis: [0, 0, 1e250], angle: 90}}]}}\n");
  CHECK(near(local_pose(s, test::node_named(s, "spun"), 1).local_rotation,
             quat_from_axis_angle({1, 0, 0}, kPi / 2), 1e-15));
  CHECK(near(local_pose(s, test::node_named(s, "tiny"), 1).local_rotation,
             quat_from_axis_angle({0, 1, 0}, kPi / 2), 1e-15));
  CHECK(same_rotation(local_pose(s, test::node_named(s, "keyed"), 0.5).local_rotation,
                      quat_from_axis_angle(z_axis(), kPi / 4), 1e-12));
}

TEST_CASE("CSV and glTF quaternions at the ends of double precision", "[rotation][limits]") {
  test::TempDir dir;
  dir.write("q.csv", "x,y,z,qw,qx,qy,qz\n0,0,0,1e-200,0,0,0\n0,0,0,1e200,0,0,1e200\n");
  const Scene csv = load_scene(
      dir.write("csv.yaml", "camera: {}\nnodes: [{shape: box, instances: {file: q.csv}}]\n"));
  CHECK(csv.instance_sets.at(0).csv_rotations.at(0) == Quat(1, 0, 0, 0));
  CHECK(near(csv.instance_sets[0].csv_rotations.at(1), quat_from_axis_angle(z_axis(), kPi / 2),
             1e-15));

  test::GltfBuilder b;
  b.write(
      dir.file(""), "tiny",
      "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"name\": \"half\", \"rotation\": [0, 0, "
      "1e-200, 0]}, {\"name\": \"quarter\", \"rotation\": [0, 0, 1e160, 1e160]}]");
  const Scene s =
      load_scene(dir.write("g.yaml", "camera: {}\nnodes:\n  - {name: model, import: tiny.gltf}\n"));
  CHECK(same_rotation(test::node_named(s, "model/half").parent_from_local.rotation,
                      quat_from_axis_angle(z_axis(), kPi), 1e-15));
  CHECK(same_rotation(test::node_named(s, "model/quarter").parent_from_local.rotation,
                      quat_from_axis_angle(z_axis(), kPi / 2), 1e-15));
}

TEST_CASE("Euler keys unwrap along the whole key list", "[interp][euler]") {
  // euler [0, 0, 170] → 190° about z as axis-angle (decomposed as −170°, unwrapped to
  // 190°) → euler [0, 0, 200]: 20°, then 10°; not 370° in the second interval.
  const Scene s = test::load(
      "camera: {}\nnodes:\n  - name: a\n    animate:\n      interpolation: euler\n"
      "      keys:\n        - {time: 0, rotate: {euler: [0, 0, 170]}}\n"
      "        - {time: 1, rotate: {axis: [0, 0, 1], angle: 190}}\n"
      "        - {time: 2, rotate: {euler: [0, 0, 200]}}\n");
  const Node& a = test::node_named(s, "a");
  for (const auto& [t, degrees] :
       std::vector<std::pair<double, double>>{{0.5, 180}, {1, 190}, {1.5, 195}, {1.75, 197.5}}) {
    INFO("t = " << t);
    CHECK(same_rotation(local_pose(s, a, t).local_rotation,
                        quat_from_axis_angle(z_axis(), glm::radians(degrees)), 1e-12));
  }
}

TEST_CASE("Euler interpolation unwraps decomposed keys", "[interp][euler]") {
  // Keys given as quaternions: 170° and 190° about z decompose as 170° and −170°. Without
  // unwrapping the angle would run back through 0° instead of on through 180°.
  const std::vector<RotationKey> keys = {
      {0, quat_from_axis_angle(z_axis(), glm::radians(170.0)), {}},
      {1, quat_from_axis_angle(z_axis(), glm::radians(190.0)), {}},
      {2, quat_from_axis_angle(z_axis(), glm::radians(210.0)), {}}};
  for (const auto& [t, degrees] :
       std::vector<std::pair<double, double>>{{0.5, 180}, {0.25, 175}, {1.5, 200}}) {
    INFO("t = " << t);
    CHECK(same_rotation(sample_rotation(keys, t, Interpolation::Euler, Ease::Linear).rotation,
                        quat_from_axis_angle(z_axis(), glm::radians(degrees)), 1e-12));
  }
}

TEST_CASE("A scattered copy spins about its axis after its own orientation", "[many][spin]") {
  // The contract: q(axis_k, spin · t) · q_k, the spin axis fixed in the node's frame.
  const Scene s = test::load(
      "camera: {}\nnodes:\n  - {name: s, shape: box, scatter: {count: 8, seed: 3, within: "
      "[[-1, -1, -1], [1, 1, 1]], spin: 40}}\n");
  const InstanceSet& set = s.instance_sets.at(0);
  const double t = 1.7, angle = glm::radians(40.0) * t;
  bool order_matters = false;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const Quat own(set.rotations[k]), spin = quat_from_axis_angle(Vec3(set.spin_axes[k]), angle);
    CHECK(near(copy_rotation(set, k, t), spin * own, 1e-12));
    // The spin axis stays put in the node's frame.
    const Vec3 axis(set.spin_axes[k]);
    CHECK(near(sandwich(copy_rotation(set, k, t) * glm::inverse(own), axis), axis, 1e-6));
    order_matters = order_matters || !same_rotation(spin * own, own * spin, 1e-3);
  }
  CHECK(order_matters);  // else the test could not tell the orders apart
}

TEST_CASE("Keys from q to -q without the shorter arc ask for a key between them",
          "[errors][animation]") {
  const std::string keys =
      "camera: {}\nnodes:\n  - name: a\n    animate:\n      INTERP\n      shorter_arc: false\n"
      "      keys:\n        - {time: 0, rotate: {axis: [0, 0, 1], angle: 0}}\n"
      "        - {time: 1, rotate: {axis: [0, 0, 1], angle: 360}}\n";
  for (const std::string interpolation : {"slerp", "nlerp", "squad"}) {
    std::string text = keys;
    text.replace(text.find("INTERP"), 6, "interpolation: " + interpolation);
    INFO(interpolation);
    CHECK(first_error(text).rfind("test.yaml:9:11: error: keys[1] in animate of node \"a\" turns "
                                  "to the negation of the key before it (q and -q)",
                                  0) == 0);
  }
  // With the shorter arc (the default) the same keys are no turn at all; step, euler and
  // matrix interpolation never divide by the half-turn's sine.
  std::string shorter = keys;
  shorter.replace(shorter.find("INTERP"), 6, "interpolation: slerp");
  shorter.replace(shorter.find("shorter_arc: false"), 18, "shorter_arc: true");
  CHECK(errors_of(shorter).empty());
  std::string step = keys;
  step.replace(step.find("INTERP"), 6, "interpolation: step");
  CHECK(errors_of(step).empty());
}

namespace {

/// The messages of a scene importing `gltf` (written as m.gltf beside it); empty: loads.
std::vector<std::string> import_errors(const test::TempDir& dir, const std::string& gltf) {
  dir.write("m.gltf", gltf);
  try {
    load_scene(dir.write("i.yaml", "camera: {}\nnodes: [{import: m.gltf}]\n"));
  } catch (const SceneError& e) {
    return e.messages;
  }
  return {};
}

}  // namespace

TEST_CASE("glTF indices past an int are refused, not wrapped", "[gltf][limits]") {
  // tinygltf reads indices into an int: 4294967297 became child 1, 4294967296 root 0.
  test::TempDir dir;
  const std::string head = R"({"asset": {"version": "2.0"}, )";
  for (
      const auto& [body, quoted] : std::vector<std::pair<std::string, std::string>>{
          {R"("nodes": [{"children": [4294967297]}, {}], "scenes": [{"nodes": [0]}]})",
           "the integer 4294967297 of \"children\" (line 1, column 55)"},
          {R"("nodes": [{}], "scenes": [{"nodes": [4294967296]}]})",
           "the integer 4294967296 of \"nodes\""},
          {R"("nodes": [{"mesh": -2147483649}]})", "the integer -2147483649 of \"mesh\""},
          {R"("meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1099511627776}]}]})",
           "the integer 1099511627776 of \"indices\""},
          {R"("bufferViews": [{"buffer": 0, "byteLength": 4, "byteStride": 1099511627776}]})",
           "the integer 1099511627776 of \"byteStride\""}}) {
    INFO(body);
    const auto errors = import_errors(dir, head + body);
    REQUIRE(errors.size() == 2);  // the error, and a note at the node importing the file
    CHECK(errors[0].find("m.gltf: error: " + quoted) != std::string::npos);
  }
  // An application's own numbers under extras are not glTF's: a millisecond time stamp.
  CHECK(import_errors(dir, head + R"("extras": {"created": 1702900000000, "list": [[5e12]]},
      "nodes": [{"name": "n", "extras": 1702900000000}], "scenes": [{"nodes": [0]}]})")
            .empty());
}

TEST_CASE("A glTF error quotes a short, printable excerpt of the file", "[gltf][limits]") {
  // tinygltf's message for a bad data URI quoted all of it (here 160 kB).
  test::TempDir dir;
  const std::string uri = "data:application/octet-stream;base64," + std::string(160000, 'U');
  const auto errors = import_errors(
      dir, R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri +
               "\x01\", \"byteLength\": 10}], \"nodes\": [{}], \"scenes\": [{\"nodes\": [0]}]}");
  REQUIRE(errors.size() == 2);
  CHECK(errors[0].size() < 400);
  CHECK(errors[0].find('\x01') == std::string::npos);
}
