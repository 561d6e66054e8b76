#include "cli/frame_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <regex>

namespace quatray {

namespace {
/// Position and length of the placeholder starting at i, or length 0 if none starts there.
std::size_t placeholder_length(const std::string& p, std::size_t i, int* width) {
  if (p[i] == '#') {
    std::size_t n = 0;
    while (i + n < p.size() && p[i + n] == '#') ++n;
    *width = static_cast<int>(n);
    return n;
  }
  if (p[i] == '%') {
    std::size_t j = i + 1;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j;
    if (j < p.size() && p[j] == 'd') {
      const std::string digits = p.substr(i + 1, j - i - 1);
      // Too many digits for an int is simply too wide (parse refuses it), not a stoi error.
      *width = digits.empty() ? 1 : digits.size() > 4 ? 10000 : std::max(1, std::stoi(digits));
      return j - i + 1;
    }
  }
  return 0;
}
}  // namespace

std::optional<FramePattern> FramePattern::parse(const std::string& pattern, std::string* error) {
  FramePattern fp;
  int found = 0;
  std::string literal;
  for (std::size_t i = 0; i < pattern.size();) {
    if (pattern.compare(i, 2, "%%") == 0) {
      literal += '%';
      i += 2;
      continue;
    }
    int width = 0;
    const std::size_t n = placeholder_length(pattern, i, &width);
    if (n == 0) {
      literal += pattern[i++];
      continue;
    }
    if (width > kMaxWidth) {
      *error = "frame pattern \"" + pattern + "\" pads the frame number to " +
               (width > 9999 ? "more than 9999" : std::to_string(width)) + " digits; at most " +
               std::to_string(kMaxWidth) + " are allowed";
      return std::nullopt;
    }
    if (++found == 1) {
      fp.prefix_ = literal;
      fp.width_ = width;
      literal.clear();
    }
    i += n;
  }
  fp.suffix_ = literal;
  if (found == 1) return fp;
  *error = found == 0
               ? "frame pattern \"" + pattern +
                     "\" has no frame number (#### or %04d), so every frame would be the same file"
               : "frame pattern \"" + pattern + "\" has more than one frame number";
  return std::nullopt;
}

std::string FramePattern::path(int frame) const {
  char digits[kMaxWidth + 16];
  std::snprintf(digits, sizeof digits, "%0*d", width_, frame);
  return prefix_ + digits + suffix_;
}

std::optional<int> FramePattern::frame_of(const std::string& path) const {
  if (path.size() <= prefix_.size() + suffix_.size() || path.compare(0, prefix_.size(), prefix_) ||
      path.compare(path.size() - suffix_.size(), suffix_.size(), suffix_))
    return std::nullopt;
  const std::string digits =
      path.substr(prefix_.size(), path.size() - prefix_.size() - suffix_.size());
  if (digits.size() > 10 || !std::all_of(digits.begin(), digits.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      }))
    return std::nullopt;
  const long long frame = std::stoll(digits);
  if (frame > std::numeric_limits<int>::max() || this->path(int(frame)) != path)
    return std::nullopt;
  return static_cast<int>(frame);
}

FramePattern FramePattern::canonical() const {
  namespace fs = std::filesystem;
  if (suffix_.find('/') != std::string::npos) return *this;
  const std::size_t slash = prefix_.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : prefix_.substr(0, slash + 1);
  std::error_code ec;
  FramePattern p = *this;
  p.prefix_ = (fs::weakly_canonical(fs::absolute(folder), ec) /
               prefix_.substr(slash == std::string::npos ? 0 : slash + 1))
                  .string();
  return ec ? *this : p;
}

std::optional<FrameRange> parse_frame_range(const std::string& text) {
  std::smatch m;
  if (std::regex_match(text, m, std::regex(R"((\d{1,9})(?:-(\d{1,9}))?)"))) {
    FrameRange r{std::stoi(m[1]), m[2].matched ? std::stoi(m[2]) : std::stoi(m[1])};
    if (r.first <= r.last) return r;
  }
  return std::nullopt;
}

std::optional<Shard> parse_shard(const std::string& text) {
  std::smatch m;
  if (std::regex_match(text, m, std::regex(R"((\d{1,9})/(\d{1,9}))"))) {
    Shard s{std::stoi(m[1]), std::stoi(m[2])};
    if (s.count > 0 && s.index < s.count) return s;
  }
  return std::nullopt;
}

FrameList::FrameList(FrameRange range, Shard shard) : step_(shard.count) {
  first_ = range.first + ((shard.index - range.first % shard.count) + shard.count) % shard.count;
  size_ = first_ > range.last ? 0 : static_cast<std::size_t>((range.last - first_) / step_ + 1);
}

std::optional<int> frame_count(double duration, double fps) {
  const double frames = std::round(duration * fps);
  if (!(frames <= std::numeric_limits<int>::max())) return std::nullopt;  // NaN too
  return std::max(1, static_cast<int>(frames));
}

}  // namespace quatray
