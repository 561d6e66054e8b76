// The YAML event stream: what the loader reads, and when it learns of each error.
#include <algorithm>
#include <string>
#include <vector>

#include "loader_support.hpp"
#include "load/yaml_events.hpp"

using namespace quatray;

namespace {

/// What a reader of the stream can observe, one line per event: the event, how many
/// errors had been reported when it was first seen, and whether the parse had failed;
/// then the messages. Checks that peek and next agree and that End stays.
std::vector<std::string> trace(const std::string& text) {
  Diagnostics diag("t.yaml");
  YamlEvents events(text, diag);
  std::vector<std::string> lines;
  for (;;) {
    const std::string peeked = events.peek().value;
    const std::size_t errors = diag.size();
    const YamlEvent e = events.next();
    CHECK(e.value == peeked);
    lines.push_back(std::to_string(static_cast<int>(e.kind)) + " " + e.value + " " +
                    (e.quoted ? "q" : "p") + " " + std::to_string(e.loc.line) + ":" +
                    std::to_string(e.loc.column) + " errors " + std::to_string(errors) +
                    (events.failed() ? " failed" : ""));
    if (e.kind == YamlEventKind::End) break;
  }
  CHECK(events.next().kind == YamlEventKind::End);
  for (const std::string& message : diag.formatted()) lines.push_back(message);
  return lines;
}

std::string many_items(int count, const std::string& last_line) {
  std::string text = "base: &b {shape: ring, scale: 2}\nnodes:\n";
  for (int k = 0; k < count; ++k)
    text += "  - {name: \"t" + std::to_string(k) + "\", translate: [" + std::to_string(k) +
            ", 1.5, -2], rotate: {quaternion: [1, 0, 0, 0]}}\n";
  return text + "  - *b\n" + last_line;
}

}  // namespace

TEST_CASE("An error is reported when the reader reaches the event after it, not before", "[yaml]") {
  const auto alias = trace("a: *nothing\nb: 2\n");
  CHECK(alias[1] == "4 a p 1:1 errors 0");
  CHECK(alias[2] == "4  p 1:4 errors 1");
  const auto late = trace(many_items(20000, "tail: {x: *missing}\n"));
  const auto at = std::find(late.begin(), late.end(), "4  p 20004:11 errors 1");
  REQUIRE(at != late.end());
  CHECK(*(at - 1) == "4 x p 20004:8 errors 0");
  const auto syntax = trace("a: [1, 2\nb: 3\n");
  CHECK(syntax.back().find("t.yaml:2:2: error: YAML syntax") == 0);
  CHECK(syntax[syntax.size() - 2].find("failed") != std::string::npos);
}

TEST_CASE("The end of the stream is located where the text stopped", "[yaml]") {
  CHECK(trace("a: 1\n").back() == "5  p 2:1 errors 0");
  const auto second = trace("a: 1\n---\nb: 2\n");
  CHECK(second[second.size() - 2] == "5  p 2:1 errors 1");
  CHECK(second.back() ==
        "t.yaml:2:1: error: a scene file holds one YAML document; this is a second one");
  const auto deep = trace(std::string(300, '[') + std::string(300, ']'));
  CHECK(deep[deep.size() - 2] == "5  p 1:257 errors 1 failed");
  CHECK(deep.back() == "t.yaml:1:257: error: values nested deeper than 256 levels");
}

TEST_CASE("A large scene reports errors by line", "[yaml][errors]") {
  std::string text = "camera: {}\nnodes:\n";
  for (int k = 0; k < 12000; ++k) {
    text += "  - {name: n" + std::to_string(k) +
            ", translate: [1.25000, 2.50000, 3.75000], rotate: {quaternion: [0.500000, 0.500000, "
            "0.500000, 0.500000]}" +
            (k == 9000 ? ", sclae: 2" : "") + "}\n";
  }
  text += "lights: [{type: point, position: [0, 1}]\n";
  // The list the syntax error cuts short is not reported as short: that is not a
  // problem of its own.
  const auto errors = test::errors_of(text);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] ==
        "test.yaml:9003:123: error: unknown key \"sclae\" in node \"n9000\" (did you mean "
        "\"scale\"?)");
  CHECK(errors[1] ==
        "test.yaml:12003:39: error: YAML syntax: while parsing a flow sequence: did not find "
        "expected ',' or ']'");
}
