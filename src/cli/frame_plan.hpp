#pragma once
// Which frames an animation run renders, and the file each goes to.
// Frame i shows time i / fps; an animation of duration d has frames
// 0 .. round(d · fps) − 1, so a loop does not repeat its first frame.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace quatray {

/// A file name pattern with one frame-number placeholder: a run of '#' (zero-padded
/// to its length) or printf-style %d / %0Nd ("%%" is a literal %).
class FramePattern {
 public:
  /// Nothing, and a message in *error, when the pattern has no placeholder or several,
  /// or one wider than kMaxWidth digits.
  static std::optional<FramePattern> parse(const std::string& pattern, std::string* error);
  std::string path(int frame) const;
  /// The frame whose path is exactly `path`, if any (so that no other output or input
  /// is taken for a frame file, or written over one).
  std::optional<int> frame_of(const std::string& path) const;
  /// The same pattern with its folder made canonical (std::filesystem::weakly_canonical),
  /// when the frame number is in the file name; else the pattern as it is.
  FramePattern canonical() const;

  /// An int frame number has at most 10 digits; wider padding is a typo (and once
  /// wider than the formatting buffer it made every frame the same file).
  static constexpr int kMaxWidth = 16;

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

/// The frames of a range that belong to a shard (f mod N = I), in order, computed
/// rather than stored: --frames 0-999999999 costs nothing before frame 0.
class FrameList {
 public:
  FrameList() = default;
  FrameList(FrameRange range, Shard shard);
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int operator[](std::size_t n) const { return static_cast<int>(first_ + step_ * (long long)n); }
  int front() const { return (*this)[0]; }
  bool contains(int frame) const {
    return frame >= first_ && (frame - first_) % step_ == 0 &&
           static_cast<std::size_t>((frame - first_) / step_) < size_;
  }

  class Iterator {
   public:
    Iterator(const FrameList* list, std::size_t n) : list_(list), n_(n) {}
    int operator*() const { return (*list_)[n_]; }
    Iterator& operator++() { return ++n_, *this; }
    bool operator!=(const Iterator& other) const { return n_ != other.n_; }

   private:
    const FrameList* list_;
    std::size_t n_;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size_}; }

 private:
  long long first_ = 0, step_ = 1;
  std::size_t size_ = 0;
};

/// round(duration · fps) frames, at least one; nothing when that is more than an int
/// holds.
std::optional<int> frame_count(double duration, double fps);

}  // namespace quatray
