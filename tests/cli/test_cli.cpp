// The command line as a user meets it: exit statuses, messages, files written or not.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

#include "cli_support.hpp"

namespace {

using quatray::test::quatray_cli;
using quatray::test::Run;

const char* kGoodScene =
    "output: {width: 32, height: 24, samples: 1}\n"
    "camera: {position: [0, 0, 6]}\n"
    "nodes:\n"
    "  - name: arm\n"
    "    translate: [1, 0, 0]\n"
    "    rotate: {axis: [0, 0, 1], angle: -90}\n"
    "    children:\n"
    "      - {name: hand, shape: sphere, translate: [0, 2, 0], rotate: {axis: [1, 0, 0], angle: "
    "90}, scale: 0.3}\n";

}  // namespace

TEST_CASE("render writes the image and a one-line summary", "[cli]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("good.yaml", kGoodScene);
  const Run r = quatray_cli("render " + scene + " -o " + dir.file("sub/good.png"), dir);
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists(dir.file("sub/good.png")));
  CHECK(r.err.find("32x24, 1 spp") != std::string::npos);
  CHECK(r.err.find("rays/s") != std::string::npos);
}

TEST_CASE("render defaults to out/<scene name>.png", "[cli]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("named.yaml", kGoodScene);
  const Run r = quatray_cli("render " + scene + " --width 8 --height 8", dir);
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists("out/named.png"));
  std::filesystem::remove("out/named.png");
}

TEST_CASE("A bad scene exits 2 with located errors and writes nothing", "[cli][errors]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write(
      "bad.yaml", "camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, 0, 0], angle: 5}}\n");
  const Run r = quatray_cli("render " + scene + " -o " + dir.file("bad.png"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.rfind(scene + ":3:30: error: rotation axis in rotate of node \"a\" is zero", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.png")));
}

TEST_CASE("Missing scene files and bad options exit 2", "[cli][errors]") {
  quatray::test::TempDir dir;
  Run r = quatray_cli("render " + dir.file("missing.yaml"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("cannot read the scene file") != std::string::npos);
  r = quatray_cli("render " + dir.write("s.yaml", kGoodScene) + " --samples 0", dir);
  CHECK(r.status == 2);
  r = quatray_cli("frobnicate", dir);
  CHECK(r.status == 2);
  r = quatray_cli("", dir);
  CHECK(r.status == 2);
}

TEST_CASE("An unwritable output path exits 1 and writes nothing", "[cli][errors]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("s.yaml", kGoodScene);
  dir.write("file", "not a folder");
  Run r = quatray_cli("render " + scene + " -o " + dir.file("file/x.png"), dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot write") != std::string::npos);
  r = quatray_cli("render " + scene + " -o " + dir.file("x.nosuchformat"), dir);
  CHECK(r.status == 1);
  CHECK_FALSE(std::filesystem::exists(dir.file("x.nosuchformat")));
}

TEST_CASE("Help and version", "[cli]") {
  quatray::test::TempDir dir;
  Run r = quatray_cli("--help", dir);
  CHECK(r.status == 0);
  CHECK(r.out.find("render") != std::string::npos);
  CHECK(r.out.find("explain") != std::string::npos);
  r = quatray_cli("render --help", dir);
  CHECK(r.status == 0);
  CHECK(r.out.find("--samples") != std::string::npos);
  r = quatray_cli("--version", dir);
  CHECK(r.status == 0);
  CHECK(r.out.rfind("quatray ", 0) == 0);
  // One item a line, each library as it reports itself at run time.
  for (const char* line : {"\ncommit: ", "\nEmbree: 3.", "\nEmbree ISA on this CPU: ",
                           "\nOpenImageIO: 2.", "\nTBB: ", "\nlibyaml: 0.", "\nPango: 1."})
    CHECK(r.out.find(line) != std::string::npos);
  CHECK(r.out.find("not loaded") == std::string::npos);
}

TEST_CASE("explain prints each node's rotations in a fixed layout", "[cli][explain]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("s.yaml", kGoodScene);
  const Run r = quatray_cli("explain " + scene, dir);
  CHECK(r.status == 0);
  // hand: local 90° about X; world = q_arm q_hand; position = arm's (1,0,0) + R_z(−90)(0,2,0) = (3,
  // 0, 0).
  const std::string expected =
      "arm\n"
      "  local q = [0.707107, 0.000000, 0.000000, -0.707107]\n"
      "  local axis = [0.000000, 0.000000, -1.000000] angle = 90.000000\n"
      "  local matrix = [[0.000000, 1.000000, 0.000000], [-1.000000, 0.000000, 0.000000], "
      "[0.000000, 0.000000, 1.000000]]\n"
      "  world q = [0.707107, 0.000000, 0.000000, -0.707107]\n"
      "  world axis = [0.000000, 0.000000, -1.000000] angle = 90.000000\n"
      "  world matrix = [[0.000000, 1.000000, 0.000000], [-1.000000, 0.000000, 0.000000], "
      "[0.000000, 0.000000, 1.000000]]\n"
      "  world position = [1.000000, 0.000000, 0.000000]\n"
      "hand\n"
      "  local q = [0.707107, 0.707107, 0.000000, 0.000000]\n"
      "  local axis = [1.000000, 0.000000, 0.000000] angle = 90.000000\n"
      "  local matrix = [[1.000000, 0.000000, 0.000000], [0.000000, 0.000000, -1.000000], "
      "[0.000000, 1.000000, 0.000000]]\n"
      "  world q = [0.500000, 0.500000, -0.500000, -0.500000]\n"
      "  world axis = [0.577350, -0.577350, -0.577350] angle = 120.000000\n"
      "  world matrix = [[0.000000, 0.000000, -1.000000], [-1.000000, 0.000000, 0.000000], "
      "[0.000000, 1.000000, 0.000000]]\n"
      "  world position = [3.000000, 0.000000, 0.000000]\n";
  CHECK(r.out == expected);
}

TEST_CASE("Each kind of bad scene: exit 2, the located message first, no image", "[cli][errors]") {
  struct Case {
    const char* what;
    const char* yaml;
    const char* first_line;  ///< after "FILE:"
  };
  const Case cases[] = {
      {"unknown key", "camera: {}\nnodes:\n  - {name: arm, rotaton: {axis: [0, 0, 1], angle: 5}}\n",
       "3:17: error: unknown key \"rotaton\" in node \"arm\" (did you mean \"rotate\"?)"},
      {"wrong type", "camera: {fov: [40]}\nnodes: []\n",
       "1:15: error: \"fov\" in camera must be a number, got a list"},
      {"zero axis", "camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, 0, 0], angle: 5}}\n",
       "3:30: error: rotation axis in rotate of node \"a\" is zero"},
      {"zero quaternion",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: {w: 0, x: 0, y: 0, z: 0}}}\n",
       "3:36: error: quaternion in rotate of node \"q\" is zero"},
      {"non-finite quaternion",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [.inf, 0, 0, 0]}}\n",
       "3:37: error: \"quaternion\"[0] in rotate of node \"q\" must be a finite number, got "
       "\".inf\""},
      {"non-orthonormal matrix",
       "camera: {}\nnodes:\n  - {name: m, rotate: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0.5, 1]]}}\n",
       "3:32: error: matrix in rotate of node \"m\" is not a rotation: its columns are not "
       "orthonormal (within 1e-4)"},
      {"reflecting matrix",
       "camera: {}\nnodes:\n  - {name: m, rotate: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}\n",
       "3:32: error: matrix in rotate of node \"m\" is not a rotation: its determinant is -1 (a "
       "reflection) (within 1e-4)"},
      {"unknown shape", "camera: {}\nnodes:\n  - {name: b, shape: spere}\n",
       "3:22: error: unknown shape \"spere\" in node \"b\" (did you mean \"sphere\"?)"},
      {"unknown material", "camera: {}\nnodes:\n  - {name: b, shape: sphere, material: golf}\n",
       "3:40: error: unknown material \"golf\" in node \"b\""},
      {"duplicate name", "camera: {}\nnodes:\n  - {name: twin}\n  - {name: twin}\n",
       "4:12: error: duplicate node name \"twin\""},
      {"missing mesh", "camera: {}\nshapes: {m: {type: mesh, file: gone.obj}}\nnodes: []\n",
       "2:32: error: mesh file \"gone.obj\" of shape \"m\" not found"},
      {"format 2", "format: 2\ncamera: {}\nnodes: []\n",
       "1:9: error: unsupported \"format\" 2 (this quatray reads format 1)"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    quatray::test::TempDir dir;
    const std::string scene = dir.write("bad.yaml", c.yaml);
    const Run r = quatray_cli("render " + scene + " -o " + dir.file("bad.png"), dir);
    CHECK(r.status == 2);
    CHECK(r.err.rfind(scene + ":" + c.first_line, 0) == 0);
    CHECK_FALSE(std::filesystem::exists(dir.file("bad.png")));
    CHECK_FALSE(std::filesystem::exists("out/bad.png"));
  }
}

TEST_CASE("An output that is one of the scene's own files is refused", "[cli][errors]") {
  quatray::test::TempDir dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string text =
      "camera: {}\nshapes: {tri: {type: mesh, file: tri.obj}}\nnodes: [{shape: tri}]\n";
  const std::string scene = dir.write("s.yaml", text);
  Run r = quatray_cli("render " + scene + " -o " + scene, dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("is the scene file; refusing to overwrite it") != std::string::npos);
  CHECK(quatray::test::slurp(scene) == text);
  r = quatray_cli("render " + scene + " -o " + dir.file("./tri.obj"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("a file the scene reads") != std::string::npos);
  CHECK(quatray::test::slurp(dir.file("tri.obj")).rfind("v 0 0 0", 0) == 0);
}

TEST_CASE("PNG needs no OpenImageIO; other formats load its module or say why not",
          "[cli][image]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("scene.yaml", kGoodScene);
  const std::string broken_module = "QUATRAY_OIIO_MODULE=" + scene;  // not a library
  const Run png = quatray_cli("render " + scene + " -o " + dir.file("a.png"), dir, broken_module);
  CHECK(png.status == 0);
  CHECK(std::filesystem::exists(dir.file("a.png")));
#ifndef QUATRAY_OIIO_LINKED  // the sanitizer builds link OpenImageIO in (src/CMakeLists.txt)
  const Run exr = quatray_cli("render " + scene + " -o " + dir.file("a.exr"), dir, broken_module);
  CHECK(exr.status == 1);
  CHECK(exr.err.find("this needs OpenImageIO, which quatray loads from libquatray_oiio.so") !=
        std::string::npos);
  CHECK(exr.err.find("invalid ELF header") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("a.exr")));
#endif
  const Run found = quatray_cli("render " + scene + " -o " + dir.file("b.exr"), dir);
  CHECK(found.status == 0);
  CHECK(std::filesystem::exists(dir.file("b.exr")));
}

TEST_CASE("A second SIGTERM ends an animation at once; the first waits for the tile in hand",
          "[cli][signal]") {
  // Four 32x32 tiles at 65 536 samples: seconds of work each, which the first signal
  // cannot cut short (the renderer looks at it between tiles, as an animation keeps the
  // frames it finished). The signals go only once quatray has used 3 s of CPU, well
  // past loading (under 1 s even with the sanitizers), so that a tile is surely in hand.
  quatray::test::TempDir dir;
  const std::string scene = dir.write("slow.yaml",
                                      "output: {width: 128, height: 32, samples: 65536}\n"
                                      "camera: {position: [0, 0, 6]}\n"
                                      "nodes:\n  - {name: ball, shape: sphere}\n");
  const std::string script = dir.write(
      "run.sh", "\"" + std::string(QUATRAY_BINARY) + "\" animate " + scene + " --frames 0 -o " +
                    dir.file("slow_#.png") + " --threads 2 2>" + dir.file("err.txt") +
                    " &\npid=$!\n" + quatray::test::wait_for_cpu_seconds(3) +
                    "kill -TERM $pid\nsleep 0.05\nkill -TERM $pid\n"
                    "wait $pid\necho $? > " +
                    dir.file("status") + "\n");
  REQUIRE(std::system(("bash " + script).c_str()) == 0);
  CHECK(quatray::test::slurp(dir.file("status")) == "143\n");
  CHECK(quatray::test::slurp(dir.file("err.txt")).find("interrupted again: stopping at once") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("slow_0.png")));
}

namespace {

/// Renders `scene` (written as `name` in `dir`, beside its other files), sends one
/// SIGTERM once quatray has used `cpu_seconds` of CPU and checks the clean stop: 143 and
/// its message within 3 s (else the script kills it: 137, which fails), no image.
void check_stops_at_once(quatray::test::TempDir& dir, const std::string& name,
                         const std::string& scene_text, int cpu_seconds) {
  const std::string scene = dir.write(name, scene_text);
  const std::string script = dir.write(
      "run.sh", "\"" + std::string(QUATRAY_BINARY) + "\" render " + scene + " -o " +
                    dir.file("out.png") + " --threads 2 2>" + dir.file("err.txt") + " &\npid=$!\n" +
                    quatray::test::wait_for_cpu_seconds(cpu_seconds) +
                    "kill -TERM $pid\n"
                    "for i in $(seq 1 30); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done\n"
                    "kill -KILL $pid 2>/dev/null\n"
                    "wait $pid\necho $? > " +
                    dir.file("status") + "\n");
  REQUIRE(std::system(("bash " + script).c_str()) == 0);
  INFO(name << " after " << cpu_seconds
            << " s of CPU: " << quatray::test::slurp(dir.file("err.txt")));
  CHECK(quatray::test::slurp(dir.file("status")) == "143\n");
  CHECK(quatray::test::slurp(dir.file("err.txt")).find("quatray: interrupted;") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
}

const std::string kTinyImage =
    "output: {width: 32, height: 32, samples: 1}\ncamera: {position: [0, 0, 6]}\n";

}  // namespace

TEST_CASE("A stop during a long tessellation or BVH build answers at once", "[cli][signal]") {
  // A torus of 4 million quads: some 30 s of tessellation and BVH build before the first
  // tile, signalled once quatray has used 2 s and then 5 s of CPU (tessellating, then
  // building; the sanitizer build alone takes 1 s of CPU to start).
  for (int cpu_seconds : {2, 5}) {
    quatray::test::TempDir dir;
    check_stops_at_once(dir, "fine.yaml",
                        kTinyImage +
                            "shapes: {fine: {type: torus, segments: [2048, 2048]}}\n"
                            "nodes: [{shape: fine}]\n",
                        cpu_seconds);
  }
}

TEST_CASE("A stop while a large mesh is parsed or many copies are instanced answers at once",
          "[cli][signal]") {
  // Work that cannot poll a flag: tinyobjloader parsing a big OBJ, Embree creating three
  // million instances one by one. Before anything is written a signal ends at once.
  quatray::test::TempDir dir;
  {
    std::ofstream obj(dir.file("grid.obj"));
    constexpr int kSide = 1000;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) obj << "v " << x << ' ' << y << " 0\n";
    for (int y = 0; y + 1 < kSide; ++y)
      for (int x = 0; x + 1 < kSide; ++x) {
        const int a = y * kSide + x + 1;
        obj << "f " << a << ' ' << a + 1 << ' ' << a + kSide + 1 << ' ' << a + kSide << '\n';
      }
  }
  check_stops_at_once(
      dir, "mesh.yaml",
      kTinyImage +
          "shapes: {grid: {type: mesh, file: grid.obj}}\n"
          "nodes: [{shape: grid, scale: 0.001}, {shape: box, scale: 0.001, scatter: "
          "{count: 3000000, seed: 1, within: [[-1, -1, -1], [1, 1, 1]]}}]\n",
      2);
  check_stops_at_once(dir, "many.yaml",
                      kTinyImage +
                          "nodes: [{shape: box, scale: 0.001, scatter: {count: 3000000, seed: 1, "
                          "within: [[-1, -1, -1], [1, 1, 1]]}}]\n",
                      2);
}
