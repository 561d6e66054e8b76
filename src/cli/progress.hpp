#pragma once
// Progress on stderr: a bar redrawn in place when stderr is a terminal; otherwise a
// plain line every 10 %, and only once the work has run for a few seconds.

#include <chrono>
#include <string>

namespace quatray {

class Progress {
 public:
  explicit Progress(std::string label);
  /// Safe to call often; draws at most a few times a second.
  void update(int done, int total);
  /// Clears the bar (terminal) before the summary line.
  void finish();

 private:
  std::string label_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_tenth_ = 0;
  bool drawn_ = false;
};

}  // namespace quatray
