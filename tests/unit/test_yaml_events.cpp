// The YAML event stream: parsing a large text on a second thread must give the loader
// exactly what parsing in its own thread gives, errors included, at the same moments.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "loader_support.hpp"
#include "scene/yaml_events.hpp"
#include "yaml_trace.hpp"

using namespace quatray;

namespace {

// The trace of a text (yaml_trace.hpp), checked to keep the stream's own rules.
test::YamlTrace traced(const std::string& text, std::size_t threaded_from,
                       std::size_t items_per_chunk = YamlThreads::kItemsPerChunk) {
  test::YamlTrace trace = test::yaml_trace(text, {threaded_from, items_per_chunk, 2});
  CHECK(trace.faults == 0);
  return trace;
}

std::string many_items(int count, const std::string& last_line) {
  std::string text = "base: &b {shape: ring, scale: 2}\nnodes:\n";
  for (int k = 0; k < count; ++k)
    text += "  - {name: \"t" + std::to_string(k) + "\", translate: [" + std::to_string(k) +
            ", 1.5, -2], rotate: {quaternion: [1, 0, 0, 0]}}\n";
  return text + "  - *b\n" + last_line;
}

// Pieces of scenes that a cut at item lines could misread if it were not careful:
// quoted and block scalars and flow collections over several lines (with "- " lines
// inside), comments, blank lines, anchors and aliases across chunks, tags, CRLF, tabs,
// characters libyaml's reader refuses (it checks them a buffer ahead of the parse),
// and errors of every kind.
const char* const kItems[] = {
    "  - {name: a, v: [1, 2]}\n",
    "  - name: b\n    v: 3\n",
    "  - &a1 {x: 1}\n",
    "  - *a1\n",
    "  - {y: *a2}\n",
    "  - &a2 [1, 2]\n",
    "  - \"multi\n  - line quoted\"\n",
    "  - 'single\n\n  - quoted'\n",
    "  - |\n    literal\n  - not an item?\n",
    "  - |\n    literal\n    - text\n",
    "  - >\n    folded\n\n    - text\n",
    "  - x: |+\n      keep\n\n",
    "  - [1,\n  - 2]\n",
    "  - [1,\n    2]\n",
    "  - {a: 1\n",
    "  # a comment at the items' depth\n",
    "    # a deeper comment\n",
    "\n",
    "   \n",
    "  - !!str tagged\n",
    "  - !e!x local tag\n",
    "  - - nested\n    - seq\n",
    "  - a\r\n",
    "  - b\r\n    c: d\r\n",
    "  - \t tab\n",
    "  - key: value\n   bad: indent\n",
    "  - ? complex\n    : value\n",
    "  - \"escaped \\\" quote\"\n",
    "  - plain\n    continued\n",
    "  - 'it''s'\n",
    "  - x\n---\n",
    "  -\n",
    "  - a: *undefined\n",
    "  - \"open\n",
    "  - \xE2\x86\x92 arrow\n",
    "  - [[[[1]]]]\n",
    "- at column 0\n",
    "  - {a: [1, {b: 2}], c: \"d\"}\n",
    "  - control \x01 character\n",
    "  - cut \xC3 short\n",
    "    deeper \x7F delete\n",
};
const char* const kHeads[] = {
    "nodes:\n",  "camera: {}\nnodes:\n",
    "a: |\n",    "a: \"\n",
    "a: [\n",    "%TAG !e! tag:example.com,2000:\n---\nnodes:\n",
    "x: &top\n", "nodes: !!seq\n",
    "- top\n",   "list:\n  - first\n",
    "",
};
const char* const kTails[] = {
    "",
    "tail: 1\n",
    "tail: *a1\n",
    "  bad: 1\n",
    "x: [\n",
    "tail: 1",
    "...\n",
    "t: *top\n",
    "# end\n",
    "  - last",
    "\xEF\xBB\xBFt: 1\n",
    "\tt: 1\n",
    "  -\n  - after\n",
    "t: \x02\n",
    "no colon\n  - g\n",
    "k\n",
};

std::string random_text(std::mt19937& random) {
  std::string text = kHeads[random() % std::size(kHeads)];
  const int items = static_cast<int>(random() % 14);
  for (int k = 0; k < items; ++k) {
    // Mostly plain items, as in real scenes, so that many texts get cut.
    text += random() % 3 ? kItems[random() % 2] : kItems[random() % std::size(kItems)];
  }
  return text + kTails[random() % std::size(kTails)];
}

}  // namespace

TEST_CASE("Cutting the longest sequence into chunks gives the same events and errors", "[yaml]") {
  std::mt19937 random(20261214);
  int chunked = 0, fell_back = 0;
  for (int n = 0; n < 1500; ++n) {
    const std::string text = random_text(random);
    const auto whole = traced(text, SIZE_MAX, 0);
    for (std::size_t per_chunk : {1, 2, 3}) {
      const auto cut = traced(text, 0, per_chunk);
      chunked += cut.chunked, fell_back += cut.fell_back;
      INFO("text " << n << " in chunks of " << per_chunk << ":\n" << text);
      REQUIRE(test::first_difference(whole, cut) == "");
    }
  }
  // The comparison means something only if many texts were cut, and some fell back.
  CHECK(chunked > 900);
  CHECK(fell_back > 350);
}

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
    CHECK(test::first_difference(traced(text, SIZE_MAX), traced(text, 0)) == "");
  }
  // An error is reported when the reader reaches the event after it, not before.
  const auto alias = traced("a: *nothing\nb: 2\n", 0).lines;
  CHECK(alias[1] == "4 a p 1:1 errors 0");
  CHECK(alias[2] == "4  p 1:4 errors 1");
  const auto late = traced(many_items(20000, "tail: {x: *missing}\n"), 0).lines;
  const auto at = std::find(late.begin(), late.end(), "4  p 20004:11 errors 1");
  REQUIRE(at != late.end());
  CHECK(*(at - 1) == "4 x p 20004:8 errors 0");
  const auto syntax = traced("a: [1, 2\nb: 3\n", 0).lines;
  CHECK(syntax.back().find("t.yaml:2:2: error: YAML syntax") == 0);
  CHECK(syntax[syntax.size() - 2].find("failed") != std::string::npos);
}

TEST_CASE("A reader that stops early does not wait for the parsing thread", "[yaml]") {
  Diagnostics diag("t.yaml");
  {
    YamlEvents events(many_items(50000, ""), diag, {0, YamlThreads::kItemsPerChunk, 2});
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
  REQUIRE(text.size() >= YamlThreads::kFromBytes);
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
