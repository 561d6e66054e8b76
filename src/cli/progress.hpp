#pragma once
// Progress on stderr: a bar redrawn in place when stderr is a terminal; otherwise a
// plain line every 10 %, and only once the work has run for a few seconds.

#include <chrono>
#include <string>

namespace quatray {

class Progress {
 public:
  /// With `quiet_lines`, no percentage lines are printed off a terminal (the caller
  /// notes its own).
  explicit Progress(std::string label, bool quiet_lines = false);
  /// Safe to call often; draws at most a few times a second.
  void update(int done, int total);
  /// A line of its own for logs: printed when stderr is not a terminal (where the
  /// bar says enough).
  void note(const std::string& line);
  /// A line that must show whatever stderr is (a warning): on a terminal the bar is
  /// cleared first and drawn again at the next update.
  void warn(const std::string& line);
  /// Clears the bar (terminal) before the summary line.
  void finish();

 private:
  std::string label_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_tenth_ = 0;
  bool drawn_ = false;
  bool quiet_lines_ = false;
};

}  // namespace quatray
