// Limits: inputs that would exhaust the machine or poison the numbers get a clear,
// located error before any work (the rest of the list lives beside its feature:
// image sizes in test_render, nesting in test_loader_errors, scatter counts in
// test_many, mesh indices in test_shapes and test_gltf, overwriting inputs in test_cli).
#include "cli_support.hpp"
#include "loader_support.hpp"

using namespace quatray;
using test::quatray_cli;
using test::Run;
using test::TempDir;

TEST_CASE("NaN and infinity are refused in every kind of numeric input", "[limits][errors]") {
  CHECK(test::errors_of("camera: {fov: .nan}\nnodes: []\n").front() ==
        "test.yaml:1:15: error: \"fov\" in camera must be a finite number, got \".nan\"");
  CHECK(test::errors_of("camera: {}\nnodes: [{translate: [0, .inf, 0]}]\n").front() ==
        "test.yaml:2:25: error: \"translate\"[1] in node \"nodes[0]\" must be a finite number, "
        "got \".inf\"");
  CHECK(test::errors_of("camera: {}\nlights: [{type: point, position: [0, 0, 0], intensity: "
                        "-.inf}]\nnodes: []\n")
            .front()
            .find("must be a finite number") != std::string::npos);
  TempDir dir;
  dir.write("c.csv", "x,y,z,qw,qx,qy,qz\n0,0,nan,1,0,0,0\n");
  const Run csv = quatray_cli(
      "render " +
          dir.write("s.yaml", "camera: {}\nnodes: [{shape: box, instances: {file: c.csv}}]\n") +
          " -o " + dir.file("o.png"),
      dir);
  CHECK(csv.status == 2);
  CHECK(csv.err.find("c.csv:2:5: error: \"z\" must be a finite number, got \"nan\"") !=
        std::string::npos);
  dir.write("nan.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  const Run obj = quatray_cli(
      "render " +
          dir.write("m.yaml",
                    "camera: {}\nshapes: {m: {type: mesh, file: nan.obj}}\nnodes: [{shape: m}]\n") +
          " -o " + dir.file("o.png"),
      dir);
  CHECK(obj.status == 2);
  CHECK(obj.err.find("nan.obj: line 2: \"inf\" is not a finite number") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("o.png")));
}

TEST_CASE("A frame pattern that would overwrite a file the scene reads is refused",
          "[limits][errors][animate]") {
  TempDir dir;
  dir.write("part_1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string scene =
      dir.write("s.yaml",
                "animation: {duration: 1, fps: 2}\ncamera: {}\n"
                "shapes: {m: {type: mesh, file: part_1.obj}}\nnodes: [{shape: m}]\n");
  const Run r = quatray_cli("animate " + scene + " -o " + dir.file("part_#.obj"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("is a file the scene reads") != std::string::npos);
  CHECK(test::slurp(dir.file("part_1.obj")).rfind("v 0 0 0", 0) == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("part_0.obj")));  // not even the first frame
}
