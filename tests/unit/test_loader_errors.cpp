// Bad scenes: each problem is reported as FILE:LINE:COL: error: ..., naming the key
// and the node, the first line printed being the first problem in the file.
#include "loader_support.hpp"

using namespace quatray;
using test::errors_of;

using test::first_error;

TEST_CASE("Unknown keys are errors with the closest known key suggested", "[errors]") {
  CHECK(first_error(
            "camera: {}\nnodes:\n  - name: arm\n    rotaton: {axis: [0, 0, 1], angle: 5}\n") ==
        "test.yaml:4:5: error: unknown key \"rotaton\" in node \"arm\" (did you mean \"rotate\"?)");
  CHECK(first_error("camera: {fvo: 30}\nnodes: []\n") ==
        "test.yaml:1:10: error: unknown key \"fvo\" in camera (did you mean \"fov\"?)");
  CHECK(first_error("camera: {}\nnodes: []\nlight: []\n") ==
        "test.yaml:3:1: error: unknown key \"light\" in the scene (did you mean \"lights\"?)");
  // Every key a material takes is suggested, emission too.
  CHECK(first_error("camera: {}\nnodes: []\nmaterials: {glow: {emision: [1, 1, 1]}}\n") ==
        "test.yaml:3:20: error: unknown key \"emision\" in material \"glow\" (did you mean "
        "\"emission\"?)");
  // include too, which is read before the rest, and in an included file as in the scene.
  CHECK(first_error("camera: {}\nnodes: []\ninclde: [a.yaml]\n") ==
        "test.yaml:3:1: error: unknown key \"inclde\" in the scene (did you mean \"include\"?)");
}

TEST_CASE("Suggestions: another case, a few edits, or the word a key begins like", "[errors]") {
  // Shortened or pluralised keys get the key meant, and once: no second error about the
  // rotation that the misspelt form left empty.
  CHECK(errors_of("camera: {}\nnodes:\n  - {name: d, childs: []}\n") ==
        std::vector<std::string>{"test.yaml:3:15: error: unknown key \"childs\" in node \"d\" (did "
                                 "you mean \"children\"?)"});
  CHECK(errors_of("camera: {}\nnodes:\n  - {name: e, rotate: {quat: [1, 0, 0, 0]}}\n") ==
        std::vector<std::string>{"test.yaml:3:24: error: unknown key \"quat\" in rotate of node "
                                 "\"e\" (did you mean \"quaternion\"?)"});
  // In expressions a call suggests a function and a bare name a variable.
  CHECK_THAT(first_error("camera: {}\nnodes: [{translate: [\"=Sin(0)\", 0, 0]}]\n"),
             Catch::EndsWith("unknown function Sin (did you mean \"sin\"?)"));
  CHECK_THAT(first_error("camera: {}\nnodes: [{translate: [\"=PI\", 0, 0]}]\n"),
             Catch::EndsWith("unknown name \"PI\" (did you mean \"pi\"?)"));
  CHECK_THAT(
      first_error("params: {phi: 1}\ncamera: {}\nnodes: [{translate: [\"=sqr(phi)\", 0, 0]}]\n"),
      Catch::EndsWith("unknown function sqr (did you mean \"sqrt\"?)"));
  // Far from every key: no guess.
  CHECK_THAT(first_error("camera: {}\nnodes:\n  - {zebra: 1}\n"),
             Catch::EndsWith("unknown key \"zebra\" in node \"nodes[0]\""));
}

TEST_CASE("A node is named in messages even when its name comes after the problem", "[errors]") {
  CHECK(first_error("camera: {}\nnodes:\n  - scale: big\n    name: late\n") ==
        "test.yaml:3:12: error: \"scale\" in node \"late\" must be a number, got \"big\"");
  CHECK(first_error("camera: {}\nnodes:\n  - {}\n  - children: [{translate: [1, 2]}]\n") ==
        "test.yaml:4:28: error: \"translate\" in node \"nodes[1].children[0]\" must be a list of 3 "
        "numbers, got 2");
}

TEST_CASE("Wrong types name the key and what was found", "[errors]") {
  CHECK(first_error("camera: {fov: wide}\nnodes: []\n") ==
        "test.yaml:1:15: error: \"fov\" in camera must be a number, got \"wide\"");
  CHECK(first_error("camera: {fov: \"30\"}\nnodes: []\n") ==
        "test.yaml:1:15: error: \"fov\" in camera must be a number, got \"30\"");
  CHECK(first_error("output: {width: 12.5}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:17: error: \"width\" in output must be a whole number from 1 to 32768, got "
        "\"12.5\"");
  CHECK(first_error("output: {width: \"=12.5\"}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:17: error: \"width\" in output must be a whole number from 1 to 32768, got "
        "12.5 from \"=12.5\"");
  CHECK(first_error("output: {width: \"=2*20000\"}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:17: error: \"width\" in output must be a whole number from 1 to 32768, got "
        "40000 from \"=2*20000\"");
  CHECK(first_error("camera: {}\nnodes: {}\n") ==
        "test.yaml:2:8: error: nodes must be a list, got a mapping");
  CHECK(first_error("camera: {}\nnodes: []\nmaterials: {m: {color: [1, 0]}}\n") ==
        "test.yaml:3:24: error: \"color\" in material \"m\" must be a list of 3 numbers, got 2");
}

TEST_CASE("Zero axes and zero or non-finite quaternions are errors", "[errors][rotation]") {
  CHECK(first_error("camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, 0, 0], angle: 10}}\n") ==
        "test.yaml:3:30: error: rotation axis in rotate of node \"a\" is zero");
  CHECK(first_error("camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [0, 0, 0, 0]}}\n") ==
        "test.yaml:3:36: error: quaternion in rotate of node \"q\" is zero");
  CHECK(first_error("camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [1, .nan, 0, 0]}}\n") ==
        "test.yaml:3:40: error: \"quaternion\"[1] in rotate of node \"q\" must be a "
        "finite number, got \".nan\"");
  CHECK(
      first_error("camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [1, 1e999, 0, 0]}}\n") ==
      "test.yaml:3:40: error: \"quaternion\"[1] in rotate of node \"q\" must be a "
      "finite number, got \"1e999\"");
}

TEST_CASE("Matrices must be proper rotations within 1e-4", "[errors][rotation]") {
  CHECK(first_error("camera: {}\nnodes:\n  - name: m\n    rotate: {matrix: [[2, 0, 0], [0, 1, 0], "
                    "[0, 0, 1]]}\n") ==
        "test.yaml:4:22: error: matrix in rotate of node \"m\" is not a rotation: its columns are "
        "not "
        "orthonormal (within 1e-4)");
  CHECK(
      first_error("camera: {}\nnodes:\n  - name: m\n    rotate: {matrix: [[-1, 0, 0], [0, 1, 0], "
                  "[0, 0, 1]]}\n") ==
      "test.yaml:4:22: error: matrix in rotate of node \"m\" is not a rotation: its determinant is "
      "-1 (a reflection) (within 1e-4)");
  CHECK(errors_of(
            "camera: {}\nnodes:\n  - rotate: {matrix: [[1, 0.00005, 0], [0, 1, 0], [0, 0, 1]]}\n")
            .empty());
}

TEST_CASE("Rotation forms must be one per mapping and complete", "[errors][rotation]") {
  CHECK(first_error("camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, 1, 0]}}\n") ==
        "test.yaml:3:23: error: rotate of node \"a\" gives an axis but no \"angle\" (degrees)");
  CHECK(first_error("camera: {}\nnodes:\n  - {name: a, rotate: {euler: [0, 1, 0], quaternion: [1, "
                    "0, 0, 0]}}\n") ==
        "test.yaml:3:23: error: rotate of node \"a\" gives both euler and quaternion; to compose "
        "rotations write a list [first, second]");
  CHECK(
      first_error("camera: {}\nnodes:\n  - {name: a, rotate: {euler: [0, 1, 0], order: XYX}}\n") ==
      "test.yaml:3:49: error: \"order\" in rotate of node \"a\" must be one of XYZ, XZY, YXZ, YZX, "
      "ZXY, ZYX, got \"XYX\" (did you mean \"XYZ\"?)");
}

TEST_CASE("Unknown shapes and materials name the node", "[errors][names]") {
  CHECK(
      first_error("camera: {}\nnodes:\n  - {name: ball, shape: sphre}\n") ==
      "test.yaml:3:25: error: unknown shape \"sphre\" in node \"ball\" (did you mean \"sphere\"?)");
  CHECK(first_error("camera: {}\nnodes:\n  - {name: ball, shape: sphere, material: gold}\n") ==
        "test.yaml:3:43: error: unknown material \"gold\" in node \"ball\"");
}

TEST_CASE("A repeated node name is reported at its second occurrence, with a note",
          "[errors][names]") {
  const auto errors =
      errors_of("camera: {}\nnodes:\n  - {name: arm}\n  - children:\n      - {name: arm}\n");
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "test.yaml:5:16: error: duplicate node name \"arm\"");
  CHECK(errors[1] == "test.yaml:3:12: note: node \"arm\" is first defined here");
}

TEST_CASE("Missing mesh files, format other than 1, missing camera or nodes", "[errors]") {
  CHECK(
      first_error(
          "camera: {}\nshapes:\n  bunny: {type: mesh, file: nowhere/bunny.obj}\nnodes: []\n")
          .rfind(
              "test.yaml:3:29: error: mesh file \"nowhere/bunny.obj\" of shape \"bunny\" not found",
              0) == 0);
  CHECK(first_error("format: 2\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:9: error: unsupported \"format\" 2 (this quatray reads format 1)");
  CHECK(first_error("nodes: []\n") ==
        "test.yaml:1:1: error: the scene has no \"camera\" (it is required)");
  CHECK(first_error("camera: {}\n") ==
        "test.yaml:1:1: error: the scene has no \"nodes\" (it is required)");
  CHECK(first_error("") == "test.yaml:1:1: error: the scene file is empty");
}

TEST_CASE("Errors come in file order, all of them", "[errors]") {
  const auto errors =
      errors_of("camera: {fov: 0}\nnodes:\n  - {name: a, shape: nope}\n  - {name: b, scale: 0}\n");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0].rfind("test.yaml:1:15: error: \"fov\" in camera", 0) == 0);
  CHECK(errors[1].rfind("test.yaml:3:22: error: unknown shape \"nope\"", 0) == 0);
  CHECK(errors[2].rfind("test.yaml:4:22: error: \"scale\" in node \"b\" must not be zero", 0) == 0);
}

TEST_CASE("YAML syntax errors carry libyaml's position and words", "[errors][syntax]") {
  const auto errors = errors_of("camera: {position: [0, 0, 1}\nnodes: []\n");
  REQUIRE(errors.size() == 1);  // and no follow-on complaints about what could not be read
  CHECK(errors[0] ==
        "test.yaml:1:28: error: YAML syntax: while parsing a flow sequence: did not "
        "find expected ',' or ']'");
  CHECK(first_error("camera: {}\nnodes: []\n---\ncamera: {}\n")
            .rfind("test.yaml:3:1: error: a scene file holds one YAML document", 0) == 0);
}

TEST_CASE("Shape size keys are checked against the shape's type", "[errors][shapes]") {
  CHECK(first_error("camera: {}\nshapes:\n  s: {type: sphere, major: 2}\nnodes: []\n") ==
        "test.yaml:3:21: error: key \"major\" does not apply to shape \"s\" (a sphere takes "
        "radius, segments)");
  CHECK(first_error("camera: {}\nshapes:\n  s: {radius: 2}\nnodes: []\n") ==
        "test.yaml:3:3: error: shape \"s\" needs a \"type\"");
  CHECK(first_error("camera: {}\nshapes:\n  s: {type: sphere, radius: -1}\nnodes: []\n") ==
        "test.yaml:3:29: error: \"radius\" in shape \"s\" must be greater than 0, got -1");
}

TEST_CASE("Nesting is bounded: a clear error, never a stack overflow", "[errors][limits]") {
  const std::string deep_list = "camera: {}\nnodes:\n  - rotate: " + std::string(100000, '[') +
                                std::string(100000, ']') + "\n";
  CHECK(first_error(deep_list) == "test.yaml:3:266: error: values nested deeper than 256 levels");
  std::string deep_nodes = "camera: {}\nnodes:\n";
  for (int i = 1; i <= 80; ++i) deep_nodes += std::string(2 * i, ' ') + "- children:\n";
  const std::string e = first_error(deep_nodes);
  CHECK(e.rfind("test.yaml:67:", 0) == 0);
  CHECK(e.find("nodes nested deeper than 64 levels") != std::string::npos);
  // Within the bound, a deep rotation list still composes.
  const std::string ok = "camera: {}\nnodes:\n  - rotate: " + std::string(200, '[') +
                         "{axis: [0, 0, 1], angle: 5}" + std::string(200, ']') + "\n";
  CHECK(errors_of(ok).empty());
}
