// quatray serve's /api/pick (the node under a point of the picture, by a camera ray) and
// the scene it keeps between requests (re-posed per moment, reloaded when a file changes):
// its pictures stay byte for byte what `render` writes.
#include "serve_support.hpp"

using namespace quatray;
using test::eventually;
using test::quatray_cli;
using test::Run;
using test::ServeProcess;
using test::slurp;
using test::TempDir;

namespace {

// A 90° field of view from z = 6 on an 80x80 picture: a point (x, y, 0) shows at pixel
// (40 + 40 x / 6, 40 - 40 y / 6). The hub sits in the middle; "tip" hangs 1.5 above the
// origin from a group that spins 90° a second about +Z, so at t = 0 it shows at (40, 30)
// and at t = 1 at (30, 40); the two copies of "dots" sit around (1.5, -1.5), at (50, 50).
// In explain's order: hub 0, dots 1, dots[0] 2, dots[1] 3, turn 4, tip 5.
const std::string kScene =
    "params:\n"
    "  r: {value: 0.4, min: 0.1, max: 1}\n"
    "output: {width: 80, height: 80, samples: 1}\n"
    "camera: {position: [0, 0, 6], fov: 90}\n"
    "nodes:\n"
    "  - {name: hub, shape: box, scale: 0.5}\n"
    "  - name: dots\n"
    "    shape: box\n"
    "    scatter: {count: 2, seed: 3, within: [[1.4, -1.6, -0.1], [1.6, -1.4, 0.1]], scale: [0.5, "
    "0.5]}\n"
    "  - name: turn\n"
    "    animate: {spin: {axis: [0, 0, 1], speed: 90}}\n"
    "    children:\n"
    "      - {name: tip, shape: sphere, translate: [0, 1.5, 0], scale: \"=r\"}\n";

std::string picked(const ServeProcess& server, const TempDir& dir, const std::string& query) {
  const int code = server.get("/api/pick?" + query, dir.file("pick.json"));
  return std::to_string(code) + " " + slurp(dir.file("pick.json"));
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double distance_in(const std::string& answer) {
  const std::size_t at = answer.find("\"distance\": ");
  return at == std::string::npos ? -1 : std::stod(answer.substr(at + 12));
}

}  // namespace

TEST_CASE("serve picks the node a camera ray meets, and nothing where it meets nothing",
          "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());

  std::string hit = picked(server, dir, "x=40&y=40");
  INFO(hit);
  CHECK(has(hit, "200 {\"hit\": true, \"index\": 0, \"node\": \"hub\", \"copy\": null"));
  // The box's front face is at z = 0.25, 5.75 from the camera along the axis.
  CHECK(distance_in(hit) == Approx(5.75).epsilon(1e-6));

  hit = picked(server, dir, "t=0&x=40.5&y=30");
  CHECK(has(hit, "\"index\": 5, \"node\": \"tip\""));
  // A second later the group has turned 90° about +Z: the tip is on the left.
  hit = picked(server, dir, "t=1&x=30&y=40.5");
  CHECK(has(hit, "\"index\": 5, \"node\": \"tip\""));
  hit = picked(server, dir, "t=1&x=40.5&y=30");
  CHECK(has(hit, "200 {\"hit\": false, \"index\": null, \"node\": null, \"copy\": null}"));

  hit = picked(server, dir, "x=50&y=50");
  CHECK((has(hit, "\"index\": 2, \"node\": \"dots[0]\", \"copy\": 0") ||
         has(hit, "\"index\": 3, \"node\": \"dots[1]\", \"copy\": 1")));

  // A corner of the picture: the ray leaves the scene.
  CHECK(has(picked(server, dir, "x=1&y=79"), "200 {\"hit\": false"));
  // Sizes scale the point: the middle of a 400x100 picture is still the hub.
  CHECK(has(picked(server, dir, "x=200&y=50&width=400&height=100"), "\"node\": \"hub\""));
  // Parameters as on render: a bigger tip reaches where the small one does not.
  CHECK(has(picked(server, dir, "x=45&y=30"), "\"hit\": false"));
  CHECK(has(picked(server, dir, "x=45&y=30&set.r=0.9"), "\"node\": \"tip\""));
}

TEST_CASE("serve answers 400 for a pick it cannot make", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const std::pair<std::string, std::string> bad[] = {
      {"x=10", "x and y"},
      {"y=10", "x and y"},
      {"x=a&y=1", "x: not a number"},
      {"x=81&y=1", "outside the 80x80 picture"},
      {"x=1&y=-1", "outside the 80x80 picture"},
      {"x=1&y=1&samples=4", "unknown query key \"samples\""},
      {"x=1&y=1&set.nope=2", "no parameter \"nope\""},
      {"x=1&y=1&width=0", "width: 0 is not in"},
  };
  for (const auto& [query, message] : bad) {
    INFO(query);
    const std::string answer = picked(server, dir, query);
    CHECK(answer.rfind("400 ", 0) == 0);
    CHECK(has(answer, message));
  }
}

TEST_CASE("serve's /api/nodes lists a few copies of each node as explain --json has them",
          "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const Run r = quatray_cli("explain " + scene + " --time 0.5 --set r=0.7 --json", dir);
  REQUIRE(r.status == 0);
  // explain --json's lines, one node a line: the head, hub, dots, dots[0], dots[1], turn,
  // tip and the (empty) labels.
  std::vector<std::string> line;
  for (std::size_t at = 0, end; (end = r.out.find('\n', at)) != std::string::npos; at = end + 1)
    line.push_back(r.out.substr(at, end - at) + "\n");
  REQUIRE(line.size() == 8);
  REQUIRE(line[4].find("\"dots[1]\"") != std::string::npos);
  const auto nodes = [&](const std::string& query) {
    REQUIRE(server.get("/api/nodes?t=0.5&set.r=0.7&" + query, dir.file("nodes.json")) == 200);
    return slurp(dir.file("nodes.json"));
  };
  // The node with copies says how many; every line is explain's, byte for byte.
  std::string dots = line[2];
  dots.insert(dots.size() - 3, ", \"copies\": 2");  // before its closing "},\n"
  CHECK(nodes("copies=1") == line[0] + line[1] + dots + line[3] + line[5] + line[6] + line[7]);
  // show names a copy beyond those listed: it comes in its place.
  CHECK(nodes("copies=0&show=dots%5B1%5D") ==
        line[0] + line[1] + dots + line[4] + line[5] + line[6] + line[7]);
  // Without copies, ten of each are listed: here both.
  CHECK(nodes("show=hub") ==
        line[0] + line[1] + dots + line[3] + line[4] + line[5] + line[6] + line[7]);
  for (const char* bad : {"copies=-1", "copies=1.5", "copies=1001", "samples=1"}) {
    INFO(bad);
    CHECK(server.get(std::string("/api/nodes?") + bad, dir.file("bad.txt")) == 400);
  }
}

TEST_CASE("serve's kept scene renders what render writes at every moment, and follows edits",
          "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const auto same = [&](const std::string& query, const std::string& args) {
    INFO(query);
    REQUIRE(server.get("/render.png?" + query, dir.file("served.png")) == 200);
    const Run r = quatray_cli("render " + scene + " " + args + " -o " + dir.file("cli.png"), dir);
    REQUIRE(r.status == 0);
    return slurp(dir.file("served.png")) == slurp(dir.file("cli.png"));
  };
  // The same parameters at other moments (the kept scene re-posed), back to an earlier
  // one, and other parameters (loaded again).
  CHECK(same("t=0", "--time 0"));
  CHECK(same("t=0.5&samples=3", "--time 0.5 --samples 3"));
  CHECK(same("t=1.25", "--time 1.25"));
  CHECK(same("t=0.5", "--time 0.5"));
  CHECK(same("t=0.5&set.r=0.8", "--time 0.5 --set r=0.8"));
  CHECK(same("t=0.75", "--time 0.75"));

  // An edit in place, at once (before the watcher's quiet period is over): the kept
  // scene is not used for the new file.
  std::string edited = kScene;
  edited.replace(edited.find("scale: 0.5}"), 11, "scale: 1.5}");
  dir.write("scene.yaml", edited);
  CHECK(same("t=0.75", "--time 0.75"));
  CHECK(distance_in(picked(server, dir, "x=40&y=40")) == Approx(5.25).epsilon(1e-6));
}
