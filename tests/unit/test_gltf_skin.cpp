// glTF skins: a two-joint bar you can work out by hand, bent 90° at its elbow by the
// file's animation, posed by both methods and checked against the glTF spec's formula
// (Σ wᵢ Jᵢ IBMᵢ v) and the closed form of a coaxial dual-quaternion blend; every
// accessor type the spec allows for JOINTS_n and WEIGHTS_n; the quick look's framing.
// Warnings and bad data, through the binary: tests/cli/test_cli_gltf_skin.cpp.
#include <cmath>

#include "gltf_skin_support.hpp"
#include "load/model_scene.hpp"

using namespace quatray;
using test::Bar;
using test::check_bar;
using test::GltfBuilder;
using test::kFloat;
using test::kUbyte;
using test::kUshort;
using test::scene_importing;
using test::TempDir;
using test::write_bar;

TEST_CASE("A glTF bar bent 90° at its elbow: posed vertices as worked out by hand",
          "[gltf][skin]") {
  TempDir dir;
  const bool dual_quaternion = GENERATE(false, true);
  Bar o;
  o.weight_type = GENERATE(kFloat, kUbyte, kUshort);
  o.joint_type = GENERATE(kUbyte, kUshort);
  o.sets = GENERATE(1, 2);
  INFO((dual_quaternion ? "dual quaternion" : "linear")
       << ", weights " << o.weight_type << ", joints " << o.joint_type << ", sets " << o.sets);
  const std::string file = write_bar(dir, "bar", o);
  const Scene scene =
      load_scene(scene_importing(dir, file, dual_quaternion ? "dual_quaternion" : "linear"));
  check_bar(scene, o, dual_quaternion);
}

TEST_CASE("glTF skins: no inverseBindMatrices means identity; linear is the default",
          "[gltf][skin]") {
  TempDir dir;
  Bar o;
  o.inverse_bind = false;
  const Scene scene = load_scene(scene_importing(dir, write_bar(dir, "bar", o), ""));
  check_bar(scene, o, false);
}

TEST_CASE("The quick look frames where the model goes during its animation, not only at rest",
          "[gltf][cli]") {
  TempDir dir;
  GltfBuilder b;
  std::vector<float> corners;
  for (int i = 0; i < 8; ++i)
    corners.insert(corners.end(),
                   {i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f});
  const int position = b.floats(corners, "VEC3");
  const int index = b.indices({0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6});
  const int times = b.floats({0, 1}, "SCALAR");
  const int moves = b.floats({0, 0, 0, 10, 0, 0}, "VEC3");
  const std::string file =
      b.write(dir.file(""), "slide",
              "\"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": "
              "{\"POSITION\": " +
                  std::to_string(position) + "}, \"indices\": " + std::to_string(index) +
                  "}]}], \"animations\": [{\"samplers\": [{\"input\": " + std::to_string(times) +
                  ", \"output\": " + std::to_string(moves) +
                  "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
                  "\"translation\"}}]}]");
  // The cube slides from x = 0 to 10: its bounds over the animation are x in [-0.5, 10.5].
  const Scene scene = load_model_file(file);
  CHECK(scene.camera.look_at.x == Approx(5.0));
  CHECK(scene.camera.look_at.y == Approx(0.0).margin(1e-9));
  const Node& floor = scene.nodes[0];
  CHECK(floor.name == "floor");
  CHECK(floor.parent_from_local.translation.y == Approx(-0.5));
  CHECK(floor.parent_from_local.scale.x == Approx(0.5 * std::sqrt(11.0 * 11 + 1 + 1)));
}
