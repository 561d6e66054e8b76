// Labels: the keys and their errors, Pango markup and fonts checked before rendering,
// text drawn where it was placed (and nowhere else), anchors at projected origins.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "accel/instances.hpp"
#include "label_support.hpp"
#include "loader_support.hpp"
#include "overlay/labels.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "scene/moment.hpp"
#include "scene/node_report.hpp"

using namespace quatray;
using test::errors_of;

namespace {

const std::string kScene =
    "output: {width: 320, height: 180}\n"
    "camera: {position: [0, 0, 10], look_at: [0, 0, 0], fov: 40}\n"
    "nodes:\n"
    "  - {name: centre, translate: [0, 0, 0]}\n"
    "  - {name: right, translate: [2, 1, 0]}\n"
    "  - {name: behind, translate: [0, 0, 20]}\n";

Scene with_labels(const std::string& labels) {
  return test::load(kScene + "labels:\n" + labels);
}

std::string check_error(const Scene& scene) {
  try {
    check_labels(scene);
  } catch (const SceneError& e) {
    REQUIRE_FALSE(e.messages.empty());
    return e.messages.front();
  }
  return "";
}

Image flat(int width, int height, glm::vec4 value) {
  return Image{width, height, std::vector<glm::vec4>(std::size_t(width) * height, value)};
}

bool inside(const LabelBox& b, int x, int y, double margin) {
  return x + 1 > b.x - margin && x < b.x + b.width + margin && y + 1 > b.y - margin &&
         y < b.y + b.height + margin;
}

}  // namespace

TEST_CASE("Label keys are read as the spec writes them", "[labels]") {
  const Scene s = with_labels(
      "  - {text: \"<i>q</i><sub>2</sub>\", at: [12, 34.5], size: 30, color: [1, 0, 0]}\n"
      "  - {text: moon, anchor: right, offset: [0, -20], align: center, font: DejaVu Serif}\n");
  REQUIRE(s.labels.size() == 2);
  CHECK(s.labels[0].text == "<i>q</i><sub>2</sub>");
  CHECK(s.labels[0].at == glm::dvec2(12, 34.5));
  CHECK(s.labels[0].size == 30);
  CHECK(s.labels[0].color == Color(1, 0, 0));
  CHECK(s.labels[0].anchor_node.node == -1);
  CHECK(s.labels[1].anchor_node.node == test::index_named(s, "right"));
  CHECK(s.labels[1].anchor_node.copy == -1);
  CHECK(s.labels[1].offset == glm::dvec2(0, -20));
  CHECK(s.labels[1].align == LabelAlign::Center);
  CHECK(s.labels[1].font == "DejaVu Serif");
  CHECK(s.labels[1].size == 24);               // the default em size
  CHECK(s.labels[1].color == Color(1, 1, 1));  // default: white
}

TEST_CASE("Bad labels are errors at the key", "[labels][errors]") {
  const auto first = [](const std::string& labels) {
    return test::first_error(kScene + "labels:\n" + labels);
  };
  CHECK(first("  - {at: [1, 2]}\n") == "test.yaml:8:5: error: labels[0] has no \"text\"");
  CHECK(first("  - {text: hi}\n") ==
        "test.yaml:8:5: error: labels[0] needs \"at\" (a pixel position) or \"anchor\" (a node "
        "name)");
  CHECK(first("  - {text: hi, at: [1, 2], anchor: centre}\n") ==
        "test.yaml:8:16: error: labels[0] has both \"at\" and \"anchor\" (give one)");
  CHECK(first("  - {text: hi, anchor: centr}\n") ==
        "test.yaml:8:24: error: unknown node \"centr\" as \"anchor\" of labels[0] (did you mean "
        "\"centre\"?)");
  CHECK(first("  - {text: hi, at: [1, 2], size: 0}\n") ==
        "test.yaml:8:34: error: \"size\" in labels[0] must be greater than 0, got 0");
  CHECK(first("  - {text: hi, at: [1]}\n") ==
        "test.yaml:8:20: error: \"at\" in labels[0] must be a list of 2 numbers, got 1");
  CHECK(first("  - {text: hi, at: [1, 2], colour: [1, 1, 1]}\n") ==
        "test.yaml:8:28: error: unknown key \"colour\" in labels[0] (did you mean \"color\"?)");
}

TEST_CASE("Markup and fonts are checked before rendering, with the label's position",
          "[labels][errors]") {
  CHECK(check_error(with_labels("  - {text: \"<i>q</i><sub>2</sub> ≠ φ\", at: [0, 0]}\n")) == "");
  CHECK(check_error(with_labels("  - {text: \"<i>q</b>\", at: [0, 0]}\n"))
            .rfind("test.yaml:8:12: error: bad markup in \"text\" of labels[0]: Element", 0) == 0);
  CHECK(check_error(with_labels("  - {text: q, at: [0, 0], font: DejaVu Sanz}\n")) ==
        "test.yaml:8:33: error: font \"DejaVu Sanz\" of labels[0] is not installed (did you mean "
        "\"DejaVu Sans\"?)");
}

TEST_CASE("Projecting a point inverts the camera ray through it", "[labels][camera]") {
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    Camera c;
    c.position = {3, 2, 9}, c.look_at = {0, 0.5, 0}, c.projection = projection;
    const CameraModel camera(c, 640, 360);
    for (const glm::dvec2 pixel : {glm::dvec2(0, 0), glm::dvec2(320, 180), glm::dvec2(611.5, 17)}) {
      const Ray ray = camera.ray(pixel.x, pixel.y);
      const auto back = camera.project(glm::dvec3(ray.origin) + 7.0 * glm::dvec3(ray.direction));
      REQUIRE(back);
      CHECK(back->x == Approx(pixel.x).margin(1e-3));
      CHECK(back->y == Approx(pixel.y).margin(1e-3));
    }
  }
  Camera c;
  const CameraModel camera(c, 640, 360);
  CHECK_FALSE(camera.project({0, 0, 11}));  // behind the camera at z = 10
}

TEST_CASE("Anchored labels sit at their node's projected origin", "[labels]") {
  const Scene s = with_labels(
      "  - {text: a, anchor: centre}\n"
      "  - {text: b, anchor: centre, align: center, offset: [0, -10]}\n"
      "  - {text: c, anchor: behind}\n"
      "  - {text: d, at: [10, 20]}\n");
  const auto boxes = test::place_labels(s, 0, 320, 180);
  REQUIRE(boxes.size() == 4);
  CHECK(boxes[0].visible);
  CHECK(boxes[0].x == Approx(160));
  CHECK(boxes[0].y == Approx(90));
  CHECK(boxes[1].x + boxes[1].width / 2 == Approx(160));
  CHECK(boxes[1].y == Approx(80));
  CHECK_FALSE(boxes[2].visible);
  CHECK(boxes[3].x == 10);
  CHECK(boxes[3].y == 20);
  CHECK(boxes[3].height == Approx(24 * 1.17).epsilon(0.1));  // a line of a 24 px font

  SECTION("pixels of the image made, whatever its size (the contract)") {
    const auto twice = test::place_labels(s, 0, 640, 360);
    CHECK(twice[3].x == 10);
    CHECK(twice[3].y == 20);
    CHECK(twice[3].size == 24);
    CHECK(twice[3].height == Approx(boxes[3].height));
    CHECK(twice[0].x == Approx(320));  // an anchor is where its node is in this image
  }
  SECTION("with label_units: output, pixels of the scene's image, scaled to the one made") {
    Scene scaled = s;
    scaled.output.labels_in_output_pixels = true;
    const auto same = test::place_labels(scaled, 0, 320, 180);
    CHECK(same[3].x == 10);
    CHECK(same[3].size == 24);
    const auto twice = test::place_labels(scaled, 0, 640, 360);
    CHECK(twice[3].x == 20);
    CHECK(twice[3].y == 40);
    CHECK(twice[3].size == 48);
    CHECK(twice[3].height == Approx(2 * boxes[3].height).epsilon(0.02));
    CHECK(twice[0].x == Approx(320));
  }
}

TEST_CASE("A copy is a node name too: look_at and anchor follow copy k", "[labels][camera]") {
  // Copies are named NODE[k] (spec: Many instances); under a turned and moved parent, and
  // spinning, so that the copy's own world origin is the only right answer.
  const std::string nodes =
      "nodes:\n"
      "  - name: group\n"
      "    translate: [1, 0, 0]\n"
      "    rotate: {axis: [0, 0, 1], angle: 30}\n"
      "    children:\n"
      "      - {name: st, shape: sphere, scale: 0.3, scatter: {count: 3, seed: 1, within: "
      "[[-3, -2, -3], [3, 2, 3]], spin: 45}}\n";
  const Scene s = test::load("camera: {position: [0, 0, 10], look_at: \"st[1]\"}\n" + nodes +
                             "labels: [{text: x, anchor: \"st[2]\"}]\n");
  const int st = test::index_named(s, "st");
  CHECK(s.camera.look_at_node.node == st);
  CHECK(s.camera.look_at_node.copy == 1);
  CHECK(s.labels[0].anchor_node.node == st);
  CHECK(s.labels[0].anchor_node.copy == 2);
  const double t = 0.5;
  const std::vector<PosedNode> posed = pose(s, t);
  const Camera camera = camera_at(s, t, posed);
  CHECK(camera.look_at == copy_report(s, posed, st, 1, t).position);
  const auto point =
      CameraModel(camera, 320, 180).project(copy_report(s, posed, st, 2, t).position);
  REQUIRE(point);
  const auto boxes = test::place_labels(s, t, 320, 180);
  CHECK(boxes[0].x == Approx(point->x));
  CHECK(boxes[0].y == Approx(point->y));
  // Past the last copy, or a copy of a node without copies: unknown, as any other name.
  CHECK(test::first_error("camera: {look_at: \"st[3]\"}\n" + nodes) ==
        "test.yaml:1:19: error: unknown node \"st[3]\" as \"look_at\" of the camera (\"st\" has "
        "3 copies, st[0] to st[2])");
  CHECK(test::first_error("camera: {}\n" + nodes + "labels: [{text: x, anchor: \"group[0]\"}]\n")
            .find("unknown node \"group[0]\" as \"anchor\" of labels[0] (\"group\" has no "
                  "copies)") != std::string::npos);
  // A skin's joints are nodes: a copy is none.
  CHECK(test::first_error("camera: {}\n" + nodes +
                          "  - {name: b, shape: box, skin: {joints: [group, \"st[1]\"]}}\n")
            .find("unknown node \"st[1]\" as a joint in the skin of node \"b\"") !=
        std::string::npos);
}

TEST_CASE("label_units in output is read, and checked", "[labels][errors]") {
  CHECK(test::load("output: {label_units: output}\ncamera: {}\nnodes: []\n")
            .output.labels_in_output_pixels);
  CHECK_FALSE(test::load("output: {label_units: image}\ncamera: {}\nnodes: []\n")
                  .output.labels_in_output_pixels);
  CHECK_FALSE(test::load("camera: {}\nnodes: []\n").output.labels_in_output_pixels);
  CHECK_THAT(test::first_error("output: {label_units: pixels}\ncamera: {}\nnodes: []\n"),
             Catch::StartsWith("test.yaml:1:23: error: \"label_units\" in output must be image"));
}

TEST_CASE("Label text is drawn inside its box and nowhere else", "[labels]") {
  const Scene s = with_labels(
      "  - {text: \"<i>q</i><sub>2</sub><i>q</i><sub>1</sub> ≠ <i>q</i><sub>1</sub><i>q</i>"
      "<sub>2</sub>\", at: [10, 10], size: 28}\n"
      "  - {text: \"<b>V</b><sup>⊥</sup> θ = 2φ\", anchor: right, color: [1, 0.5, 0]}\n");
  const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
  Image image = flat(320, 180, background);
  test::draw_labels(s, 0, image);
  const auto boxes = test::place_labels(s, 0, 320, 180);
  int changed[2] = {0, 0};
  glm::vec4 brightest(0.0f);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      if (p == background) continue;
      const bool in0 = inside(boxes[0], x, y, 4), in1 = inside(boxes[1], x, y, 4);
      INFO("pixel " << x << ", " << y);
      REQUIRE((in0 || in1));  // a text pixel outside every box (4 px for italic overhang)
      ++changed[in0 ? 0 : 1];
      if (in1) brightest = glm::max(brightest, p);
    }
  CHECK(changed[0] > 200);
  CHECK(changed[1] > 100);
  // Fully covered pixels take the label's colour exactly; alpha stays 1.
  CHECK(brightest.r == Approx(1.0f).margin(1e-3));
  CHECK(brightest.g == Approx(0.5f).margin(1e-3));
  CHECK(brightest.b <= background.b + 1e-4f);  // coverage only mixes the two
  CHECK(brightest.a == 1.0f);
}

TEST_CASE("Labels are opaque over a transparent background", "[labels]") {
  const Scene s = with_labels("  - {text: \"██\", at: [10, 10], size: 40}\n");
  Image image = flat(320, 180, glm::vec4(0.0f));
  test::draw_labels(s, 0, image);
  const glm::vec4 p = image.at(20, 30);  // inside the full blocks
  CHECK(p.a == 1.0f);
  CHECK(p.r == Approx(1.0f));
  CHECK(image.at(300, 170) == glm::vec4(0.0f));
}

TEST_CASE("Labels that would not show are warned about, with their position", "[labels]") {
  const Scene s = with_labels(
      "  - {text: a, anchor: behind}\n"
      "  - {text: b, at: [400, 10]}\n"
      "  - {text: c, at: [300, 10]}\n");
  const auto warnings = test::label_warnings(s, 0, 320, 180);
  REQUIRE(warnings.size() == 2);
  CHECK(
      warnings[0] ==
      "test.yaml:8:5: warning: labels[0] is not drawn: its anchor \"behind\" is behind the camera");
  CHECK(warnings[1] == "test.yaml:9:5: warning: labels[1] is not drawn: it lies outside the image");
}

TEST_CASE("Every lecture scene's labels show where they were placed, and nothing else changes",
          "[labels][lectures]") {
  const std::string folder = std::string(QUATRAY_SOURCE_DIR) + "/scenes/lectures";
  std::vector<std::string> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") scenes.push_back(entry.path().string());
  std::sort(scenes.begin(), scenes.end());
  REQUIRE(scenes.size() >= 8);
  for (const std::string& path : scenes) {
    INFO(path);
    const Scene scene = load_scene(path);
    REQUIRE_NOTHROW(check_labels(scene));
    REQUIRE_FALSE(scene.labels.empty());
    const int width = 480, height = 270;  // half the lectures' size: labels scale along
    CHECK(test::label_warnings(scene, scene.output.time, width, height).empty());
    Device device;
    InstancedScene instances(device, scene, scene.output.time);
    RenderSettings settings;
    settings.width = width, settings.height = height, settings.samples = 1;
    RenderStats stats;
    const Image plain = render(scene, instances, settings, stats);
    Image labelled = plain;
    test::draw_labels(scene, scene.output.time, labelled);
    const auto boxes = test::place_labels(scene, scene.output.time, width, height);
    std::vector<int> changed(boxes.size(), 0);
    int stray = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        if (labelled.at(x, y) == plain.at(x, y)) continue;
        bool placed = false;
        for (std::size_t i = 0; i < boxes.size(); ++i)
          if (inside(boxes[i], x, y, 3)) ++changed[i], placed = true;
        stray += !placed;
      }
    CHECK(stray == 0);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      INFO("labels[" << i << "]: " << scene.labels[i].text);
      // Text shows: at least a twentieth of its box differs from the render beneath.
      CHECK(changed[i] >= boxes[i].width * boxes[i].height / 20);
    }
  }
}

TEST_CASE("Label errors come with the loader's, in file order", "[labels][errors]") {
  LoadOptions drawing;
  drawing.check_labels = [](const Scene& scene, Diagnostics& diag, bool values_ready) {
    check_labels(scene, diag, values_ready);
  };
  const auto errors = [&](const std::string& yaml) {
    try {
      load_scene_text(yaml, "test.yaml", drawing);
    } catch (const SceneError& e) {
      return e.messages;
    }
    return std::vector<std::string>{};
  };
  const std::string labels =
      "labels:\n"
      "  - {text: \"<b>bold\", at: [1, 1]}\n"
      "  - {text: \"<b>{t}\", at: [1, 1]}\n"
      "  - {text: fine, at: [1, 1], font: DejaVu Sanz}\n";
  // A node's error after the labels: all in file order. The label showing a value is not
  // checked while the scene has other errors (it cannot be posed).
  std::vector<std::string> e =
      errors(kScene.substr(0, kScene.find("nodes:")) + labels + "nodes:\n  - {name: a, scal: 2}\n");
  REQUIRE(e.size() == 3);
  CHECK(e[0].rfind("test.yaml:4:12: error: bad markup in \"text\" of labels[0]", 0) == 0);
  CHECK(e[1].rfind("test.yaml:6:36: error: font \"DejaVu Sanz\" of labels[2] is not installed",
                   0) == 0);
  CHECK(e[2].rfind("test.yaml:8:15: error: unknown key \"scal\"", 0) == 0);
  // Without the node's error, the label with a value is checked too.
  e = errors(kScene + labels);
  REQUIRE(e.size() == 3);
  CHECK(e[1].rfind("test.yaml:9:12: error: bad markup in \"text\" of labels[1]", 0) == 0);
  // Without a checker (explain, export: nothing is drawn) labels are not checked.
  CHECK_NOTHROW(test::load(kScene + labels));
}
