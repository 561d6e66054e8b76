#pragma once
// Which frames an animation run renders, and the file each goes to.
// Frame i shows time i / fps; an animation of duration d has frames
// 0 .. round(d · fps) − 1, so a loop does not repeat its first frame.

#include <optional>
#include <string>
#include <vector>

namespace quatray {

/// A file name pattern with one frame-number placeholder: a run of '#' (zero-padded
/// to its length) or printf-style %d / %0Nd ("%%" is a literal %).
class FramePattern {
 public:
  /// Nothing, and a message in *error, when the pattern has no placeholder or several.
  static std::optional<FramePattern> parse(const std::string& pattern, std::string* error);
  std::string path(int frame) const;

 private:
  std::string prefix_, suffix_;
  int width_ = 1;
};

struct FrameRange {
  int first = 0;
  int last = 0;  ///< inclusive
};
/// "A-B" or "A" (non-negative, A ≤ B).
std::optional<FrameRange> parse_frame_range(const std::string& text);

struct Shard {
  int index = 0;
  int count = 1;
};
/// "I/N" with 0 ≤ I < N.
std::optional<Shard> parse_shard(const std::string& text);

/// The frames of `range` that belong to `shard` (f mod N = I), in order.
std::vector<int> frames_to_render(FrameRange range, Shard shard);

/// round(duration · fps) frames, at least one.
int frame_count(double duration, double fps);

}  // namespace quatray
