#pragma once
// A pull stream over libyaml's event parser: the loader builds the scene straight
// from these events, without a document tree, so memory stays flat for large scenes.
// Anchors and aliases are supported by recording an anchored value's events and
// replaying them where an alias names it.

#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include <yaml.h>

#include "scene/diagnostics.hpp"

namespace quatray {

enum class YamlEventKind { MappingStart, MappingEnd, SequenceStart, SequenceEnd, Scalar, End };

struct YamlEvent {
  YamlEventKind kind = YamlEventKind::End;
  std::string value;    ///< scalars only
  bool quoted = false;  ///< a quoted scalar is always a string, never a number
  SourceLoc loc;        ///< 1-based
};

class YamlEvents {
 public:
  /// Reads YAML (or JSON) text; syntax errors go to diag, after which only End follows.
  YamlEvents(std::string text, Diagnostics& diag);
  ~YamlEvents();
  YamlEvents(const YamlEvents&) = delete;
  YamlEvents& operator=(const YamlEvents&) = delete;

  const YamlEvent& peek();
  YamlEvent next();
  /// True once a syntax error was reported (the rest of the file was not read).
  bool failed() const { return failed_; }

 private:
  void fill();
  bool parse_one(yaml_event_t& raw);
  void produce(YamlEvent event);
  void start_recording(const std::string& anchor);

  struct Recording {
    std::string anchor;
    std::vector<YamlEvent> events;
    int depth = 0;
  };

  std::string text_;
  Diagnostics& diag_;
  yaml_parser_t parser_{};
  bool finished_ = false;
  bool failed_ = false;
  int depth_ = 0;
  static constexpr int kMaxNesting = 256;
  bool document_seen_ = false;
  std::deque<YamlEvent> ready_;
  std::vector<Recording> recordings_;
  std::map<std::string, std::vector<YamlEvent>> anchors_;
};

}  // namespace quatray
