// Skins (spec: Skins): chain weights, linear blend and dual-quaternion skinning, the
// deformed prototype in Embree, and bad input.
#include <cmath>
#include <cstdio>

#include "geometry/skinned_shape.hpp"
#include "geometry/world_mesh.hpp"
#include "render_support.hpp"
#include "scene/label_text.hpp"
#include "scene/skin_weights.hpp"

using namespace quatray;
using Catch::Matchers::Contains;
using test::first_error;

namespace {

/// Node `name`'s skinned part 0 posed at `time`, in world space (double), with normals.
struct Posed {
  std::vector<Vec3> positions, normals;
  std::vector<glm::vec3> rest, rest_normals;  ///< the shape's own
};

Posed skinned(const Scene& scene, const std::string& name, double time) {
  const int node = test::index_named(scene, name);
  const ShapeGeometry geometry = build_shape(scene.shapes[scene.nodes[node].shape]);
  SkinnedShape skin(scene, node, geometry, pose(scene, 0.0));
  const std::vector<PosedNode> posed = pose(scene, time);
  skin.set_pose(posed);
  const TriangleMesh& mesh = geometry.parts[0].mesh;
  std::vector<glm::vec3> p(mesh.positions.size()), n(mesh.positions.size());
  skin.deform(0, p.data(), mesh.normals.empty() ? nullptr : n.data());
  Posed out;
  out.rest = mesh.positions;
  out.rest_normals = mesh.normals;
  const Mat4& world_from_local = posed[node].world_from_local;
  const Mat3 normals_to_world = glm::transpose(glm::inverse(Mat3(world_from_local)));
  for (std::size_t v = 0; v < p.size(); ++v) {
    out.positions.push_back(transform_point(world_from_local, Vec3(p[v])));
    out.normals.push_back(glm::normalize(normals_to_world * Vec3(n[v])));
  }
  return out;
}

double waist_radius(const Posed& posed, double y, bool largest) {
  double r = largest ? 0.0 : 1e30;
  for (const Vec3& p : posed.positions) {
    if (std::abs(p.y - y) > 1e-4) continue;
    const double radius = std::hypot(p.x, p.z);
    if (radius < 1e-6) continue;  // a cap's centre
    r = largest ? std::max(r, radius) : std::min(r, radius);
  }
  return r;
}

}  // namespace

TEST_CASE("Two joints: on the bone joint 0, past the end joint 1, before the start joint 0",
          "[skin]") {
  const std::vector<Vec3> chain = {{0, 0, 0}, {0, 2, 0}};
  CHECK(chain_parameter(chain, {0.3, 1, 0}) == Approx(1.0));
  CHECK(chain_parameter(chain, {0, 3, 0.1}) == Approx(3.0));
  CHECK(chain_parameter(chain, {0, -1, 0.5}) == Approx(-1.0));
  for (const Vec3& p : {Vec3(0.3, 1, 0), Vec3(0, 2, 0), Vec3(0, -1, 0.5)}) {
    const ChainWeights w = chain_weights(chain, 0.5, p);  // no inner joint: no blending
    CHECK(w.count == 1);
    CHECK(w.joint[0] == 0);
    CHECK(w.weight[0] == 1.0);
  }
  const ChainWeights past = chain_weights(chain, 0.5, {0, 2.01, 0});
  CHECK(past.count == 1);
  CHECK(past.joint[0] == 1);
}

TEST_CASE("Three joints: the blend region around the inner joint, at a known fraction", "[skin]") {
  // Bones of 2 and 1: around joint 1 (s = 2) the region is ± 0.4 · 1 / 2 = ± 0.2.
  const std::vector<Vec3> chain = {{0, 0, 0}, {0, 2, 0}, {0, 3, 0}};
  const double blend = 0.4;
  ChainWeights w = chain_weights(chain, blend, {0.5, 1.9, 0});  // a quarter of the way in
  REQUIRE(w.count == 2);
  CHECK(w.joint[0] == 0);
  CHECK(w.joint[1] == 1);
  CHECK(w.weight[0] == Approx(0.75));
  CHECK(w.weight[1] == Approx(0.25));
  w = chain_weights(chain, blend, {0, 2.1, -0.3});
  REQUIRE(w.count == 2);
  CHECK(w.weight[1] == Approx(0.75));
  w = chain_weights(chain, blend, {0, 1.7, 0});  // on bone 0, before the region
  CHECK((w.count == 1 && w.joint[0] == 0));
  w = chain_weights(chain, blend, {0, 2.5, 0});  // on bone 1, after it
  CHECK((w.count == 1 && w.joint[0] == 1));
  w = chain_weights(chain, blend, {0, 4, 0});  // past the last joint
  CHECK((w.count == 1 && w.joint[0] == 2));
  w = chain_weights(chain, blend, {0, -0.5, 0});  // before the first
  CHECK((w.count == 1 && w.joint[0] == 0));
  w = chain_weights(chain, 0.0, {0, 2, 0});  // no region: on bone 1 from its start
  CHECK((w.count == 1 && w.joint[0] == 1));
}

TEST_CASE("A bent chain: the nearest segment, the first of equally near ones", "[skin]") {
  const std::vector<Vec3> chain = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  CHECK(chain_parameter(chain, {2, 0.5, 0}) == Approx(1.5));    // beside bone 1
  CHECK(chain_parameter(chain, {0.5, 0.3, 0}) == Approx(0.5));  // nearer bone 0 than bone 1
  // Outside the bend, as near to the end of bone 0 as to the start of bone 1: s = 1.
  CHECK(chain_parameter(chain, {1.5, -0.5, 0}) == Approx(1.0));
  const ChainWeights w = chain_weights(chain, 0.2, {1.5, -0.5, 0});
  REQUIRE(w.count == 2);
  CHECK(w.weight[0] == Approx(0.5));
}

TEST_CASE("A rigid skin reproduces its joint's transform with both methods", "[skin]") {
  for (const char* method : {"linear", "dual_quaternion"}) {
    const Scene scene = test::load(std::string(R"(camera: {}
nodes:
  - name: joint
    translate: [1, 0, 0]
    animate:
      keys:
        - {time: 0, rotate: {axis: [0, 0, 1], angle: 10}, translate: [1, 0, 0]}
        - {time: 1, rotate: {axis: [1, 1, 0], angle: 130}, translate: [0, 2, 1]}
  - name: body
    shape: box
    translate: [1.5, 0.2, 0]
    rotate: {axis: [0, 1, 0], angle: 30}
    scale: 0.8
    skin: {joints: [joint], method: )") +
                                   method + "}\n");
    for (double t : {0.0, 0.4, 1.0}) {
      const Posed p = skinned(scene, "body", t);
      const std::vector<PosedNode> at0 = pose(scene, 0), at = pose(scene, t);
      const int j = test::index_named(scene, "joint"), b = test::index_named(scene, "body");
      const Mat4 world_from_rest =
          at[j].world_from_local * glm::inverse(at0[j].world_from_local) * at0[b].world_from_local;
      const Mat3 normal_matrix = glm::transpose(glm::inverse(Mat3(world_from_rest)));
      for (std::size_t v = 0; v < p.positions.size(); ++v) {
        const Vec3 expected = transform_point(world_from_rest, Vec3(p.rest[v]));
        INFO(method << " t = " << t << " vertex " << v);
        CHECK(glm::distance(p.positions[v], expected) < 1e-6);
        if (!p.rest_normals.empty())
          CHECK(glm::distance(p.normals[v],
                              glm::normalize(normal_matrix * Vec3(p.rest_normals[v]))) < 1e-6);
      }
    }
  }
}

TEST_CASE(
    "A tube twisted 180 degrees: linear blending collapses the waist, dual quaternions keep it",
    "[skin]") {
  auto scene_with = [](const std::string& method) {
    return test::load(R"(camera: {}
shapes: {tube: {type: cylinder, radius: 0.5, height: 4, segments: [64, 40]}}
nodes:
  - {name: base, translate: [0, -2, 0]}
  - name: waist
    animate: {spin: {axis: [0, 1, 0], speed: 180}}
    children: [{name: tip, translate: [0, 2, 0]}]
  - name: arm
    shape: tube
    skin: {joints: [base, waist, tip], method: )" +
                      method + ", blend: 1}\n");
  };
  const Scene linear = scene_with("linear"), dual = scene_with("dual_quaternion");
  // At rest both are the tube.
  CHECK(waist_radius(skinned(linear, "arm", 0), 0, true) == Approx(0.5).epsilon(1e-6));
  const Posed lbs = skinned(linear, "arm", 1.0), dqs = skinned(dual, "arm", 1.0);
  // Weights 1/2 and 1/2 of the identity and a half turn: (p + R p) / 2 is on the axis.
  CHECK(waist_radius(lbs, 0, true) < 1e-5);
  CHECK(waist_radius(dqs, 0, false) == Approx(0.5).epsilon(0.01));
  CHECK(waist_radius(dqs, 0, true) == Approx(0.5).epsilon(0.01));
  // A blend of turns about one axis is a turn about it: every ring keeps its radius.
  for (const Vec3& p : dqs.positions) {
    const double r = std::hypot(p.x, p.z);
    if (r > 1e-6) CHECK(r == Approx(0.5).epsilon(0.01));
  }
  // Three quarters through the region (s = 2.5 in [1, 3]): weights 1/4 on the identity
  // and 3/4 on the half turn, so linear blending leaves |1/4 − 3/4| of the radius.
  CHECK(waist_radius(lbs, 0.5, false) == Approx(0.25).epsilon(1e-5));
  CHECK(waist_radius(lbs, 0.5, true) == Approx(0.25).epsilon(1e-5));
}

TEST_CASE("A skinned prototype is deformed in Embree at every update", "[skin]") {
  const std::string head = R"(output: {width: 48, height: 32, samples: 1}
camera: {position: [0, 0, 8]}
nodes:
)";
  const Scene skinned_scene = test::load(head + R"(  - name: joint
    animate: {keys: [{time: 0, translate: [0, 0, 0]}, {time: 1, translate: [1, 0.5, 0]}]}
  - {name: body, shape: box, skin: {joints: [joint]}}
)");
  const Scene moved = test::load(head + "  - {name: body, shape: box, translate: [1, 0.5, 0]}\n");
  Device device;
  RenderSettings s;
  s.width = 48, s.height = 32, s.samples = 1;
  RenderStats stats;
  InstancedScene reference(device, moved);
  const Image expected = render(moved, reference, s, stats);
  InstancedScene instances(device, skinned_scene, 0.0, true);
  const Image at_rest = render(skinned_scene, instances, s, stats);
  instances.pose_at(1.0);
  const Image after = render(skinned_scene, instances, s, stats);
  int differ = 0, differ_from_rest = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      differ += glm::length(after.at(x, y) - expected.at(x, y)) > 0.02f;
      differ_from_rest += glm::length(after.at(x, y) - at_rest.at(x, y)) > 0.02f;
    }
  CHECK(differ <= 2);  // an edge pixel may round the other way
  CHECK(differ_from_rest > 50);
}

TEST_CASE("Bad skins are errors at their place", "[skin][errors]") {
  const std::string head = "camera: {}\nnodes:\n  - name: elbow\n  - name: arm\n";
  CHECK(first_error(head + "    shape: box\n    skin: {joints: [elbw]}\n") ==
        "test.yaml:6:21: error: unknown node \"elbw\" as a joint in the skin of node \"arm\" (did "
        "you mean \"elbow\"?)");
  CHECK(first_error(head + "    shape: box\n    skin: {joints: []}\n") ==
        "test.yaml:6:20: error: \"joints\" in skin of node \"arm\" needs at least one node name");
  CHECK(first_error(head + "    shape: box\n    skin: {method: linear}\n") ==
        "test.yaml:6:11: error: skin of node \"arm\" needs \"joints\": a list of at least one node "
        "name");
  CHECK(first_error(head + "    shape: box\n    skin: {joints: [elbow], blend: 1.5}\n") ==
        "test.yaml:6:36: error: \"blend\" in skin of node \"arm\" must be in [0, 1] (a fraction of "
        "the shorter bone), got 1.5");
  CHECK(first_error(head + "    skin: {joints: [elbow]}\n") ==
        "test.yaml:5:5: error: node \"arm\" has a skin but no shape to deform");
  CHECK(first_error(head + "    shape: box\n    skin: {joints: [elbow], metod: linear}\n") ==
        "test.yaml:6:29: error: unknown key \"metod\" in skin of node \"arm\" (did you mean "
        "\"method\"?)");
  CHECK_THAT(first_error(head + "    shape: box\n    skin: {joints: [elbow], method: dq}\n"),
             Contains("test.yaml:6:37: error: \"method\" in skin of node \"arm\""));
  CHECK(first_error(head + "    shape: box\n    scatter: {count: 2, within: [[0, 0, 0], [1, 1, "
                           "1]]}\n    skin: {joints: [elbow]}\n") ==
        "test.yaml:7:5: error: node \"arm\" has both a skin and scatter or instances; give one");
}

TEST_CASE("Two joints at one place make a bone of no length: an error at the skin",
          "[skin][errors]") {
  const Scene scene = test::load(
      "camera: {}\nnodes:\n  - {name: a}\n  - {name: b}\n  - name: arm\n    shape: box\n"
      "    skin: {joints: [a, b]}\n");
  Device device;
  try {
    InstancedScene instances(device, scene);
    FAIL("no error");
  } catch (const SceneError& e) {
    REQUIRE(e.messages.size() == 1);
    CHECK(e.messages[0] ==
          "test.yaml:7:5: error: joints \"a\" and \"b\" in the skin of node \"arm\" are at the "
          "same place at t = 0: a bone needs a length");
  }
}

TEST_CASE("export writes the posed skinned vertices, as the renderer poses them", "[skin]") {
  const Scene scene = test::load(R"(camera: {}
shapes: {tube: {type: cylinder, radius: 0.5, height: 4, segments: [16, 8]}}
nodes:
  - {name: base, translate: [0, -2, 0]}
  - name: waist
    animate: {spin: {axis: [0, 1, 0], speed: 90}}
    children: [{name: tip, translate: [0, 2, 0]}]
  - name: arm
    shape: tube
    translate: [0.5, 0, 0]
    skin: {joints: [base, waist, tip], method: dual_quaternion, blend: 0.6}
  - {name: ball, shape: sphere, skin: {joints: [tip]}}
)");
  const WorldMesh mesh(scene, 1.5);
  const Posed expected = skinned(scene, "arm", 1.5);
  std::size_t instances = 0;
  mesh.for_each_instance([&](const WorldInstance& instance) {
    ++instances;
    if (instance.name == "arm") {
      REQUIRE(instance.mesh->positions.size() == expected.positions.size());
      for (std::size_t v = 0; v < expected.positions.size(); ++v)
        CHECK(glm::distance(Vec3(instance.position(v)), expected.positions[v]) < 1e-5);
    } else {  // a skinned sphere is a mesh: rigidly on the tip, which turns about y
      const double turn = radians_from_degrees(135.0);
      const TriangleMesh sphere = sphere_mesh(1.0f, kSphereMeshAround, kSphereMeshAcross);
      REQUIRE(instance.mesh->positions.size() == sphere.positions.size());
      for (std::size_t v = 0; v < sphere.positions.size(); ++v) {
        const Vec3 rest(sphere.positions[v]);
        const Vec3 turned(std::cos(turn) * rest.x + std::sin(turn) * rest.z, rest.y,
                          -std::sin(turn) * rest.x + std::cos(turn) * rest.z);
        CHECK(glm::distance(Vec3(instance.position(v)), turned) < 1e-5);
      }
    }
  });
  CHECK(instances == 2);
}

TEST_CASE("candy-wrapper's captions print the waist radii the posed tubes have", "[skin][labels]") {
  // The lecture's labels compute r · |cos(θ/2)| (linear) and r (dual quaternion); the
  // tubes' vertices at the waist (y = 0, half the base's and half the waist's) are
  // measured here at moments across the turn, as the still and the GIF draw them.
  const Scene scene =
      load_scene(std::string(QUATRAY_SOURCE_DIR) + "/scenes/lectures/candy-wrapper.yaml");
  const auto measured = [&](const std::string& tube, double t, double centre_x) {
    const Posed p = skinned(scene, tube, t);
    double low = 1e30, high = 0;
    for (const Vec3& v : p.positions) {
      if (std::abs(v.y) > 1e-4) continue;
      const double r = std::hypot(v.x - centre_x, v.z);
      low = std::min(low, r), high = std::max(high, r);
    }
    return std::pair{low, high};
  };
  for (const double t : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5}) {
    const std::vector<PosedNode> posed = pose(scene, t);
    const std::vector<std::string> texts = label_texts(scene, posed, t, scene.animation.fps);
    const double theta = radians_from_degrees(180 * std::min(t / 2, 1.0));
    const auto [linear_low, linear_high] = measured("linear_tube", t, -2.8);
    const auto [dual_low, dual_high] = measured("dual_tube", t, 2.8);
    INFO("t = " << t << ": " << texts[0] << " / " << texts[1]);
    CHECK(linear_low == Approx(0.5 * std::abs(std::cos(theta / 2))).margin(1e-5));
    CHECK(linear_high == Approx(linear_low).margin(1e-5));  // the waist stays round
    CHECK(dual_low == Approx(0.5).margin(1e-5));
    CHECK(dual_high == Approx(0.5).margin(1e-5));
    char linear[64];
    std::snprintf(linear, sizeof linear, "waist radius %.3f", linear_low + 0.0);
    CHECK_THAT(texts[0], Contains(linear));
    CHECK_THAT(texts[1], Contains("waist radius 0.500"));
  }
}
