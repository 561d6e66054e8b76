// The scene's `output` settings and the command line (issue 18): each key holds when
// its option is not given, and the option wins when it is, for render, animate and check.
#include <filesystem>

#include "cli/options.hpp"
#include "cli/render_setup.hpp"
#include "cli_support.hpp"
#include "loader_support.hpp"

using namespace quatray;
using test::quatray_cli;
using test::Run;
using test::TempDir;

namespace {

const char* kOutputScene =
    "output: {width: 20, height: 10, samples: 3, max_depth: 7, alpha: true, time: 2.5}\n"
    "animation: {duration: 0.5, fps: 4}\n"
    "camera: {position: [0, 0, 6]}\n"
    "nodes:\n"
    "  - {name: bar, shape: box, scale: [2, 0.3, 0.3], animate: {spin: {axis: [0, 0, 1], "
    "speed: 90}}}\n";

Options parsed(std::vector<std::string> args) {
  std::vector<char*> argv;
  static char program[] = "quatray";
  argv.push_back(program);
  for (auto& a : args) argv.push_back(a.data());
  Options o;
  REQUIRE_FALSE(parse_options(static_cast<int>(argv.size()), argv.data(), o));
  return o;
}

/// The PNG's colour type: 6 RGBA, 2 RGB (byte 25, in the IHDR chunk).
int png_colour_type(const std::string& path) {
  const std::string bytes = test::slurp(path);
  REQUIRE(bytes.size() > 25);
  return static_cast<unsigned char>(bytes[25]);
}

}  // namespace

TEST_CASE("The scene's output settings hold unless an option is given", "[cli][output]") {
  const Scene scene = test::load(kOutputScene);
  for (const std::string command : {"render", "animate"}) {
    INFO(command);
    const RenderSettings own = settings_for(scene, parsed({command, "s.yaml"}));
    CHECK(own.width == 20);
    CHECK(own.height == 10);
    CHECK(own.samples == 3);
    CHECK(own.max_depth == 7);
    CHECK(own.alpha);
    const RenderSettings given =
        settings_for(scene, parsed({command, "s.yaml", "--width", "30", "--height", "40",
                                    "--samples", "5", "--max-depth", "1", "--no-alpha"}));
    CHECK(given.width == 30);
    CHECK(given.height == 40);
    CHECK(given.samples == 5);
    CHECK(given.max_depth == 1);
    CHECK_FALSE(given.alpha);
    Scene opaque = scene;
    opaque.output.alpha = false;
    CHECK_FALSE(settings_for(opaque, parsed({command, "s.yaml"})).alpha);
    CHECK(settings_for(opaque, parsed({command, "s.yaml", "--alpha"})).alpha);
  }
  for (const std::string command : {"render", "explain"}) {
    CHECK(time_for(scene, parsed({command, "s.yaml"})) == 2.5);
    CHECK(time_for(scene, parsed({command, "s.yaml", "--time", "1"})) == 1);
    CHECK(time_for(scene, parsed({command, "s.yaml", "--frame", "2"})) == 0.5);
  }
  // check renders test images of its own size (the scene's `check`), with the scene's
  // alpha, depth and time.
  const RenderSettings checked = settings_for(scene, parsed({"check", "s.yaml"}));
  CHECK(checked.alpha);
  CHECK(checked.max_depth == 7);
  CHECK(time_for(scene, parsed({"check", "s.yaml"})) == 2.5);
}

TEST_CASE("render: output.alpha, size, samples and file from the scene", "[cli][output]") {
  TempDir dir;
  const std::string still = dir.file("still.png");
  std::string text = kOutputScene;
  text.replace(text.find("time: 2.5}"), 10, "time: 2.5, file: " + still + "}");
  const std::string scene = dir.write("s.yaml", text);
  Run r = quatray_cli("render " + scene, dir);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("wrote " + still + ": 20x10, 3 spp") != std::string::npos);
  CHECK(png_colour_type(still) == 6);
  const std::string other = dir.file("other.png");
  r = quatray_cli(
      "render " + scene + " -o " + other + " --width 8 --height 6 --samples 1 --no-alpha", dir);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("wrote " + other + ": 8x6, 1 spp") != std::string::npos);
  CHECK(png_colour_type(other) == 2);
}

TEST_CASE("animate: output.frames and alpha from the scene", "[cli][output]") {
  TempDir dir;
  std::string text = kOutputScene;
  text.replace(text.find("time: 2.5}"), 10, "time: 2.5, frames: " + dir.file("own/f_##.png") + "}");
  const std::string scene = dir.write("s.yaml", text);
  Run r = quatray_cli("animate " + scene, dir);
  REQUIRE(r.status == 0);
  CHECK(png_colour_type(dir.file("own/f_01.png")) == 6);
  r = quatray_cli("animate " + scene + " -o " + dir.file("given/g_##.png") + " --no-alpha", dir);
  REQUIRE(r.status == 0);
  CHECK(png_colour_type(dir.file("given/g_01.png")) == 2);
}

TEST_CASE("check: output.alpha and output.time from the scene", "[cli][output]") {
  TempDir dir;
  std::string text = kOutputScene;
  const std::string animation = "animation: {duration: 0.5, fps: 4}\n";
  text.erase(text.find(animation), animation.size());
  const std::string scene = dir.write("s.yaml", text);
  const Run r = quatray_cli("check " + scene + " --golden " + dir.file("golden") + " --out " +
                                dir.file("out") + " --width 12 --samples 1 --update",
                            dir);
  REQUIRE(r.status == 0);
  CHECK(png_colour_type(dir.file("golden/s.png")) == 6);
  // Rendered at output.time 2.5: the bar turned 225°, the same picture as at 45°.
  const Run still = quatray_cli("render " + scene + " -o " + dir.file("at45.png") +
                                    " --time 0.5 --width 12 --height 6 --samples 1",
                                dir);
  REQUIRE(still.status == 0);
  CHECK(
      quatray_cli("compare " + dir.file("golden/s.png") + " " + dir.file("at45.png"), dir).status ==
      0);
}
