// quatray serve, through its HTTP surface as the scene format pins it: the PNG and the
// JSON of the render and explain commands byte for byte, 400/404/422, events when the
// scene file changes, and a clean stop on SIGTERM. The server runs as a child process on
// a port it picks itself (--port 0; it prints its URL); curl asks it.
#include "serve_support.hpp"

using namespace quatray;
using test::eventually;
using test::quatray_cli;
using test::Run;
using test::ServeProcess;
using test::slurp;
using test::TempDir;

namespace {

const std::string kScene =
    "params:\n"
    "  phi: {value: 30, min: 0, max: 90, step: 1, label: \"φ\"}\n"
    "animation: {duration: 2, fps: 4}\n"
    "output: {width: 40, height: 24, samples: 2}\n"
    "camera: {position: [0, 0, 6]}\n"
    "nodes:\n"
    "  - name: bar\n"
    "    shape: box\n"
    "    scale: [2, 0.3, 0.3]\n"
    "    rotate: {axis: [0, 0, 1], angle: \"=phi\"}\n"
    "    animate: {spin: {axis: [0, 1, 0], speed: 90}}\n"
    "labels:\n"
    "  - {text: \"phi = {phi:.1f}\", at: [0.05, 0.1]}\n";

}  // namespace

TEST_CASE("serve answers /render.png with the bytes render writes", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  CHECK(server.url().rfind("http://127.0.0.1:", 0) == 0);

  struct Case {
    std::string query, args;
  };
  const Case cases[] = {
      {"", "--time 0"},
      {"?t=0.75&width=33&height=20&samples=3&set.phi=60",
       "--time 0.75 --width 33 --height 20 --samples 3 --set phi=60"},
  };
  for (const Case& c : cases) {
    INFO(c.query);
    REQUIRE(server.get("/render.png" + c.query, dir.file("served.png")) == 200);
    const Run r = quatray_cli("render " + scene + " " + c.args + " -o " + dir.file("cli.png"), dir);
    REQUIRE(r.status == 0);
    const std::string served = slurp(dir.file("served.png")), written = slurp(dir.file("cli.png"));
    CHECK(served.size() > 8);
    CHECK(served == written);
  }
}

TEST_CASE("serve answers /explain.json with what explain --json prints", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  REQUIRE(server.get("/explain.json?t=1.5&set.phi=45", dir.file("served.json")) == 200);
  const Run r = quatray_cli("explain " + scene + " --time 1.5 --set phi=45 --json", dir);
  REQUIRE(r.status == 0);
  CHECK(slurp(dir.file("served.json")) == r.out);
  // From the scene a render kept (as the page asks, after its first pass): the same bytes.
  REQUIRE(server.get("/render.png?t=1.5&width=8&height=8&samples=1&set.phi=45",
                     dir.file("kept.png")) == 200);
  REQUIRE(server.get("/explain.json?t=0.25&set.phi=45", dir.file("kept.json")) == 200);
  CHECK(slurp(dir.file("kept.json")) ==
        quatray_cli("explain " + scene + " --time 0.25 --set phi=45 --json", dir).out);
  // Missing t is 0 (not output.time).
  REQUIRE(server.get("/explain.json", dir.file("zero.json")) == 200);
  CHECK(slurp(dir.file("zero.json")) ==
        quatray_cli("explain " + scene + " --time 0 --json", dir).out);
  REQUIRE(server.get("/api/params", dir.file("params.json")) == 200);
  CHECK(slurp(dir.file("params.json"))
            .find("\"name\": \"phi\", \"value\": 30, \"min\": 0, "
                  "\"max\": 90, \"step\": 1, \"label\": \"φ\", "
                  "\"kind\": \"number\"") != std::string::npos);
}

TEST_CASE("serve answers 400 for a bad query and 404 for another path", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  struct Case {
    std::string path, message;
  };
  const Case bad[] = {
      {"/render.png?bogus=1", "unknown query key \"bogus\""},
      {"/render.png?t=abc", "t: not a number: \"abc\""},
      {"/render.png?t=nan", "t: must be a finite number"},
      {"/render.png?t=-1", "t: must be zero or more"},
      {"/render.png?width=0", "width: 0 is not in [1, 32768]"},
      {"/render.png?height=40000", "height: 40000 is not in [1, 32768]"},
      {"/render.png?width=32768&height=32768", "a 32768x32768 image needs"},
      {"/render.png?samples=1.5", "samples: not a whole number"},
      {"/render.png?set.nope=1", "no parameter \"nope\""},
      {"/render.png?set.phi=120", "phi"},
      {"/render.png?set.phi=[1,2]", "phi"},
      {"/explain.json?width=10", "unknown query key \"width\""},
      {"/explain.json?t=1&t=2", "\"t\" given more than once"},
      {"/explain.json?set.phi=x", "phi"},
  };
  for (const Case& c : bad) {
    INFO(c.path);
    CHECK(server.get(c.path, dir.file("body.txt")) == 400);
    CHECK(slurp(dir.file("body.txt")).find(c.message) != std::string::npos);
  }
  for (const char* path : {"/nothing", "/render.jpg", "/ui/none.js", "/etc/passwd", "/../x"})
    CHECK(server.get(path, dir.file("body.txt")) == 404);
  CHECK(server.get("/", dir.file("page.html")) == 200);
  CHECK(slurp(dir.file("page.html")).find("/ui/explorer.js") != std::string::npos);
  CHECK(server.get("/ui/explorer.js", dir.file("page.js")) == 200);
}

TEST_CASE("serve answers 422 with the messages while the scene does not load", "[serve]") {
  TempDir dir;
  const std::string scene =
      dir.write("scene.yaml", "camera: {}\nnodes:\n  - {name: a, shap: box}\n");
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  for (const char* path : {"/render.png", "/explain.json?t=1"}) {
    INFO(path);
    CHECK(server.get(path, dir.file("body.txt")) == 422);
    CHECK(slurp(dir.file("body.txt")).find(scene + ":3:") != std::string::npos);
  }
}

TEST_CASE("serve sends events when the scene file changes, and stops cleanly on SIGTERM",
          "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const std::string events = dir.file("events.txt");
  std::system(("curl -sN --max-time 120 " + server.url() + "events >" + events + " &").c_str());
  REQUIRE(eventually([&] { return slurp(events).find(": quatray") != std::string::npos; }));

  // A save that writes a new file and renames it over the scene, as editors do.
  dir.write("scene.yaml.new", kScene + "  - {text: \"two\", at: [0.5, 0.5]}\n");
  std::rename(dir.file("scene.yaml.new").c_str(), scene.c_str());
  CHECK(eventually(
      [&] { return slurp(events).find("event: changed\ndata: ") != std::string::npos; }));

  dir.write("scene.yaml", "camera: {}\nnodes: [{name: a, shap: box}]\n");
  CHECK(eventually([&] {
    return slurp(events).find("event: error\ndata: " + scene + ":2:") != std::string::npos;
  }));
  CHECK(server.get("/render.png", dir.file("body.txt")) == 422);

  // Fixed again: it renders again.
  dir.write("scene.yaml", kScene);
  CHECK(eventually([&] {
    const std::string text = slurp(events);
    return text.rfind("event: changed") > text.rfind("event: error");
  }));
  CHECK(server.get("/render.png", dir.file("body.png")) == 200);

  // serve's normal end: exit 0, not 128 + 15 (nothing was cut short).
  CHECK(server.stop() == 0);
}

TEST_CASE("serve: renders racing each other all answer, the newest with its picture", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  // Six at once: each may be superseded (503) by a newer one, but the newest is not.
  std::string script;
  for (int i = 0; i < 6; ++i)
    script += "curl -s -o /dev/null -w '%{http_code}\\n' '" + server.url() +
              "render.png?width=320&height=200&samples=16&t=" + std::to_string(i) + "' >>" +
              dir.file("codes.txt") + " &\n";
  std::system((script + "wait\n").c_str());
  const std::string codes = slurp(dir.file("codes.txt"));
  std::size_t ok = 0, superseded = 0, lines = 0;
  for (std::size_t at = 0; (at = codes.find('\n', at)) != std::string::npos; ++at) ++lines;
  for (std::size_t at = 0; (at = codes.find("200", at)) != std::string::npos; ++at) ++ok;
  for (std::size_t at = 0; (at = codes.find("503", at)) != std::string::npos; ++at) ++superseded;
  INFO(codes);
  CHECK(lines == 6);
  CHECK(ok >= 1);
  CHECK(ok + superseded == 6);
  CHECK(server.get("/render.png", dir.file("after.png")) == 200);
}

TEST_CASE("serve survives a hundred malformed requests and an oversized one", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const std::string port = server.url().substr(server.url().rfind(':') + 1,
                                               server.url().size() - server.url().rfind(':') - 2);
  const std::string script =
      dir.write("garbage.sh",
                "for i in $(seq 1 100); do\n"
                "  case $((i % 4)) in\n"
                "    0) printf 'NONSENSE\\r\\n\\r\\n' ;;\n"
                "    1) printf 'GET /render.png?t=%%%%zz HTTP/1.1\\r\\nHost: x\\r\\n\\r\\n' ;;\n"
                "    2) printf 'GET /explain.json?t=1 HTTP/1.1\\r\\nContent-Length: "
                "99999999\\r\\n\\r\\nxx' ;;\n"
                "    3) head -c 20000 /dev/zero | tr '\\\\0' a ;;\n"
                "  esac | timeout 10 bash -c 'cat > /dev/tcp/127.0.0.1/" +
                    port +
                    "' 2>/dev/null\n"
                    "done\n");
  std::system(("bash " + script).c_str());
  const std::string huge = "/render.png?t=" + std::string(20000, '1');
  const int code = server.get(huge, dir.file("huge.txt"));
  CHECK(code >= 400);
  CHECK(code < 500);
  CHECK(server.get("/render.png?t=0.5", dir.file("after.png")) == 200);
  CHECK(server.get("/explain.json", dir.file("after.json")) == 200);
}

TEST_CASE("serve stops a render whose client went away", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  // Minutes of work; the client gives up after a second.
  std::system(("curl -s -o /dev/null --max-time 1 '" + server.url() +
               "render.png?width=2000&height=2000&samples=1024'")
                  .c_str());
  CHECK(eventually([&] {
    return slurp(dir.file("serve.err")).find("its client went away") != std::string::npos;
  }));
  CHECK(server.get("/render.png", dir.file("after.png")) == 200);
}
