// explain's two layouts: the labels' lines after the nodes, and --json, parsed back and
// held against the text layout number by number.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <sstream>

#include "cli_support.hpp"
#include "math/rotation.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;

namespace {

/// A hierarchy (a parent 90° about x, a child 90° about y), a node whose quaternion has
/// a negative zero, three copies of a box, and labels.
const std::string kScene =
    "output: {width: 32, height: 18}\n"
    "camera: {position: [0, 0, 10]}\n"
    "nodes:\n"
    "  - name: parent\n"
    "    rotate: {axis: [1, 0, 0], angle: 90}\n"
    "    translate: [1, 0, 0]\n"
    "    children:\n"
    "      - {name: child, shape: box, translate: [0, 2, 0], rotate: {axis: [0, 1, 0], angle: "
    "90}}\n"
    "  - {name: signed, rotate: {quaternion: [1, -0.0, 0, -0.0]}, translate: [-0.0, 0, 0]}\n"
    "  - {name: boxes, shape: box, scatter: {count: 3, seed: 7, within: [[-1, -1, -1], [1, 1, "
    "1]], spin: 30}}\n"
    "labels:\n"
    "  - {text: \"t = {t:.2f}\", at: [0, 0]}\n"
    "  - {text: \"a \\\"q\\\" \\\\ b\\nc\\td é\", at: [0, 0]}\n"
    "  - {text: \"{matrix(child):.1f}\", at: [0, 0]}\n";

/// The numbers after '=' on the indented lines of explain's text layout, in order.
std::vector<double> text_layout_numbers(const std::string& out) {
  std::vector<double> numbers;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  ", 0) != 0) continue;  // a node's name, or a label
    for (char& c : line)
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.')) c = ' ';
    std::istringstream in(line);
    for (double x; in >> x;) numbers.push_back(x);
  }
  return numbers;
}

/// The number tokens of a JSON text outside its strings, as written.
std::vector<std::string> json_number_tokens(const std::string& json) {
  std::vector<std::string> tokens;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\') ++i;
      if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t end = i;
      while (end < json.size() && std::strchr("0123456789+-.eE", json[end])) ++end;
      tokens.push_back(json.substr(i, end - i));
      i = end - 1;
    }
  }
  return tokens;
}

}  // namespace

TEST_CASE("explain prints each label's text at the moment, as a JSON string", "[explain]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("s.yaml", kScene);
  const Run r = quatray_cli("explain " + scene + " --time 1.5", dir);
  REQUIRE(r.status == 0);
  const std::string labels = r.out.substr(r.out.find("\nlabels[0]") + 1);
  CHECK(labels ==
        "labels[0] = \"t = 1.50\"\n"
        "labels[1] = \"a \\\"q\\\" \\\\ b\\nc\\td é\"\n"
        "labels[2] = \"[0.0, 0.0, 1.0]\\n[1.0, 0.0, 0.0]\\n[0.0, 1.0, 0.0]\"\n");
  // The nodes come first, laid out as always.
  CHECK(r.out.rfind("parent\n  local q = [0.707107, 0.707107, 0.000000, 0.000000]\n", 0) == 0);
  CHECK(r.out.find("\nsigned\n  local q = [1.000000, 0.000000, 0.000000, 0.000000]\n") !=
        std::string::npos);
}

TEST_CASE("explain --json: one object, the text layout's numbers in full", "[explain]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write("s.yaml", kScene);
  const Run text = quatray_cli("explain " + scene + " --time 1.5", dir);
  const Run json = quatray_cli("explain " + scene + " --time 1.5 --json", dir);
  REQUIRE(text.status == 0);
  REQUIRE(json.status == 0);
  REQUIRE(json.err.empty());
  // Python's json module reads it back: the keys in the spec's order, the nodes in the
  // text layout's, the label texts as the text layout quotes them.
  dir.write("out.json", json.out);
  dir.write("check.py",
            "import json, sys\n"
            "d = json.load(open(sys.argv[1]))\n"
            "assert list(d) == ['time', 'nodes', 'labels'], list(d)\n"
            "for n in d['nodes']:\n"
            "    assert list(n) == ['name', 'local', 'world'], list(n)\n"
            "    assert list(n['local']) == ['q', 'axis', 'angle', 'matrix']\n"
            "    assert list(n['world']) == ['q', 'axis', 'angle', 'matrix', 'position']\n"
            "    assert all(len(row) == 3 for row in n['world']['matrix'])\n"
            "print(d['time'])\n"
            "print(' '.join(n['name'] for n in d['nodes']))\n"
            "for l in d['labels']:\n"
            "    print(l['index'], json.dumps(l['text'], ensure_ascii=False))\n");
  const int status = std::system(("python3 " + dir.file("check.py") + " " + dir.file("out.json") +
                                  " > " + dir.file("py.txt") + " 2>&1")
                                     .c_str());
  const std::string py = quatray::test::slurp(dir.file("py.txt"));
  INFO(py);
  REQUIRE(status == 0);
  CHECK(py ==
        "1.5\n"
        "parent child signed boxes boxes[0] boxes[1] boxes[2]\n"
        "0 \"t = 1.50\"\n"
        "1 \"a \\\"q\\\" \\\\ b\\nc\\td é\"\n"
        "2 \"[0.0, 0.0, 1.0]\\n[1.0, 0.0, 0.0]\\n[0.0, 1.0, 0.0]\"\n");

  // Number for number, the text layout's six decimals are the JSON's rounded.
  const std::string nodes = json.out.substr(0, json.out.find("\"labels\""));
  std::vector<std::string> tokens = json_number_tokens(nodes);
  REQUIRE_FALSE(tokens.empty());
  CHECK(tokens.front() == "1.5");  // "time"
  tokens.erase(tokens.begin());
  const std::vector<double> expected = text_layout_numbers(text.out);
  REQUIRE(tokens.size() == expected.size());
  REQUIRE(expected.size() == 7 * 37);  // per node: 4 + 3 + 1 + 9, twice, and the position
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    INFO("number " << i << ": " << tokens[i]);
    CHECK(std::strtod(tokens[i].c_str(), nullptr) == Approx(expected[i]).margin(1e-6));
    // At most 17 significant digits, and exactly what %.17g writes for the value read back.
    char again[32];
    std::snprintf(again, sizeof again, "%.17g", std::strtod(tokens[i].c_str(), nullptr));
    CHECK(tokens[i] == again);
    CHECK(tokens[i] != "-0");
  }
  // The full double: the parent's w is cos 45° to the last bit.
  const double w = quatray::quat_from_axis_angle({1, 0, 0}, quatray::kPi / 2).w;
  char full[32];
  std::snprintf(full, sizeof full, "%.17g", w);
  CHECK(std::string(full).size() == 19);  // 0. and 17 digits
  CHECK(json.out.find("{\"name\": \"parent\", \"local\": {\"q\": [" + std::string(full) + ", ") !=
        std::string::npos);
  CHECK_FALSE(std::regex_search(json.out, std::regex("-0[,\\]}]")));
}

TEST_CASE("explain --json of a scene without labels, and of a bad moment", "[explain]") {
  quatray::test::TempDir dir;
  const std::string plain = dir.write("plain.yaml",
                                      "camera: {}\nnodes:\n  - {name: only, rotate: {axis: [0, "
                                      "0, 1], angle: 90}}\n");
  const Run r = quatray_cli("explain " + plain + " --json", dir);
  CHECK(r.status == 0);
  // The layout, with every number written N.
  const std::string skeleton = std::regex_replace(r.out, std::regex("-?[0-9][0-9.eE+-]*"), "N");
  CHECK(skeleton ==
        "{\"time\": N, \"nodes\": [\n"
        "  {\"name\": \"only\", \"local\": {\"q\": [N, N, N, N], \"axis\": [N, N, N], "
        "\"angle\": N, \"matrix\": [[N, N, N], [N, N, N], [N, N, N]]}, \"world\": {\"q\": [N, "
        "N, N, N], \"axis\": [N, N, N], \"angle\": N, \"matrix\": [[N, N, N], [N, N, N], [N, "
        "N, N]], \"position\": [N, N, N]}}\n"
        "], \"labels\": []}\n");
  CHECK(r.out.find("\"axis\": [0, 0, 1], \"angle\": 90, ") != std::string::npos);
  // A label value that is not finite at the moment asked for: exit 2, nothing printed.
  const std::string bad =
      dir.write("bad.yaml", "camera: {}\nnodes: []\nlabels: [{text: \"{1/(t-1)}\", at: [0, 0]}]\n");
  for (const char* layout : {"", " --json"}) {
    const Run e = quatray_cli("explain " + bad + " --time 1" + layout, dir);
    CHECK(e.status == 2);
    CHECK(e.out.empty());
    CHECK(e.err ==
          bad + ":3:17: error: {1/(t-1)} in \"text\" of labels[0] is not finite at t = 1\n");
  }
}
