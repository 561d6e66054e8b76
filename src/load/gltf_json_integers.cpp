#include "load/gltf_json_integers.hpp"

#include <algorithm>
#include <climits>
#include <vector>

namespace quatray::gltf {

namespace {

constexpr std::size_t kMaxJsonDepth = 256;

bool is_64_bit_size(const std::string& key) {
  return key == "count" || key == "byteLength" || key == "byteOffset";
}

/// Reads the JSON tokens just far enough to know how deep they nest, and each number's
/// key and the keys of the containers around it.
class Scanner {
 public:
  Scanner(const unsigned char* text, std::size_t size) : text_(text), size_(size) {}

  std::string first_problem() {
    std::string integer_problem;  // reported when nothing nests too deep further on
    for (i_ = 0; i_ < size_; ++i_) {
      const unsigned char c = text_[i_];
      if (c == '\n') ++line_, line_start_ = i_ + 1;
      if (c == '"') {
        read_string();
      } else if (c == '{' || c == '[') {
        if (containers_.size() >= kMaxJsonDepth)
          return "the JSON nests arrays and objects deeper than " + std::to_string(kMaxJsonDepth) +
                 " levels" + place(i_);
        containers_.push_back(value_key());
        if (containers_.back() == "extras") ++in_extras_;
        key_.clear();
      } else if (c == '}' || c == ']') {
        if (!containers_.empty()) {
          if (containers_.back() == "extras") --in_extras_;
          containers_.pop_back();
        }
        key_.clear();
      } else if (c == ',') {
        key_.clear();
      } else if ((c == '-' || (c >= '0' && c <= '9')) && integer_problem.empty()) {
        integer_problem = read_number();
      }
    }
    return integer_problem;
  }

 private:
  /// The key a value at this point belongs to: its own, or in an array the array's.
  std::string value_key() const {
    if (!key_.empty() || containers_.empty()) return key_;
    return containers_.back();
  }

  /// " (line L, column C)" of the character at `at`.
  std::string place(std::size_t at) const {
    return " (line " + std::to_string(line_) + ", column " + std::to_string(at - line_start_ + 1) +
           ")";
  }

  void read_string() {
    std::string s;
    for (++i_; i_ < size_ && text_[i_] != '"'; ++i_) {
      if (text_[i_] == '\\' && ++i_ == size_) break;
      if (text_[i_] == '\n') ++line_, line_start_ = i_ + 1;  // not JSON, but a line all the same
      if (s.size() < 64) s += static_cast<char>(text_[i_]);
    }
    std::size_t j = i_ + 1;
    while (j < size_ &&
           (text_[j] == ' ' || text_[j] == '\t' || text_[j] == '\r' || text_[j] == '\n'))
      ++j;
    if (j < size_ && text_[j] == ':') key_ = s;  // else a string value, which keeps the key
  }

  std::string read_number() {
    const std::size_t start = i_;
    bool integer = true;
    unsigned long long magnitude = 0;
    bool overflow = false;
    for (; i_ < size_; ++i_) {
      const unsigned char c = text_[i_];
      if (c >= '0' && c <= '9') {
        if (magnitude > (ULLONG_MAX - 9) / 10) overflow = true;
        magnitude = magnitude * 10 + (c - '0');
      } else if (c == '.' || c == 'e' || c == 'E' || c == '+') {
        integer = false;
      } else if (c != '-') {
        break;
      }
    }
    --i_;  // the loop's ++ reads the character after the number again
    const std::string key = value_key();
    if (!integer || in_extras_ > 0 || key == "extras" || is_64_bit_size(key)) return "";
    if (!overflow && magnitude <= static_cast<unsigned long long>(INT_MAX)) return "";
    return "the integer " +
           std::string(reinterpret_cast<const char*>(text_) + start,
                       std::min<std::size_t>(i_ + 1 - start, 24)) +
           (key.empty() ? "" : " of \"" + key + "\"") + place(start) +
           " is beyond the largest glTF index or size quatray reads (" + std::to_string(INT_MAX) +
           ")";
  }

  const unsigned char* text_;
  std::size_t size_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
  std::string key_;                      ///< of the value being read in an object ("" in an array)
  std::vector<std::string> containers_;  ///< each open array's or object's own key
  int in_extras_ = 0;
};

}  // namespace

std::string oversized_json(const unsigned char* text, std::size_t size) {
  return Scanner(text, size).first_problem();
}

}  // namespace quatray::gltf
