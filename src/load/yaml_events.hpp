#pragma once
// A pull stream over libyaml's event parser: the loader builds the scene straight
// from these events, without a document tree, so memory stays flat for large scenes.
// Anchors and aliases are supported by recording an anchored value's events and
// replaying them where an alias names it.
//
// One parse, on the calling thread: a file of 100 000 nodes written one by one loads in
// 0.44-0.69 s (bench/RESULTS.md, issue 19). Parsing it on several threads saved ~0.1 s
// on an idle machine for 640 more lines here; files that large are not written by hand,
// and `scatter` and `instances` are the ways to many copies.

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/diagnostics.hpp"
#include "scene/parameters.hpp"

namespace quatray {

enum class YamlEventKind { MappingStart, MappingEnd, SequenceStart, SequenceEnd, Scalar, End };

struct YamlEvent {
  YamlEventKind kind = YamlEventKind::End;
  std::string value;      ///< scalars only
  bool quoted = false;    ///< a quoted scalar is always a string, never a number
  SourceLoc loc;          ///< 1-based
  bool reported = false;  ///< already reported (an unknown "$NAME"): readers add no message
};

class YamlEvents {
 public:
  /// Reads YAML (or JSON) text; syntax errors go to diag, after which only End follows.
  /// An error is reported when the reader reaches the event after it.
  YamlEvents(std::string text, Diagnostics& diag);
  ~YamlEvents();
  YamlEvents(const YamlEvents&) = delete;
  YamlEvents& operator=(const YamlEvents&) = delete;

  const YamlEvent& peek();
  YamlEvent next();
  /// From now on a scalar "$NAME" stands for parameter NAME's value (a number, or a
  /// list of numbers), and names no parameter is an error.
  void set_parameters(const std::vector<Param>* params);
  /// True once a syntax error was reported (the rest of the file was not read).
  bool failed() const { return failed_; }

 private:
  struct Libyaml;  // libyaml's parser, kept out of this header
  struct Recording {
    std::string anchor;
    std::vector<YamlEvent> events;
    int depth = 0;
  };

  void fill();
  void parse_one();
  void container_start(YamlEventKind kind, const std::string& anchor, SourceLoc loc);
  void replay(const std::string& name, SourceLoc loc);
  void produce(YamlEvent event);
  void substitute(const std::string& reference, SourceLoc loc);
  void error(SourceLoc loc, std::string message, bool stops);

  std::string text_;
  Diagnostics& diag_;
  std::unique_ptr<Libyaml> libyaml_;
  bool finished_ = false;
  bool failed_ = false;
  SourceLoc end_loc_{1, 1};  ///< where the text ended, or the parse stopped
  int depth_ = 0;
  static constexpr int kMaxNesting = 256;
  /// The collections open now, innermost last: where each flow one (`[...]`, `{...}`)
  /// started, nullopt for a block one.
  std::vector<std::optional<SourceLoc>> open_;
  bool document_seen_ = false;
  // The alias budget, as go-yaml has one: repeated events (and their copies into open
  // recordings) may reach kAliasRatio times the events written so far, or kAliasFloor.
  static constexpr std::size_t kAliasFloor = 100000, kAliasRatio = 10;
  std::size_t written_ = 0, repeated_ = 0;
  std::deque<YamlEvent> ready_;  ///< parsed, not yet read; ends with End once finished
  std::vector<Recording> recordings_;
  std::map<std::string, std::vector<YamlEvent>> anchors_;
  const std::vector<Param>* params_ = nullptr;
  std::unordered_map<std::string, std::size_t> param_index_;  ///< of *params_, by name
};

/// True for a possible parameter name: a letter or _, then letters, digits or _ (a
/// scalar "$NAME" stands for its value).
bool is_parameter_name(const std::string& s);

}  // namespace quatray
