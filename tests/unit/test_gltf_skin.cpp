// glTF skins: a two-joint bar you can work out by hand, bent 90° at its elbow by the
// file's animation, posed by both methods and checked against the glTF spec's formula
// (Σ wᵢ Jᵢ IBMᵢ v) and the closed form of a coaxial dual-quaternion blend; every
// accessor type the spec allows for JOINTS_n and WEIGHTS_n; bad data.
#include <cmath>
#include <iomanip>

#include "cli_support.hpp"
#include "geometry/world_mesh.hpp"
#include "gltf_support.hpp"
#include "load/model_scene.hpp"
#include "loader_support.hpp"

using namespace quatray;
using test::GltfBuilder;
using test::quatray_cli;
using test::TempDir;

namespace {

constexpr int kFloat = 5126, kUbyte = 5121, kUshort = 5123;

/// Rows of the bar: y = 0, 0.5, 1, 1.5, 2, two vertices each (x = ∓0.1); joint 1's
/// weight per row. The elbow (joint 1) is at y = 1.
const std::vector<float> kJoint1Weight = {0, 0.25f, 0.5f, 1, 1};

struct Bar {
  int weight_type = kFloat;
  int joint_type = kUbyte;
  int sets = 1;              ///< 2: joint 1's weight in WEIGHTS_1
  float weight_scale = 1;    ///< not 1: unnormalised float weights
  bool inverse_bind = true;  ///< false: no inverseBindMatrices (identity)
  int matrices = 2;          ///< inverse bind matrices written
  std::string joints = "[0, 1]";
  int bad_joint_vertex = -1;  ///< this vertex names joint 2
  int weights_written = 10;   ///< WEIGHTS_0 elements written
  float poison = 0;           ///< added to vertex 2's first weight
  bool morph = false;
  bool drop_weights_1 = false;
  bool flex = false;  ///< a second animation, "Flex": the elbow to −90° in 2 s
};

/// A weight as stored in `type` (normalized integers: rounded) and read back.
double stored(double w, int type) {
  const double max = type == kUbyte ? 255 : type == kUshort ? 65535 : 0;
  return max ? std::round(w * max) / max : w;
}

std::string write_bar(const TempDir& dir, const std::string& name, const Bar& o) {
  GltfBuilder b;
  std::vector<float> positions;
  std::vector<uint16_t> triangles;
  for (int r = 0; r < 5; ++r)
    positions.insert(positions.end(), {-0.1f, 0.5f * r, 0, 0.1f, 0.5f * r, 0});
  for (uint16_t r = 0; r < 4; ++r) {
    const uint16_t a = uint16_t(2 * r);
    triangles.insert(triangles.end(),
                     {a, uint16_t(a + 1), uint16_t(a + 3), a, uint16_t(a + 3), uint16_t(a + 2)});
  }
  const int position = b.floats(positions, "VEC3"), index = b.indices(triangles);
  // Set 0 holds joint 0 (and, with one set, joint 1); set 1 holds joint 1.
  std::vector<std::vector<int>> joints(o.sets);
  std::vector<std::vector<float>> weights(o.sets);
  for (int v = 0; v < 10; ++v) {
    const double w1 = stored(kJoint1Weight[v / 2], o.weight_type);
    const double w0 = 1 - w1;
    joints[0].insert(joints[0].end(), {0, o.sets == 1 ? 1 : 0, 0, v == o.bad_joint_vertex ? 2 : 0});
    weights[0].insert(weights[0].end(), {float(w0), o.sets == 1 ? float(w1) : 0.0f, 0, 0});
    if (o.sets == 2) {
      joints[1].insert(joints[1].end(), {1, 0, 0, 0});
      weights[1].insert(weights[1].end(), {float(w1), 0, 0, 0});
    }
  }
  weights[0][8] += o.poison;
  std::string attributes = "\"POSITION\": " + std::to_string(position);
  for (int s = 0; s < o.sets; ++s) {
    std::vector<float> w = weights[s];
    if (s == 0) w.resize(4 * std::size_t(o.weights_written));
    for (float& x : w) x *= o.weight_scale;
    int weight_accessor;
    if (o.weight_type == kFloat) {
      weight_accessor = b.floats(w, "VEC4");
    } else {
      const double max = o.weight_type == kUbyte ? 255 : 65535;
      std::vector<int> q;
      for (float x : w) q.push_back(int(std::lround(x * max)));
      weight_accessor = b.integers(q, o.weight_type, "VEC4", true);
    }
    const int joint_accessor = b.integers(joints[s], o.joint_type, "VEC4", false);
    attributes += ", \"JOINTS_" + std::to_string(s) + "\": " + std::to_string(joint_accessor);
    if (!(s == 1 && o.drop_weights_1))
      attributes += ", \"WEIGHTS_" + std::to_string(s) + "\": " + std::to_string(weight_accessor);
  }
  std::vector<float> matrices;
  for (int m = 0; m < o.matrices; ++m)
    matrices.insert(matrices.end(),
                    {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, m == 1 ? -1.0f : 0, 0, 1});
  const int ibm = b.floats(matrices, "MAT4");
  const float s45 = float(std::sin(M_PI / 4)), c45 = float(std::cos(M_PI / 4));
  const int times = b.floats({0, 1}, "SCALAR");
  const int turns = b.floats({0, 0, 0, 1, 0, 0, s45, c45}, "VEC4");
  const int flex_times = b.floats({0, 2}, "SCALAR");
  const int flex_turns = b.floats({0, 0, 0, 1, 0, 0, -s45, c45}, "VEC4");
  const std::string flex =
      ", {\"name\": \"Flex\", \"samplers\": [{\"input\": " + std::to_string(flex_times) +
      ", \"output\": " + std::to_string(flex_turns) +
      "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}}]}";
  const std::string morph =
      o.morph
          ? ", \"targets\": [{\"POSITION\": " + std::to_string(b.floats(positions, "VEC3")) + "}]"
          : "";
  const std::string body =
      "\"scene\": 0, \"scenes\": [{\"nodes\": [0, 2]}], \"nodes\": ["
      "{\"name\": \"root\", \"children\": [1]}, {\"name\": \"elbow\", \"translation\": [0, 1, 0]},"
      // glTF ignores a skinned mesh node's own transform: this one must not show.
      "{\"name\": \"bar\", \"mesh\": 0, \"skin\": 0, \"translation\": [3, 0, 0]},"
      "{\"name\": \"stray\"}],"
      "\"meshes\": [{\"name\": \"bar\", \"primitives\": [{\"attributes\": {" +
      attributes + "}, \"indices\": " + std::to_string(index) + morph +
      "}]}],"
      "\"skins\": [{\"joints\": " +
      o.joints +
      (o.inverse_bind ? ", \"inverseBindMatrices\": " + std::to_string(ibm) : std::string()) +
      "}], \"animations\": [{\"samplers\": [{\"input\": " + std::to_string(times) +
      ", \"output\": " + std::to_string(turns) +
      "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}}]}" +
      (o.flex ? flex : std::string()) + "]";
  return b.write(dir.file(""), name, body);
}

std::string scene_importing(const TempDir& dir, const std::string& file,
                            const std::string& method) {
  return dir.write("scene.yaml",
                   "camera: {}\nnodes:\n  - {name: model, import: " + file +
                       ", translate: [5, 0, 0], rotate: {axis: [1, 0, 0], angle: 90}" +
                       (method.empty() ? "" : ", skin_method: " + method) + "}\n");
}

Vec3 rotated_z(const Vec3& v, double angle) {
  return {std::cos(angle) * v.x - std::sin(angle) * v.y,
          std::sin(angle) * v.x + std::cos(angle) * v.y, v.z};
}

/// Vertex v of the bar posed at elbow angle θ, worked out by hand: the elbow joint is
/// J₁ = T(c) R(θ) with c = (0, 1, 0), its inverse bind matrix T(−c) (or identity), and
/// joint 0 is the identity. Then, in the importing node's frame (T(5, 0, 0) R_x(90°)):
Vec3 by_hand(const Vec3& v, double w1, double theta, bool dual_quaternion, bool inverse_bind) {
  const Vec3 c(0, 1, 0);
  Vec3 p;
  if (!dual_quaternion) {  // glTF's formula: Σ wᵢ Jᵢ IBMᵢ v
    p = (1 - w1) * v + w1 * (c + rotated_z(inverse_bind ? v - c : v, theta));
  } else {
    // Both joints turn about the same line through c (joint 0 by 0): their blended unit
    // dual quaternion turns about it too, by φ with tan(φ/2) = w₁ sin(θ/2) / (w₀ + w₁ cos(θ/2)).
    const double phi =
        2 * std::atan2(w1 * std::sin(theta / 2), (1 - w1) + w1 * std::cos(theta / 2));
    p = c + rotated_z(v - c, phi);
  }
  return {p.x + 5, -p.z, p.y};
}

/// The bar's world vertices as quatray poses them (the export's WorldMesh).
std::vector<Vec3> posed_bar(const Scene& scene, double time) {
  const WorldMesh mesh(scene, time);
  std::vector<Vec3> out;
  mesh.for_each_instance([&](const WorldInstance& instance) {
    if (instance.name != "model/bar") return;
    for (std::size_t v = 0; v < instance.mesh->positions.size(); ++v)
      out.emplace_back(instance.position(v));
  });
  return out;
}

void check_bar(const Scene& scene, const Bar& o, bool dual_quaternion) {
  for (const double time : {0.0, 0.5, 1.0}) {
    const std::vector<Vec3> posed = posed_bar(scene, time);
    REQUIRE(posed.size() == 10);
    const double theta = radians_from_degrees(90 * time);
    for (int v = 0; v < 10; ++v) {
      const Vec3 rest(v % 2 ? 0.1 : -0.1, 0.5 * (v / 2), 0);
      const Vec3 expected = by_hand(rest, stored(kJoint1Weight[v / 2], o.weight_type), theta,
                                    dual_quaternion, o.inverse_bind);
      INFO(std::setprecision(9) << "t = " << time << ", vertex " << v << ": " << posed[v].x << ", "
                                << posed[v].y << ", " << posed[v].z << " against " << expected.x
                                << ", " << expected.y << ", " << expected.z);
      CHECK(glm::distance(posed[v], expected) < 2e-6);
    }
  }
}

}  // namespace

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
