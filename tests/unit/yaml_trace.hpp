#pragma once
// What a reader of a YAML event stream can observe, one line per event: the event,
// how many errors had been reported when it was first seen, and whether the parse had
// failed; then the messages. Two ways of parsing agree when their traces do
// (tests/unit/test_yaml_events.cpp, fuzz/fuzz_yaml.cpp).
#include <string>
#include <vector>

#include "scene/yaml_events.hpp"

namespace quatray::test {

struct YamlTrace {
  std::vector<std::string> lines;
  /// Lines where the stream broke its own rules (peek and next disagreed, End did not
  /// stay): both ways of parsing could share such a fault, so it is counted apart.
  int faults = 0;
  bool chunked = false, fell_back = false;
};

inline YamlTrace yaml_trace(const std::string& text, YamlThreads threads) {
  Diagnostics diag("t.yaml");
  YamlEvents events(text, diag, threads);
  YamlTrace trace;
  for (;;) {
    const std::string peeked = events.peek().value;
    const std::size_t errors = diag.size();
    const YamlEvent e = events.next();
    trace.faults += e.value != peeked;
    trace.lines.push_back(std::to_string(static_cast<int>(e.kind)) + " " + e.value + " " +
                          (e.quoted ? "q" : "p") + " " + std::to_string(e.loc.line) + ":" +
                          std::to_string(e.loc.column) + " errors " + std::to_string(errors) +
                          (events.failed() ? " failed" : ""));
    if (e.kind == YamlEventKind::End) break;
  }
  trace.faults += events.next().kind != YamlEventKind::End;
  for (const std::string& message : diag.formatted()) trace.lines.push_back(message);
  trace.chunked = events.chunked(), trace.fell_back = events.chunks_fell_back();
  return trace;
}

/// Where two traces first differ, for a message ("" if they do not).
inline std::string first_difference(const YamlTrace& a, const YamlTrace& b) {
  std::size_t same = 0;
  while (same < a.lines.size() && same < b.lines.size() && a.lines[same] == b.lines[same]) ++same;
  if (same == a.lines.size() && same == b.lines.size()) return "";
  return "event " + std::to_string(same) + ": " +
         (same < a.lines.size() ? a.lines[same] : "(none)") + " | " +
         (same < b.lines.size() ? b.lines[same] : "(none)");
}

}  // namespace quatray::test
