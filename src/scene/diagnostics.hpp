#pragma once
// Scene errors in compiler style, FILE:LINE:COL: error: message, collected so that a
// user sees every problem at once, and printed in file order.

#include <iosfwd>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray {

struct Diagnostic {
  SourceLoc loc;  ///< in the scene file (where an error in another file is sorted)
  std::string message;
  SourceLoc note_loc;  ///< where a "note:" line points (line 0: none)
  std::string note;
  std::string other_file;  ///< the error is in this file (a CSV the scene names), at other_loc
  SourceLoc other_loc;
};

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void error(SourceLoc loc, std::string message);
  void error_with_note(SourceLoc loc, std::string message, SourceLoc note_loc, std::string note);
  /// An error in another file the scene reads (e.g. an instances CSV), sorted as if
  /// at `scene_loc`.
  void error_in(SourceLoc scene_loc, std::string file, SourceLoc loc, std::string message);
  /// An error in a file without line numbers here (a glTF file): "FILE: error: ...",
  /// then a note at `scene_loc` saying where the scene reads it.
  void error_in_file(SourceLoc scene_loc, std::string file, std::string message, std::string note);

  /// Replaces token by label in every message added since index `from` (messages about
  /// a node are written before the node's name is known).
  void relabel(std::size_t from, const std::string& token, const std::string& label);

  bool empty() const { return errors_.empty(); }
  std::size_t size() const { return errors_.size(); }
  const std::string& file() const { return file_; }

  /// Errors sorted by position (stable), each as "FILE:LINE:COL: error: ..." plus notes.
  std::vector<std::string> formatted() const;
  void print(std::ostream& out) const;

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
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

}  // namespace quatray
