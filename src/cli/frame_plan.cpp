#include "cli/frame_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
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
      *width = digits.empty() ? 1 : std::max(1, std::stoi(digits));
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
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*d", width_, frame);
  return prefix_ + digits + suffix_;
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

std::vector<int> frames_to_render(FrameRange range, Shard shard) {
  std::vector<int> frames;
  for (int f = range.first; f <= range.last; ++f)
    if (f % shard.count == shard.index) frames.push_back(f);
  return frames;
}

int frame_count(double duration, double fps) {
  return std::max(1, static_cast<int>(std::lround(duration * fps)));
}

}  // namespace quatray
