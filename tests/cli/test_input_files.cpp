// The files a scene reads: only below its own folder and the folders the user allowed,
// only regular files (no folder, FIFO or device), OBJ material libraries never, and
// face indices that tinyobjloader would wrap refused.
#include <sys/stat.h>

#include <filesystem>

#include "cli_support.hpp"
#include "load/input_file.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;
using quatray::test::TempDir;

namespace {

const std::string kMeshScene =
    "camera: {}\nshapes:\n  tip: {type: mesh, file: FILE}\nnodes: [{shape: tip}]\n";

std::string mesh_scene(const std::string& file) {
  std::string s = kMeshScene;
  return s.replace(s.find("FILE"), 4, file);
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

}  // namespace

TEST_CASE("A scene reads files only below its own folder unless the user allows more",
          "[input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("scene"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  dir.write("elsewhere/tri.obj", kTriangle);
  dir.write("scene/inside.obj", kTriangle);
  const std::string outside = dir.write("scene/outside.yaml", mesh_scene("../elsewhere/tri.obj"));
  const std::string absolute =
      dir.write("scene/absolute.yaml", mesh_scene(dir.file("elsewhere/tri.obj")));
  const std::string inside = dir.write("scene/inside.yaml", mesh_scene("inside.obj"));
  std::filesystem::create_symlink(dir.file("elsewhere/tri.obj"), dir.file("scene/link.obj"));
  const std::string link = dir.write("scene/link.yaml", mesh_scene("link.obj"));

  CHECK(quatray_cli("explain " + inside, dir).status == 0);
  for (const std::string& scene : {outside, absolute, link}) {
    const Run r = quatray_cli("explain " + scene, dir);
    CHECK(r.status == 2);
    CHECK(r.err.find(":3:27: error: mesh file ") != std::string::npos);
    CHECK(r.err.find("may not be read: it is outside the folders a scene may read") !=
          std::string::npos);
  }
  // The user's word widens it: --allow-path (render, animate, explain, check, assemble)
  // or QUATRAY_ALLOW_PATHS.
  CHECK(quatray_cli("explain " + outside + " --allow-path " + dir.file("elsewhere"), dir).status ==
        0);
  CHECK(quatray_cli("explain " + link + " --allow-path " + dir.file("elsewhere"), dir).status == 0);
  CHECK(quatray_cli("explain " + absolute, dir,
                    "QUATRAY_ALLOW_PATHS=/nonexistent:" + dir.file("elsewhere"))
            .status == 0);
  const Run rendered = quatray_cli("render " + outside + " --width 8 --height 8 --samples 1 -o " +
                                       dir.file("o.png") + " --allow-path " + dir.file("elsewhere"),
                                   dir);
  CHECK(rendered.status == 0);
  CHECK(quatray_cli("render " + outside + " -o " + dir.file("p.png"), dir).status == 2);
  CHECK_FALSE(std::filesystem::exists(dir.file("p.png")));
}

TEST_CASE("An instances CSV outside the scene's folder is refused, its text never echoed",
          "[input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("scene"));
  dir.write("secret.csv", "root:x:0:0:secret-line\n");
  const std::string scene = dir.write(
      "scene/s.yaml",
      "camera: {}\nnodes: [{shape: box, instances: {file: " + dir.file("secret.csv") + "}}]\n");
  const Run r = quatray_cli("explain " + scene, dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("may not be read") != std::string::npos);
  CHECK(r.err.find("secret-line") == std::string::npos);
}

TEST_CASE("Only regular files are read: a folder, a FIFO or a device is refused at once",
          "[input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("folder.yaml"));
  REQUIRE(::mkfifo(dir.file("fifo.yaml").c_str(), 0600) == 0);
  REQUIRE(::mkfifo(dir.file("fifo.obj").c_str(), 0600) == 0);
  const std::pair<std::string, std::string> cases[] = {
      {dir.file("folder.yaml"), "it is a folder, not a regular file"},
      {dir.file("fifo.yaml"), "it is a FIFO, not a regular file"},
      {"/dev/zero", "it is a device, not a regular file"},
      {dir.file("missing.yaml"), "No such file or directory"}};
  for (const auto& [path, why] : cases) {
    const Run r = quatray_cli("explain " + path, dir);
    CHECK(r.status == 2);
    CHECK(r.err == path + ": error: cannot read the scene file: " + why + "\n");
  }
  // A mesh that is a FIFO: refused when the scene loads, not read forever later.
  const std::string scene = dir.write("s.yaml", mesh_scene("fifo.obj"));
  const Run r = quatray_cli("render " + scene + " -o " + dir.file("o.png"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("not a regular file") != std::string::npos);
  CHECK_THROWS_AS(quatray::read_input_file(dir.file("fifo.obj")), quatray::InputFileError);
  CHECK(quatray::read_input_file(scene) == mesh_scene("fifo.obj"));
  CHECK_THROWS_WITH(quatray::read_input_file(scene, 10),
                    "it is " + std::to_string(mesh_scene("fifo.obj").size()) +
                        " bytes, more than the 10 quatray reads");
}

TEST_CASE("An OBJ's mtllib is never read, and face indices past 2^31 are refused",
          "[input][errors]") {
  TempDir dir;
  dir.write("m.obj", "mtllib /dev/zero\nmtllib ../../../../etc/shadow\nusemtl x\n" + kTriangle);
  const std::string scene = dir.write("s.yaml", mesh_scene("m.obj"));
  const Run ok = quatray_cli(
      "render " + scene + " --width 8 --height 8 --samples 1 -o " + dir.file("o.png"), dir);
  CHECK(ok.status == 0);
  dir.write("wrap.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967299\n");
  const Run wrapped = quatray_cli(
      "render " + dir.write("w.yaml", mesh_scene("wrap.obj")) + " -o " + dir.file("w.png"), dir);
  CHECK(wrapped.status == 2);
  CHECK(wrapped.err.find("line 4: face index \"4294967299\" is out of range") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("w.png")));
}

TEST_CASE("A scene's output paths stay below the current folder, its own or an allowed one",
          "[input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("scene"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  const std::string image = dir.file("elsewhere/evil.png");
  const std::string scene =
      dir.write("scene/s.yaml",
                "camera: {}\nnodes: []\noutput: {width: 8, height: 8, samples: 1, "
                "file: " +
                    image + "}\n");
  const Run refused = quatray_cli("render " + scene, dir);
  CHECK(refused.status == 2);
  CHECK(refused.err.rfind(scene + ":3:", 0) == 0);
  CHECK(refused.err.find(": error: \"file\" in output \"" + image + "\" may not be written") !=
        std::string::npos);
  CHECK_FALSE(std::filesystem::exists(image));
  // Below the scene's own folder, with -o (the user's own word), or allowed: written.
  const std::string own = dir.write("scene/own.yaml",
                                    "camera: {}\nnodes: []\noutput: {width: 8, height: 8, "
                                    "samples: 1, file: " +
                                        dir.file("scene/out/own.png") + "}\n");
  CHECK(quatray_cli("render " + own, dir).status == 0);
  CHECK(std::filesystem::exists(dir.file("scene/out/own.png")));
  CHECK(quatray_cli("render " + scene + " -o " + dir.file("elsewhere/typed.png"), dir).status == 2);
  CHECK(quatray_cli("render " + scene + " --allow-path " + dir.file("elsewhere"), dir).status == 0);
  CHECK(std::filesystem::exists(image));
  const std::string frames =
      dir.write("scene/f.yaml",
                "camera: {}\nnodes: []\nanimation: {duration: 1, fps: 1}\noutput: {frames: "
                "../../../../../../../tmp/quatray-escape/f_##.png}\n");
  const Run animate = quatray_cli("animate " + frames, dir);
  CHECK(animate.status == 2);
  CHECK(animate.err.find("\"frames\" in output") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists("/tmp/quatray-escape"));
}

TEST_CASE("compare opens only regular files: a device or a FIFO is unreadable at once",
          "[input][compare][errors]") {
  TempDir dir;
  const std::string scene = dir.write("s.yaml", "camera: {}\nnodes: [{shape: sphere}]\n");
  REQUIRE(quatray_cli(
              "render " + scene + " --width 8 --height 8 --samples 1 -o " + dir.file("a.png"), dir)
              .status == 0);
  REQUIRE(::mkfifo(dir.file("fifo.png").c_str(), 0600) == 0);
  // `timeout` turns a hang (what /dev/zero used to cause) into a failure here.
  for (const std::string& other : {std::string("/dev/zero"), dir.file("fifo.png")}) {
    const Run r =
        quatray_cli("compare " + dir.file("a.png") + " " + other, dir, "QUATRAY_TEST=1 timeout 20");
    CHECK(r.status == 2);
    CHECK(r.err == "quatray: error: cannot read " + other + ": it is not a regular file\n");
  }
}
