// glTF skins through the command line: the warnings explain gives (unnormalised
// weights, morph targets), the quick look rendered deformed and playing the animation
// --animation names, bad skin data and skin_method refused with the file and element.
#include <filesystem>

#include "cli_support.hpp"
#include "gltf_skin_support.hpp"
#include "load/model_scene.hpp"

using namespace quatray;
using test::Bar;
using test::check_bar;
using test::kFloat;
using test::quatray_cli;
using test::scene_importing;
using test::TempDir;
using test::write_bar;

TEST_CASE("Unnormalised glTF weights are divided by their sum, with one warning per mesh",
          "[gltf][skin]") {
  TempDir dir;
  Bar o;
  o.weight_scale = 2;
  const std::string file = write_bar(dir, "bar", o);
  check_bar(load_scene(scene_importing(dir, file, "dual_quaternion")), o, true);
  const auto r = quatray_cli("explain " + scene_importing(dir, file, ""), dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(r.err.find("bar.gltf: warning: meshes[0].primitives[0] (\"bar\"): the skin weights of "
                   "10 of 10 vertices do not sum to 1 (vertex 0: 2)") != std::string::npos);
  CHECK(r.err.find("warning") == r.err.rfind("warning"));
}

TEST_CASE("glTF morph targets are said once not to be drawn", "[gltf][skin]") {
  TempDir dir;
  Bar o;
  o.morph = true;
  const auto r = quatray_cli("explain " + write_bar(dir, "bar", o), dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(r.err.find("bar.gltf: warning: meshes[0] (\"bar\") has morph targets, which quatray "
                   "does not draw") != std::string::npos);
  CHECK(r.err.find("warning") == r.err.rfind("warning"));
}

TEST_CASE("A skinned glTF model renders deformed: the quick look at two moments differs",
          "[gltf][skin][cli]") {
  TempDir dir;
  const std::string file = write_bar(dir, "bar", Bar{});
  for (const char* t : {"0", "1"}) {
    const auto r = quatray_cli("render " + file + " --time " + t + " --width 64 --height 48 " +
                                   "--samples 1 -o " + dir.file(std::string("t") + t + ".png"),
                               dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
  }
  const bool differ = test::slurp(dir.file("t0.png")) != test::slurp(dir.file("t1.png"));
  CHECK(differ);
}

TEST_CASE("Bad glTF skin data is an error naming the file and the element",
          "[gltf][skin][errors]") {
  TempDir dir;
  const auto refused = [&](const Bar& o, const std::string& text) {
    const std::string file = write_bar(dir, "bad", o);
    const auto r =
        quatray_cli("render " + scene_importing(dir, file, "") + " -o " + dir.file("out.png"), dir);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("bad.gltf: error: ") != std::string::npos);
    CHECK(r.err.find(text) != std::string::npos);
    CHECK(r.err.find("note: imported by node \"model\" here") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
  };
  Bar o;
  o.bad_joint_vertex = 4;
  refused(o, "meshes[0].primitives[0] JOINTS_0: vertex 4 names joint 2, but its skin has 2 joints");
  o = Bar{};
  o.weights_written = 9;
  refused(o, "meshes[0].primitives[0] WEIGHTS_0 has 9 elements for 10 positions");
  o = Bar{};
  o.poison = std::nanf("");
  refused(o,
          "bad.gltf: error: accessors[2] (meshes[0].primitives[0] WEIGHTS_0) holds a value that is "
          "not finite");
  o = Bar{};
  o.poison = -1.5f;
  refused(o, "meshes[0].primitives[0] WEIGHTS_0: vertex 2 has weight -0.75");
  o = Bar{};
  o.matrices = 1;
  refused(o, "skins[0] has 2 joints but 1 inverseBindMatrices");
  o = Bar{};
  o.joints = "[0, 3]";
  refused(o, "skins[0].joints[1] is nodes[3], which is not a node of the scene the file shows");
  o = Bar{};
  o.joints = "[0, 9]";
  refused(o, "skins[0].joints[1] refers to nodes[9], but the file has 4 nodes");
  o = Bar{};
  o.sets = 2;
  o.drop_weights_1 = true;
  refused(o, "meshes[0].primitives[0] has JOINTS_1 but no WEIGHTS_1");
  o = Bar{};
  o.weight_type = kFloat;
  o.weight_scale = 0;
  refused(o, "meshes[0].primitives[0] WEIGHTS_0: vertex 0 has all its weights zero");
}

TEST_CASE("skin_method must be linear or dual_quaternion, on a node with an import",
          "[gltf][skin][errors]") {
  TempDir dir;
  const std::string file = write_bar(dir, "bar", Bar{});
  std::string scene = dir.write("bad.yaml", "camera: {}\nnodes:\n  - {name: m, import: " + file +
                                                ", skin_method: quaternion}\n");
  auto r = quatray_cli("explain " + scene, dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("bad.yaml:3:") != std::string::npos);
  CHECK(r.err.find("\"skin_method\" of node \"m\" must be linear or dual_quaternion, got "
                   "\"quaternion\"") != std::string::npos);
  scene = dir.write("bad.yaml", "camera: {}\nnodes:\n  - {name: m, skin_method: linear}\n");
  r = quatray_cli("explain " + scene, dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("\"skin_method\" in node \"m\" is for the skins of an \"import\"") !=
        std::string::npos);
}

TEST_CASE("The quick look plays a model's first animation, or the one --animation names",
          "[gltf][skin][cli]") {
  TempDir dir;
  Bar o;
  o.flex = true;
  const std::string file = write_bar(dir, "bar", o);
  const auto elbow_angle = [](const Scene& scene, double t) {
    const std::vector<PosedNode> posed = pose(scene, t);
    const Quat q = posed[std::size_t(test::index_named(scene, "bar/elbow"))].world_rotation;
    return degrees_from_radians(2 * std::atan2(q.z, q.w));
  };
  const Scene first = load_model_file(file);  // the unnamed animations[0]: 90° in 1 s
  CHECK(first.animation.duration == Approx(1.0));
  CHECK(elbow_angle(first, 1.0) == Approx(90.0).margin(1e-4));
  const Scene flex = load_model_file(file, "Flex");  // −90° in 2 s
  CHECK(flex.animation.duration == Approx(2.0));
  CHECK(elbow_angle(flex, 1.0) == Approx(-45.0).margin(1e-4));
  auto r = quatray_cli("explain " + file + " --animation Flx", dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("bar.gltf: error: no animation \"Flx\" (did you mean \"Flex\"?)") !=
        std::string::npos);
  r = quatray_cli("explain " + file + " --animation Flex --time 2", dir);
  CHECK(r.status == 0);
  r = quatray_cli("explain " + scene_importing(dir, file, "") + " --animation Flex", dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("--animation Flex: only a model file") != std::string::npos);
}
