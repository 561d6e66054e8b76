#pragma once
// Scene errors in compiler style, FILE:LINE:COL: error: message, collected so that a
// user sees every problem at once, and printed in file order.

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray {

/// A message, or the part of one that says what it is about ("WHAT must be ..."),
/// which may name the node being read. A node's keys come in any order, so a message
/// about it can be written before its name is read: the phrase keeps the place of the
/// name, and Diagnostics::name_node fills it in once the node has been read.
class Phrase {
 public:
  Phrase(std::string text) : text_(std::move(text)) {}
  Phrase(const char* text) : text_(text) {}
  /// The name of the node being read, filled in later.
  static Phrase node_name() {
    Phrase p("");
    p.name_at_ = 0;
    return p;
  }
  friend Phrase operator+(const std::string& before, Phrase p) {
    p.text_.insert(0, before);
    if (p.name_at_ != std::string::npos) p.name_at_ += before.size();
    return p;
  }
  friend Phrase operator+(Phrase p, const std::string& after) {
    p.text_ += after;
    return p;
  }
  /// The phrase for element i of what this one names: "[i]" follows the subject (the
  /// quoted key or the word before the first " in " or " of "), so that the index
  /// belongs to the key as in a path like nodes[0].translate[0]:
  /// `"translate" in node "a"` gives `"translate"[0] in node "a"`.
  Phrase element(std::size_t i) const;

 private:
  friend class Diagnostics;
  std::string text_;
  std::size_t name_at_ = std::string::npos;  ///< where the node's name goes (npos: none)
};

struct Diagnostic {
  SourceLoc loc;  ///< in the scene file (where an error in another file is sorted)
  std::string message;
  SourceLoc note_loc;  ///< where a "note:" line points (line 0: none)
  std::string note;
  std::string other_file;  ///< the error is in this file (a CSV the scene names), at other_loc
  SourceLoc other_loc;
  std::size_t name_at = std::string::npos;  ///< where a node's name is still to be filled in
};

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void error(SourceLoc loc, Phrase message);
  void error_with_note(SourceLoc loc, std::string message, SourceLoc note_loc, std::string note);
  /// An error in another file the scene reads (e.g. an instances CSV), sorted as if
  /// at `scene_loc`.
  void error_in(SourceLoc scene_loc, std::string file, SourceLoc loc, std::string message);
  /// An error in a file without line numbers here (a glTF file): "FILE: error: ...",
  /// then a note at `scene_loc` saying where the scene reads it.
  void error_in_file(SourceLoc scene_loc, std::string file, std::string message, std::string note);

  /// The file stops being read at the error just added (a YAML syntax error): what
  /// would be reported after it is about what the stop cut short (a list shorter than
  /// written, a key never reached), so nothing more is kept.
  void stop() { stopped_ = true; }
  /// Forgets the messages at or after `from`: what was read of a flow collection that a
  /// syntax error left unclosed (`scale: [1.6` swallowing the next line into "1.6
  /// material") is about the text the error cut short.
  void drop_from(SourceLoc from);

  /// Fills in `label` where the messages added since index `from` name the node just
  /// read (Phrase::node_name).
  void name_node(std::size_t from, const std::string& label);

  /// Adds every message of `other` (about the same file).
  void take(Diagnostics&& other);

  bool empty() const { return errors_.empty(); }
  std::size_t size() const { return errors_.size(); }
  const std::string& file() const { return file_; }

  /// Errors sorted by position (stable), each as "FILE:LINE:COL: error: ..." plus notes.
  std::vector<std::string> formatted() const;

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
  bool stopped_ = false;
};

/// A problem with what the command line asks for (quatray: error: MESSAGE, exit 2):
/// a bad option value, or a --set the scene's parameters do not take.
struct UsageError {
  std::string message;
};

/// Thrown by the loader when a scene cannot be loaded; carries every message.
struct SceneError {
  std::vector<std::string> messages;
};

/// One error found after loading (posing, rendering): "FILE:LINE:COL: error: message"
/// at `loc` in the scene file ("FILE: error: ..." for a quick look at a model).
SceneError scene_error_at(const Scene& scene, SourceLoc loc, const std::string& message);

/// The candidate closest to word by edit distance, or "" when none is close enough
/// to be a likely typo.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean "guess"?)" with closest_match's guess, or "" when it has none.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

/// Quote a name for a message: "name".
std::string in_quotes(const std::string& s);

}  // namespace quatray
