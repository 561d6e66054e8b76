// The YAML event stream: parsing a large text on a second thread must give the loader
// exactly what parsing in its own thread gives, errors included, at the same moments.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "loader_support.hpp"
#include "scene/yaml_events.hpp"

using namespace quatray;

namespace {

// Everything the loader can observe, event by event: the event, whether it failed,
// and how many errors had been reported when the event was first seen.
std::vector<std::string> observed(const std::string& text, std::size_t threaded_from) {
  Diagnostics diag("t.yaml");
  YamlEvents events(text, diag, threaded_from);
  std::vector<std::string> seen;
  int peeks_that_differ = 0;
  for (;;) {
    const std::string peeked = events.peek().value;
    const std::size_t errors = diag.size();
    const YamlEvent e = events.next();
    peeks_that_differ += e.value != peeked;
    seen.push_back(std::to_string(static_cast<int>(e.kind)) + " " + e.value + " " +
                   (e.quoted ? "q" : "p") + " " + std::to_string(e.loc.line) + ":" +
                   std::to_string(e.loc.column) + " errors " + std::to_string(errors) +
                   (events.failed() ? " failed" : ""));
    if (e.kind == YamlEventKind::End) break;
  }
  for (const std::string& message : diag.formatted()) seen.push_back(message);
  CHECK(peeks_that_differ == 0);
  CHECK(events.next().kind == YamlEventKind::End);  // End stays
  return seen;
}

std::string many_items(int count, const std::string& last_line) {
  std::string text = "base: &b {shape: ring, scale: 2}\nnodes:\n";
  for (int k = 0; k < count; ++k)
    text += "  - {name: \"t" + std::to_string(k) + "\", translate: [" + std::to_string(k) +
            ", 1.5, -2], rotate: {quaternion: [1, 0, 0, 0]}}\n";
  return text + "  - *b\n" + last_line;
}

}  // namespace

TEST_CASE("Parsing on a second thread gives the same events and errors, at the same moments",
          "[yaml]") {
  const std::vector<std::string> texts = {
      "",
      "a: 1\n",
      "a: &x [1, {b: 'two'}]\nc: *x\nd: *x\n",
      "a: *nothing\nb: 2\n",
      "a: [1, 2\nb: 3\n",
      "a: 1\n---\nb: 2\n",
      std::string(300, '[') + std::string(300, ']'),
      many_items(20000, "tail: {x: 1}\n"),
      many_items(20000, "tail: {x: *missing}\nmore: [1, 2]\n"),
      many_items(20000, "tail: {x: [1, 2}\n"),
      many_items(20000, "---\nsecond: document\n"),
  };
  for (const std::string& text : texts) {
    INFO("text of " << text.size() << " bytes, starting " << text.substr(0, 40));
    const auto here = observed(text, SIZE_MAX);
    const auto ahead = observed(text, 0);
    std::size_t same = 0;
    while (same < here.size() && same < ahead.size() && here[same] == ahead[same]) ++same;
    INFO("first difference at " << same << ": " << (same < here.size() ? here[same] : "") << " | "
                                << (same < ahead.size() ? ahead[same] : ""));
    CHECK((same == here.size() && same == ahead.size()));
  }
  // An error is reported when the reader reaches the event after it, not before.
  const auto alias = observed("a: *nothing\nb: 2\n", 0);
  CHECK(alias[1] == "4 a p 1:1 errors 0");
  CHECK(alias[2] == "4  p 1:4 errors 1");
  const auto late = observed(many_items(20000, "tail: {x: *missing}\n"), 0);
  const auto at = std::find(late.begin(), late.end(), "4  p 20004:11 errors 1");
  REQUIRE(at != late.end());
  CHECK(*(at - 1) == "4 x p 20004:8 errors 0");
  const auto syntax = observed("a: [1, 2\nb: 3\n", 0);
  CHECK(syntax.back().find("t.yaml:2:2: error: YAML syntax") == 0);
  CHECK(syntax[syntax.size() - 2].find("failed") != std::string::npos);
}

TEST_CASE("A reader that stops early does not wait for the parsing thread", "[yaml]") {
  Diagnostics diag("t.yaml");
  {
    YamlEvents events(many_items(50000, ""), diag, 0);
    for (int i = 0; i < 10; ++i) events.next();
  }  // the destructor stops the thread, which would otherwise block on a full queue
  CHECK(diag.empty());
}

TEST_CASE("A scene large enough to be parsed on a second thread reports errors by line",
          "[yaml][errors]") {
  std::string text = "camera: {}\nnodes:\n";
  for (int k = 0; k < 12000; ++k) {
    text += "  - {name: n" + std::to_string(k) +
            ", translate: [1.25000, 2.50000, 3.75000], rotate: {quaternion: [0.500000, 0.500000, "
            "0.500000, 0.500000]}" +
            (k == 9000 ? ", sclae: 2" : "") + "}\n";
  }
  text += "lights: [{type: point, position: [0, 1}]\n";
  REQUIRE(text.size() >= YamlEvents::kThreadedFrom);
  const auto errors = test::errors_of(text);
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] ==
        "test.yaml:9003:123: error: unknown key \"sclae\" in node \"n9000\" (did you mean "
        "\"scale\"?)");
  CHECK(errors[1] ==
        "test.yaml:12003:34: error: \"position\" in lights[0] must be a list of 3 numbers, got 2");
  CHECK(errors[2] ==
        "test.yaml:12003:39: error: YAML syntax: while parsing a flow sequence: did not find "
        "expected ',' or ']'");
}
