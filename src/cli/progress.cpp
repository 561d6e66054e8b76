#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace quatray {

Progress::Progress(std::string label, bool quiet_lines)
    : label_(std::move(label)),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_),
      quiet_lines_(quiet_lines) {}

void Progress::update(int done, int total) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  if (terminal_) {
    if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%-*s] %3d%% %5.1fs left ", label_.c_str(), kWidth,
                 std::string(filled, '#').c_str(), static_cast<int>(100 * fraction), eta);
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  if (quiet_lines_) return;
  const int tenth = static_cast<int>(10 * fraction);
  if (tenth > last_tenth_ && elapsed > 3.0 && done < total) {
    std::fprintf(stderr, "%s: %d%% (%.1f s)\n", label_.c_str(), 10 * tenth, elapsed);
    last_tenth_ = tenth;
  }
}

void Progress::note(const std::string& line) {
  if (!terminal_) std::fprintf(stderr, "%s\n", line.c_str());
}

void Progress::warn(const std::string& line) {
  if (terminal_ && drawn_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", line.c_str());
}

void Progress::finish() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace quatray
