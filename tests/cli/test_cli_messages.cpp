// The whole of what a bad scene prints: one error for each real problem, at its place,
// worded as the rest of the loader words it, and nothing derived from it after.
#include "cli_support.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;

namespace {

struct Case {
  const char* what;
  const char* yaml;
  const char* stderr_after_file;  ///< the whole stderr, each line after "FILE:"
};

void check_stderr(const Case& c) {
  INFO(c.what);
  quatray::test::TempDir dir;
  const std::string scene = dir.write("bad.yaml", c.yaml);
  const Run r = quatray_cli("render " + scene + " -o " + dir.file("bad.png"), dir);
  CHECK(r.status == 2);
  std::string expected, text = c.stderr_after_file;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t end = text.find('\n', from);
    expected += scene + ":" + text.substr(from, end - from) + "\n";
    from = end == std::string::npos ? text.size() : end + 1;
  }
  CHECK(r.err == expected);
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.png")));
}

}  // namespace

TEST_CASE("A syntax error is the only error: nothing about what it cut short", "[cli][errors]") {
  const Case cases[] = {
      {"a tab before a list item", "camera: {}\nnodes:\n\t- name: a\n",
       "3:1: error: YAML syntax: while scanning for the next token: found character that cannot "
       "start any token"},
      {"a tab inside a rotation",
       "camera: {}\nnodes:\n  - name: a\n    rotate:\n      axis: [0, 0, 1]\n\t  angle: 3\n",
       "6:1: error: YAML syntax: while scanning for the next token: found character that cannot "
       "start any token"},
      {"a list never closed",
       "camera: {}\nnodes:\n  - name: a\n    rotate: {quaternion: [1, 0, 0\n",
       "5:1: error: YAML syntax: while parsing a flow sequence: did not find expected ',' or ']'"},
      {"a string never closed", "camera: {}\nnodes: []\nlabels:\n  - text: \"a\n",
       "5:1: error: YAML syntax: while scanning a quoted scalar: found unexpected end of stream"},
      // libyaml reads "1.6 material" into the list before it fails at the next line's
      // colon: that value is the error's doing, not a scale to complain about.
      {"a list never closed, the next line swallowed",
       "camera: {}\nnodes:\n  - name: a\n    scale: [1.6\n    shape: box\n",
       "5:10: error: YAML syntax: while parsing a flow sequence: did not find expected ',' or ']'"},
  };
  for (const Case& c : cases) check_stderr(c);
}

TEST_CASE("An error before an unclosed list is still reported with it", "[cli][errors]") {
  check_stderr(
      {"a misspelt key, then a list never closed",
       "camera: {}\nnodes:\n  - {name: a, scal: 2}\n  - name: b\n    translate: [1, 2\n"
       "    shape: box\n",
       "3:15: error: unknown key \"scal\" in node \"a\" (did you mean \"scale\"?)\n"
       "6:10: error: YAML syntax: while parsing a flow sequence: did not find expected ',' "
       "or ']'"});
}

TEST_CASE("A key given but bad is one error, not also missing", "[cli][errors]") {
  const Case cases[] = {
      {"speed not a number",
       "camera: {}\nnodes:\n  - {name: a, animate: {spin: {axis: [0, 0, 1], speed: fast}}}\n",
       "3:56: error: \"speed\" in spin in animate of node \"a\" must be a number, got \"fast\""},
      {"speed not finite",
       "camera: {}\nnodes:\n  - {name: a, animate: {spin: {axis: [0, 0, 1], speed: \"=1/0\"}}}\n",
       "3:56: error: \"=1/0\" of \"speed\" in spin in animate of node \"a\" is not finite"},
      {"speed missing", "camera: {}\nnodes:\n  - {name: a, animate: {spin: {axis: [0, 0, 1]}}}\n",
       "3:31: error: spin in animate of node \"a\" needs a \"speed\" (degrees per second)"},
      {"shape type unknown", "camera: {}\nshapes: {b: {type: blob}}\nnodes: []\n",
       "2:20: error: \"type\" in shape \"b\" must be one of sphere, box, cylinder, cone, torus, "
       "plane, arrow, axes, mesh, got \"blob\" (did you mean \"box\"?)"},
      {"mesh file not a string", "camera: {}\nshapes: {m: {type: mesh, file: [1]}}\nnodes: []\n",
       "2:32: error: \"file\" in shape \"m\" must be a string, got a list"},
      {"label text not a string", "camera: {}\nnodes: []\nlabels: [{text: [1, 2], at: [0, 0]}]\n",
       "3:17: error: \"text\" in labels[0] must be a string, got a list"},
      {"label anchor not a string", "camera: {}\nnodes: []\nlabels: [{text: x, anchor: [1]}]\n",
       "3:28: error: \"anchor\" in labels[0] must be a string, got a list"},
      {"quaternion component not a number",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: {w: 1, x: q, y: 0, z: 0}}}\n",
       "3:46: error: \"x\" in \"quaternion\" in rotate of node \"q\" must be a number, got \"q\""},
      {"quaternion component misspelt",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: {w: 1, xx: 0, y: 0, z: 0}}}\n",
       "3:43: error: unknown key \"xx\" in \"quaternion\" in rotate of node \"q\" (did you mean "
       "\"x\"?)"},
      {"quaternion component missing",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: {w: 1, y: 0, z: 0}}}\n",
       "3:36: error: \"quaternion\" in rotate of node \"q\" needs all of w, x, y and z (x is "
       "missing)"},
  };
  for (const Case& c : cases) check_stderr(c);
}

TEST_CASE("An element's index follows its key, as in nodes[0].translate[1]", "[cli][errors]") {
  const Case cases[] = {
      {"translate", "camera: {}\nnodes:\n  - {name: a, translate: [0, x, 0]}\n",
       "3:30: error: \"translate\"[1] in node \"a\" must be a number, got \"x\""},
      {"an unnamed node", "camera: {}\nnodes:\n  - {translate: [0, 0, x]}\n",
       "3:24: error: \"translate\"[2] in node \"nodes[0]\" must be a number, got \"x\""},
      {"a rotation in a list and its euler angles",
       "camera: {}\nnodes:\n  - {name: a, rotate: [{euler: [0, 0, 1]}, {euler: [1, q, 3]}]}\n",
       "3:56: error: \"euler\"[1] in rotate[1] of node \"a\" must be a number, got \"q\""},
      {"a quaternion list",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [1, 0, q, 0]}}\n",
       "3:43: error: \"quaternion\"[2] in rotate of node \"q\" must be a number, got \"q\""},
      {"a quaternion list too short",
       "camera: {}\nnodes:\n  - {name: q, rotate: {quaternion: [1, 0, 0]}}\n",
       "3:36: error: \"quaternion\" in rotate of node \"q\" must be a list of 4 numbers [w, x, y, "
       "z], got 3"},
      {"a matrix row and its element",
       "camera: {}\nnodes:\n  - {name: m, rotate: {matrix: [[1, 0, 0], [0, 1, x], [0, 0]]}}\n",
       "3:51: error: \"matrix\"[1][2] in rotate of node \"m\" must be a number, got \"x\"\n"
       "3:55: error: \"matrix\"[2] in rotate of node \"m\" must be a list of 3 numbers, got 2"},
      {"shape segments", "camera: {}\nshapes: {s: {type: torus, segments: [8, 2]}}\nnodes: []\n",
       "2:41: error: \"segments\"[1] in shape \"s\" must be a whole number from 3 to 4096, got "
       "\"2\""},
      {"a label position", "camera: {}\nnodes: []\nlabels: [{text: x, at: [0, q]}]\n",
       "3:28: error: \"at\"[1] in labels[0] must be a number, got \"q\""},
  };
  for (const Case& c : cases) check_stderr(c);
}

TEST_CASE("An expression not finite without t reads as one at a moment, less the moment",
          "[cli][errors]") {
  // As the contract's `"=1/(t-1)" of nodes[0].translate[0] is not finite at t = 1`.
  const Case cases[] = {
      {"translate", "camera: {}\nnodes:\n  - {name: a, translate: [\"=1/0\", 0, 0]}\n",
       "3:27: error: \"=1/0\" of nodes[0].translate[0] is not finite"},
      {"a parameter's value",
       "params: {k: 1}\ncamera: {}\nnodes:\n  - {}\n  - {scale: \"=1/(k-1)\"}\n",
       "5:13: error: \"=1/(k-1)\" of nodes[1].scale is not finite"},
      {"a rotation axis",
       "camera: {}\nnodes:\n  - {name: a, rotate: {axis: [0, \"=1/0\", 1], angle: 3}}\n",
       "3:34: error: \"=1/0\" of nodes[0].rotate.axis[1] is not finite"},
      {"the camera", "camera: {fov: \"=1/0\"}\nnodes: []\n",
       "1:15: error: \"=1/0\" of camera.fov is not finite"},
      {"where time may not drive it", "output: {width: \"=1/0\"}\ncamera: {}\nnodes: []\n",
       "1:17: error: \"=1/0\" of \"width\" in output is not finite"},
  };
  for (const Case& c : cases) check_stderr(c);
}
