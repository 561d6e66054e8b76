// Parameters (params:, --set) and expressions ("=...", "$NAME") in scenes, as the scene
// format's "Authoring extensions" pins them: values against hand-worked numbers,
// animation by t, and every error at its FILE:LINE:COL.
#include <cmath>

#include "load/loader.hpp"
#include "loader_support.hpp"
#include "scene/moment.hpp"

using namespace quatray;
using Catch::Detail::Approx;
using test::errors_of;
using test::first_error;

namespace {

Scene load_with(const std::string& yaml, std::vector<std::string> sets) {
  LoadOptions options;
  options.sets = std::move(sets);
  return load_scene_text(yaml, "test.yaml", options);
}

std::string usage_error(const std::string& yaml, std::vector<std::string> sets) {
  try {
    load_with(yaml, std::move(sets));
  } catch (const UsageError& e) {
    return e.message;
  }
  FAIL("no usage error");
  return "";
}

const char* kParams =
    "params:\n"
    "  phi: 45\n"
    "  axis: [0, 1, 1]\n"
    "  turn: {value: 30, min: 0, max: 360, step: 1, label: \"φ\"}\n";

}  // namespace

TEST_CASE("Parameters give numbers and vectors, and a name may be used above its declaration",
          "[params]") {
  const Scene s = test::load(
      "camera: {fov: \"=phi - 5\"}\n"
      "nodes:\n"
      "  - {name: a, rotate: {axis: $axis, angle: \"=2*phi\"}, translate: [\"=turn/10\", 0, 0]}\n" +
      std::string(kParams));
  REQUIRE(s.params.size() == 3);
  CHECK(s.params[1].vector);
  CHECK(s.params[2].min == 0.0);
  CHECK(s.params[2].max == 360.0);
  CHECK(s.params[2].step == 1.0);
  CHECK(s.params[2].label == "φ");
  CHECK(s.camera.fov_degrees == 40.0);
  const Node& a = test::node_named(s, "a");
  CHECK(a.parent_from_local.translation.x == Approx(3.0));
  const Quat expected = quat_from_axis_angle(glm::normalize(Vec3(0, 1, 1)), glm::radians(90.0));
  CHECK(std::abs(glm::dot(a.parent_from_local.rotation, expected)) == Approx(1.0));
  CHECK(a.motion < 0);  // no t: folded when loaded
}

TEST_CASE("The expression grammar of the spec, folded where no t is used", "[params]") {
  auto value = [](const std::string& e) {
    const Scene s = test::load("camera: {}\nnodes:\n  - {name: a, translate: [\"" + e +
                               "\", 0, 0]}\nparams: {p: 2}\n");
    return test::node_named(s, "a").parent_from_local.translation.x;
  };
  CHECK(value("=-2^2") == -4.0);
  CHECK(value("=2^-1") == 0.5);
  CHECK(value("=2^3^2") == 512.0);
  CHECK(value("= .5 + 1e3 - 2.5E-2") == Approx(1000.475));
  CHECK(value("=sind(30) + cos(pi)") == Approx(-0.5));
  CHECK(value("=atan2d(1, 1)") == Approx(45.0));
  CHECK(value("=deg(rad(90))") == Approx(90.0));
  CHECK(value("=round(-2.5)") == -3.0);
  CHECK(value("=clamp(5, 0, p)") == 2.0);
  CHECK(value("=lerp(1, 3, 1.5)") == 4.0);
  CHECK(value("=smoothstep(0.5)") == 0.5);
  CHECK(value("=smoothstep(2)") == 1.0);
  CHECK(value("=fps") == 24.0);
  CHECK(value("=min(p, 1) + max(p, 1) + pow(p, 3) + abs(-1) + sqrt(16) + floor(1.5) + ceil(1.2)") ==
        1 + 2 + 8 + 1 + 4 + 1 + 2);
}

TEST_CASE("A --set replaces parameter values before the scene is read", "[params]") {
  const std::string yaml = std::string(kParams) +
                           "camera: {}\nnodes:\n  - {name: a, translate: [\"=phi\", 0, 0], "
                           "rotate: {axis: $axis, angle: 90}, scale: \"=turn/30\"}\n";
  const Scene s = load_with(yaml, {"phi=30", "axis=[1,0,0]", "turn=60", "phi=12.5"});
  const Node& a = test::node_named(s, "a");
  CHECK(a.parent_from_local.translation.x == 12.5);  // the later --set wins
  CHECK(a.parent_from_local.scale == Vec3(2.0));
  const Quat x90 = quat_from_axis_angle(Vec3(1, 0, 0), glm::radians(90.0));
  CHECK(std::abs(glm::dot(a.parent_from_local.rotation, x90)) == Approx(1.0));

  CHECK(usage_error(yaml, {"phy=3"}) ==
        "--set phy=3: the scene has no parameter \"phy\" (did you mean \"phi\"?)");
  CHECK(usage_error(yaml, {"axis=3"}) ==
        "--set axis=3: parameter \"axis\" is a list of 3 numbers, got a number");
  CHECK(usage_error(yaml, {"phi=[1,2]"}) ==
        "--set phi=[1,2]: parameter \"phi\" is a number, got a list of 2 numbers");
  CHECK(usage_error(yaml, {"turn=400"}) ==
        "--set turn=400: parameter \"turn\" must be from 0 to 360, got 400");
  CHECK(usage_error(yaml, {"turn=-1"}) ==
        "--set turn=-1: parameter \"turn\" must be from 0 to 360, got -1");
  CHECK(usage_error(yaml, {"phi=abc"}) ==
        "--set phi=abc: \"abc\" is not a number or a list of numbers");
  CHECK(usage_error(yaml, {"phi"}) == "--set phi: write --set NAME=VALUE");
}

TEST_CASE("Bad parameters are errors at their names and values", "[params][errors]") {
  CHECK(first_error("params: {t: 1}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:10: error: parameter name \"t\" is taken: t, frame, fps, pi and the "
        "functions are names every expression has");
  CHECK(first_error("params: {sind: 1}\ncamera: {}\nnodes: []\n").find("\"sind\" is taken") !=
        std::string::npos);
  CHECK(first_error("params:\n  a: {value: 5, min: 0, max: 4}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:2:14: error: parameter \"a\" must be from 0 to 4, got 5");
  CHECK(first_error("params:\n  a: {min: 0}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:2:3: error: parameter \"a\" needs a \"value\"");
  CHECK(first_error("params:\n  a: [1, x]\ncamera: {}\nnodes: []\n") ==
        "test.yaml:2:10: error: parameter \"a\"[1] must be a number, got \"x\"");
}

TEST_CASE("Expression errors are at the string, with the closest name suggested",
          "[params][errors]") {
  CHECK(first_error("params: {phi: 1}\ncamera: {fov: \"=phy*2\"}\nnodes: []\n") ==
        "test.yaml:2:15: error: in the expression \"=phy*2\" of \"fov\" in camera: unknown name "
        "\"phy\" (did you mean \"phi\"?)");
  CHECK(first_error("camera: {}\nnodes:\n  - {translate: [\"=sinx(1)\", 0, 0]}\n")
            .find("test.yaml:3:18: error: in the expression \"=sinx(1)\"") == 0);
  CHECK(
      first_error("camera: {}\nnodes:\n  - {scale: \"=max(1)\"}\n").find("max takes 2 arguments") !=
      std::string::npos);
  CHECK(first_error("camera: {}\nnodes:\n  - {scale: \"=(1\"}\n").find("test.yaml:3:13:") == 0);
  CHECK(first_error("camera: {}\nnodes:\n  - {shape: $nope}\n") ==
        "test.yaml:3:13: error: unknown parameter \"$nope\" (the scene's params: declares no "
        "such name)");
  // Only one message for an unknown $NAME, not a second about the value it stood for.
  CHECK(errors_of("params: {a: 1}\ncamera: {}\nnodes:\n  - {scale: $b}\n").size() == 1);
}

TEST_CASE("t is allowed only where the format lets time drive a value", "[params][errors]") {
  CHECK(first_error("output: {samples: \"=4*t\"}\ncamera: {}\nnodes: []\n")
            .find("test.yaml:1:19: error: the expression \"=4*t\" of \"samples\" in output uses t "
                  "or frame, which may not drive it") == 0);
  CHECK(first_error("shapes: {s: {type: sphere, radius: \"=1+frame\"}}\ncamera: {}\nnodes: []\n")
            .find("uses t or frame") != std::string::npos);
  CHECK(first_error("camera: {}\nnodes:\n  - animate: {keys: [{time: \"=t\", translate: [0, 0, "
                    "0]}]}\n")
            .find("uses t or frame") != std::string::npos);
  CHECK(first_error("camera: {}\nnodes:\n  - animate: {keys: [{time: 1, rotate: {axis: [0, 1, 0], "
                    "angle: \"=90*t\"}}]}\n")
            .find("uses t or frame") != std::string::npos);
  // Parameters and fps are fine there: they do not change with time.
  CHECK(errors_of("params: {n: 3}\noutput: {samples: \"=2*n\"}\ncamera: {}\nnodes: []\n").empty());
}

TEST_CASE("fps in expressions is animation.fps also when that is a parameter or an expression",
          "[params]") {
  // Expressions without t are worked out as the file is read: they must see the scene's
  // fps, not the default 24, whatever form animation.fps is written in.
  const std::string rest =
      "camera: {}\nnodes:\n"
      "  - {name: a, translate: [\"=fps\", \"=fps + 0*t\", 0]}\n"
      "  - {name: b, rotate: {axis: [0, 0, 1], angle: \"=fps\"}}\n";
  for (const char* fps : {"10", "$f", "\"=2*k\""}) {
    INFO(fps);
    const Scene s =
        test::load("params: {k: 5, f: 10}\nanimation: {fps: " + std::string(fps) + "}\n" + rest);
    CHECK(s.animation.fps == 10.0);
    const std::vector<PosedNode> posed = pose(s, 0.5);
    CHECK(posed[0].world_from_local[3].x == Approx(10.0));
    CHECK(posed[0].world_from_local[3].y == Approx(10.0));
    CHECK(posed[1].world_from_local[0].y == Approx(std::sin(glm::radians(10.0))));
  }
  // A --set reaches it too, and --fps wins over all.
  CHECK(load_with("params: {k: 5}\nanimation: {fps: \"=2*k\"}\n" + rest, {"k=6"}).animation.fps ==
        12.0);
  LoadOptions options;
  options.fps = 30;
  const Scene forced =
      load_scene_text("params: {k: 5}\nanimation: {fps: $k}\n" + rest, "test.yaml", options);
  CHECK(pose(forced, 0)[0].world_from_local[3].x == Approx(30.0));
  // An fps defined by itself has no value.
  CHECK(first_error("animation: {fps: \"=2*fps\"}\n" + rest) ==
        "test.yaml:1:18: error: the expression \"=2*fps\" of \"fps\" in animation uses fps, "
        "which it sets");
}

TEST_CASE("Expressions of t animate a node's rotate, translate and scale", "[params][pose]") {
  const Scene s = test::load(
      "animation: {fps: 10}\ncamera: {}\nnodes:\n"
      "  - name: a\n"
      "    translate: [\"=2*cosd(90*t)\", 0, \"=2*sind(90*t)\"]\n"
      "    rotate: [{axis: [0, 0, 1], angle: 30}, {axis: [0, 1, 0], angle: \"=90*t\"}]\n"
      "    scale: \"=1 + frame/fps\"\n");
  const Node& a = test::node_named(s, "a");
  REQUIRE(a.motion >= 0);
  for (double t : {0.0, 0.5, 1.0, 1.7}) {
    const PosedNode p = pose(s, t)[0];
    CHECK(p.local_translation.x == Approx(2 * std::cos(glm::radians(90 * t))).margin(1e-12));
    CHECK(p.local_translation.z == Approx(2 * std::sin(glm::radians(90 * t))).margin(1e-12));
    CHECK(p.local_scale == Vec3(1 + t));
    // A, then B is q_B q_A.
    const Quat expected = quat_from_axis_angle(Vec3(0, 1, 0), glm::radians(90 * t)) *
                          quat_from_axis_angle(Vec3(0, 0, 1), glm::radians(30.0));
    CHECK(std::abs(glm::dot(p.local_rotation, expected)) == Approx(1.0));
  }
}

TEST_CASE("Every rotation form may carry expressions of t", "[params][pose]") {
  auto at = [](const std::string& rotate, double t) {
    const Scene s = test::load("camera: {}\nnodes:\n  - {rotate: " + rotate + "}\n");
    return pose(s, t)[0].local_rotation;
  };
  auto same = [](const Quat& a, const Quat& b) { return std::abs(glm::dot(a, b)) > 1 - 1e-12; };
  const Quat y = quat_from_axis_angle(Vec3(0, 1, 0), glm::radians(40.0));
  CHECK(same(at("{quaternion: [\"=cosd(20*t)\", 0, \"=sind(20*t)\", 0]}", 1), y));
  CHECK(same(at("{quaternion: {w: \"=cosd(20*t)\", x: 0, y: \"=sind(20*t)\", z: 0}}", 1), y));
  CHECK(same(at("{euler: [0, \"=40*t\", 0], order: ZYX}", 1), y));
  CHECK(same(at("{matrix: [[\"=cosd(40*t)\", 0, \"=sind(40*t)\"], [0, 1, 0], [\"=-sind(40*t)\", 0, "
                "\"=cosd(40*t)\"]]}",
                1),
             y));
}

TEST_CASE("A spin turns the expression-driven rotation; keys replace what they key",
          "[params][pose]") {
  const Scene s = test::load(
      "camera: {}\nnodes:\n"
      "  - rotate: {axis: [1, 0, 0], angle: \"=10*t\"}\n"
      "    translate: [\"=t\", 0, 0]\n"
      "    animate:\n"
      "      spin: {axis: [0, 1, 0], speed: 90}\n"
      "      keys: [{time: 0, translate: [0, 5, 0]}, {time: 2, translate: [0, 7, 0]}]\n");
  const PosedNode p = pose(s, 1.0)[0];
  const Quat expected = quat_from_axis_angle(Vec3(0, 1, 0), glm::radians(90.0)) *
                        quat_from_axis_angle(Vec3(1, 0, 0), glm::radians(10.0));
  CHECK(std::abs(glm::dot(p.local_rotation, expected)) == Approx(1.0));
  CHECK(p.local_translation == Vec3(0, 6, 0));
}

TEST_CASE("Expressions of t are checked at the moment drawn, not at t = 0", "[params][pose]") {
  // A grow-in from nothing: zero at t = 0, which is not an error, nor at any moment (a
  // zero-size node is not drawn); the same for keys that start at scale 0.
  const Scene s = test::load(
      "camera: {}\nnodes:\n"
      "  - {shape: box, scale: \"=smoothstep(t)\"}\n"
      "  - {shape: box, scale: [1, \"=t\", 1]}\n"
      "  - {shape: box, animate: {keys: [{time: 0, scale: 0}, {time: 1, scale: 0.5}]}}\n"
      "  - {shape: box, rotate: {axis: [\"=t\", 0, 0], angle: 30}}\n"
      "  - {shape: box, rotate: {quaternion: [\"=t\", 0, 0, 0]}}\n");
  const std::vector<PosedNode> half = pose(s, 0.5);
  CHECK(half[0].local_scale == Vec3(0.5));
  CHECK(half[1].local_scale == Vec3(1, 0.5, 1));
  CHECK(half[2].local_scale == Vec3(0.25));
  CHECK(std::abs(glm::dot(half[3].local_rotation,
                          quat_from_axis_angle(Vec3(1, 0, 0), glm::radians(30.0)))) == Approx(1.0));
  CHECK(std::abs(half[4].local_rotation.w) == Approx(1.0));
  CHECK(pose(s, 2.0)[0].local_scale == Vec3(1.0));
  // At t = 0 the zero axis is drawn, and is an error there, naming the moment.
  try {
    pose(s, 0.0);
    FAIL("no error");
  } catch (const SceneError& e) {
    REQUIRE(e.messages.size() == 1);
    CHECK(e.messages[0] == "test.yaml:6:26: error: nodes[3].rotate has a zero axis at t = 0");
  }
  // Without t the value is known when loading, and a zero is an error then.
  CHECK_THAT(first_error("params: {k: 0}\ncamera: {}\nnodes: [{shape: box, scale: \"=k\"}]\n"),
             Catch::Contains("must not be zero in any axis"));
}

TEST_CASE("A value that is not finite at a drawn moment names the key and the moment",
          "[params][errors]") {
  const Scene s = test::load("camera: {}\nnodes:\n  - {translate: [\"=1/(t-1)\", 0, 0]}\n");
  CHECK(pose(s, 0.5)[0].local_translation.x == Approx(-2.0));
  try {
    pose(s, 1.0);
    FAIL("no error");
  } catch (const SceneError& e) {
    REQUIRE(e.messages.size() == 1);
    CHECK(e.messages[0] ==
          "test.yaml:3:18: error: \"=1/(t-1)\" of nodes[0].translate[0] is not finite at t = 1");
  }
}

TEST_CASE("The camera follows a node and moves by expressions; lights too", "[params][camera]") {
  const Scene s = test::load(
      "camera: {position: [\"=6*cosd(90*t)\", 2, \"=6*sind(90*t)\"], look_at: target, fov: "
      "\"=30+10*t\"}\n"
      "lights: [{direction: [\"=-1-t\", -1, 0], intensity: \"=0.5*t\"}]\n"
      "nodes:\n  - {name: target, translate: [\"=t\", 1, 0]}\n");
  CHECK(s.camera.look_at_node.node == 0);
  const Camera c = camera_at(s, 1.0, pose(s, 1.0));
  CHECK(c.position.x == Approx(0.0).margin(1e-12));
  CHECK(c.position.z == Approx(6.0));
  CHECK(c.look_at == Vec3(1, 1, 0));
  CHECK(c.fov_degrees == 40.0);
  const std::vector<Light> lights = lights_at(s, 2.0);
  CHECK(lights[0].direction == Vec3(-3, -1, 0));
  CHECK(lights[0].intensity == 1.0);
  CHECK(first_error("camera: {look_at: targte}\nnodes: [{name: target}]\n") ==
        "test.yaml:1:19: error: unknown node \"targte\" as \"look_at\" of the camera (did you mean "
        "\"target\"?)");
}

TEST_CASE("Labels move and grow by expressions of t", "[params][labels]") {
  const Scene s = test::load(
      "camera: {}\nnodes: []\nlabels:\n"
      "  - {text: x, at: [\"=10+100*t\", 40], offset: [0, \"=-5*t\"], size: \"=12+12*t\"}\n");
  const Label l = label_at(s, s.labels[0], 1.0);
  CHECK(l.at == glm::dvec2(110, 40));
  CHECK(l.offset == glm::dvec2(0, -5));
  CHECK(l.size == 24.0);
  const Scene bad =
      test::load("camera: {}\nnodes: []\nlabels:\n  - {text: x, at: [0, 0], size: \"=12-12*t\"}\n");
  CHECK_THROWS_AS(label_at(bad, bad.labels[0], 1.0), SceneError);
}
