// Label values through the command line: explain fills them in after --set, at the
// moment asked for, with the numbers it prints for the nodes; animate refuses a frame
// whose value is not finite before it writes any.
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "cli_support.hpp"
#include "label_scenes.hpp"

using namespace quatray;
using namespace quatray::test::label_values;

namespace {

/// The value after "KEY = " on the line of `node`'s entry in explain's text layout that
/// starts with "  KEY = ", up to " angle" or the end of the line.
std::string explain_value(const std::string& out, const std::string& node, const std::string& key) {
  const std::size_t entry = out.find("\n" + node + "\n") + node.size() + 2;
  const std::size_t line = out.find("  " + key + " = ", entry) + key.size() + 5;
  const std::size_t end = std::min(out.find('\n', line), out.find(" angle", line));
  return out.substr(line, end - line);
}

}  // namespace

TEST_CASE("Label values use the scene's parameters, after --set", "[labels]") {
  test::TempDir dir;
  const std::string scene = dir.write(
      "p.yaml", "params: {phi: 45, axis: [0, 0, 1], turn: {value: 10, min: 0, max: 90}}\n" +
                    kScene + "labels:\n  - {text: \"{2*phi:.1f} {turn+t:.2f}\", at: [0, 0]}\n");
  const test::Run r = test::quatray_cli("explain " + scene + " --time 0.5", dir);
  CHECK(r.out.find("\nlabels[0] = \"90.0 10.50\"\n") != std::string::npos);
  const test::Run set = test::quatray_cli("explain " + scene + " --set phi=30 --set turn=20", dir);
  CHECK(set.out.find("\nlabels[0] = \"60.0 20.00\"\n") != std::string::npos);
  CHECK(test::first_error("params: {phi: 45}\n" + kScene +
                          "labels:\n  - {text: \"{2*ph}\", at: [0, 0]}\n") ==
        "test.yaml:" + std::to_string(kLabelsLine + 2) +
            ":12: error: unknown name ph in {2*ph} in \"text\" of labels[0] (did you mean "
            "\"phi\"?)");
}

TEST_CASE("A value that is not finite at the moment drawn is an error then", "[labels][errors]") {
  const Scene s = with_labels("  - {text: \"v = {1/(t-1)}\", at: [0, 0]}\n");
  CHECK(texts_at(s, 0).front() == "v = -1.000");
  try {
    texts_at(s, 1);
    FAIL("no error");
  } catch (const SceneError& e) {
    REQUIRE(e.messages.size() == 1);
    CHECK(e.messages[0] == "test.yaml:" + std::to_string(kLabelsLine + 1) +
                               ":12: error: {1/(t-1)} in \"text\" of labels[0] is not finite at "
                               "t = 1");
  }
  // animate fills every frame's values in before it writes the first.
  test::TempDir dir;
  const std::string scene = dir.write(
      "a.yaml", test::spinner_scene(1) + "labels: [{text: \"{1/(t-0.5)}\", at: [0, 0]}]\n");
  const test::Run r = test::quatray_cli("animate " + scene + " -o " + dir.file("f_####.png"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find(":6:17: error: {1/(t-0.5)} in \"text\" of labels[0] is not finite at t = "
                   "0.5\n") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("f_0000.png")));
  CHECK(test::quatray_cli("animate " + scene + " --no-labels -o " + dir.file("f_####.png"), dir)
            .status == 0);
  // Checking the markup before rendering fills values in at t = 0 and does not mind one
  // that is not finite there.
  CHECK_NOTHROW(check_labels(with_labels("  - {text: \"<b>{1/t}</b>\", at: [0, 0]}\n")));
}

TEST_CASE("Node queries show what explain prints, sign included", "[labels][explain]") {
  test::TempDir dir;
  const std::string scene = dir.write(
      "s.yaml", kScene +
                    "labels:\n"
                    "  - {text: \"{q(child):.6f}|{local_q(child):.6f}|{axis(child):.6f}|"
                    "{angle(child):.6f}|{pos(child):.6f}|{pos(boxes[2]):.6f}|{q(boxes[1]):.6f}|"
                    "{local_q(parent):.6f}\", at: [0, 0]}\n"
                    "  - {text: \"{matrix(child):.6f}\", at: [0, 0]}\n");
  const test::Run r = test::quatray_cli("explain " + scene, dir);
  REQUIRE(r.status == 0);
  const std::size_t line = r.out.find("labels[0] = \"") + 13;
  std::vector<std::string> values;
  std::istringstream parts(r.out.substr(line, r.out.find("\"\n", line) - line));
  for (std::string part; std::getline(parts, part, '|');) values.push_back(part);
  REQUIRE(values.size() == 8);
  CHECK(values[0] == explain_value(r.out, "child", "world q"));
  CHECK(values[0] == "[0.500000, 0.500000, 0.500000, 0.500000]");
  CHECK(values[1] == explain_value(r.out, "child", "local q"));
  CHECK(values[2] == explain_value(r.out, "child", "world axis"));
  CHECK(values[2] == "[0.577350, 0.577350, 0.577350]");
  CHECK(r.out.find("world axis = " + values[2] + " angle = " + values[3] + "\n") !=
        std::string::npos);
  CHECK(values[3] == "120.000000");
  CHECK(values[4] == explain_value(r.out, "child", "world position"));
  CHECK(values[4] == "[1.000000, 0.000000, 2.000000]");
  CHECK(values[5] == explain_value(r.out, "boxes[2]", "world position"));
  CHECK(values[6] == explain_value(r.out, "boxes[1]", "world q"));
  CHECK(values[7] == explain_value(r.out, "parent", "local q"));
  // matrix(): the rows explain prints, three lines of them.
  const std::size_t m = r.out.find("labels[1] = \"") + 13;
  const std::string rows = r.out.substr(m, r.out.find("\"\n", m) - m);
  CHECK(rows ==
        "[0.000000, 0.000000, 1.000000]\\n[1.000000, 0.000000, 0.000000]\\n"
        "[0.000000, 1.000000, 0.000000]");
  CHECK(numbers_in(explain_value(r.out, "child", "world matrix")) ==
        numbers_in(rows.substr(0, 30) + rows.substr(32, 30) + rows.substr(64)));
}
