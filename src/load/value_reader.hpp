#pragma once
// Typed reading of YAML values for the scene loader. Each reader consumes one whole
// value; on a type error it reports "WHAT must be ..., got ..." at the value, skips
// it and returns nothing, so loading goes on and finds the next problem too.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "load/yaml_events.hpp"
#include "scene/parameters.hpp"

namespace quatray {

/// What "=..." expressions may use while a scene is read: the names (scene/parameters.hpp)
/// and their values at t = 0, and where expressions of t are kept.
struct ExpressionEnv {
  expr::Names names;
  std::vector<double> slots;
  std::vector<SceneExpression>* kept = nullptr;
  std::vector<std::string> vector_params;  ///< not names in expressions: for a clear message
};

/// While a capture is set, a number read may be an expression of t (where the format
/// lets time drive a value): each such expression is kept, and noted here by its index
/// among the numbers read since the capture began.
struct TimeCapture {
  std::string key;      ///< names the value in messages, e.g. nodes[0].translate
  bool indexed = true;  ///< components are named key[0], key[1], ...
  int count = 0;        ///< numbers read so far
  std::vector<std::pair<int, int>> animated;  ///< (number index, expression index)
  /// The name of number `index` in messages: key, or key[index] when indexed.
  std::string name(int index) const {
    return indexed ? key + "[" + std::to_string(index) + "]" : key;
  }
  int expression_at(int index) const {
    for (const auto& [i, e] : animated)
      if (i == index) return e;
    return -1;
  }
};

class ValueReader {
 public:
  ValueReader(YamlEvents& events, Diagnostics& diag) : events_(events), diag_(diag) {}

  Diagnostics& diag() { return diag_; }
  const YamlEvent& peek() { return events_.peek(); }
  SourceLoc loc() { return events_.peek().loc; }
  bool at_mapping() { return peek().kind == YamlEventKind::MappingStart; }
  bool at_sequence() { return peek().kind == YamlEventKind::SequenceStart; }

  void skip();

  void set_expressions(const ExpressionEnv* env) { env_ = env; }
  /// What read() returns, its numbers read with expressions of t captured into
  /// `capture` (nullptr: time not allowed), e.g. timed(&c, [&] { return vec3(what); }).
  template <typename Read>
  auto timed(TimeCapture* capture, Read&& read) {
    std::swap(capture, capture_);
    auto value = read();
    capture_ = capture;
    return value;
  }

  std::optional<double> number(const Phrase& what);
  std::optional<double> positive(const Phrase& what);
  std::optional<double> non_negative(const Phrase& what);
  std::optional<int> integer(const Phrase& what, int min, int max);
  /// A whole number from 0 to 2⁶⁴ − 1 (seeds).
  std::optional<uint64_t> unsigned64(const Phrase& what);
  std::optional<bool> boolean(const Phrase& what);
  std::optional<std::string> string(const Phrase& what);
  /// A sequence of exactly `count` numbers (count 0: any length); `layout` (e.g.
  /// "[w, x, y, z]") follows "a list of N numbers" in a message about its shape.
  std::optional<std::vector<double>> numbers(const Phrase& what, std::size_t count,
                                             const char* layout = nullptr);
  std::optional<Vec3> vec3(const Phrase& what);
  /// [r, g, b] with components ≥ 0.
  std::optional<Color> color(const Phrase& what);
  /// One of the given words.
  std::optional<std::string> keyword(const Phrase& what, const std::vector<std::string>& words);
  /// One of the given words, as the value it stands for.
  template <typename T>
  std::optional<T> choice(const Phrase& what, const std::vector<std::pair<std::string, T>>& words) {
    std::vector<std::string> names;
    for (const auto& w : words) names.push_back(w.first);
    const auto word = keyword(what, names);
    for (const auto& [name, value] : words)
      if (word && *word == name) return value;
    return std::nullopt;
  }

  /// Walks a mapping, calling on_key(key, key_loc) for each key; on_key must consume
  /// the value. Reports a non-mapping value and duplicate keys. Returns false if not a
  /// mapping. (A template, not std::function: this runs for every node of a scene.)
  template <typename OnKey>
  bool mapping(const Phrase& what, OnKey&& on_key) {
    if (!begin(what, YamlEventKind::MappingStart)) return false;
    SeenKeys seen;
    while (auto key = next_key(what, seen)) on_key(key->value, key->loc);
    return true;
  }
  /// Walks a sequence, calling on_item(index) at each item; on_item must consume it.
  template <typename OnItem>
  bool sequence(const Phrase& what, OnItem&& on_item) {
    if (!begin(what, YamlEventKind::SequenceStart)) return false;
    for (std::size_t i = 0; !at_end_of_container(); ++i) on_item(i);
    return true;
  }

  /// Reports an unknown key (suggesting the closest known one) and skips its value.
  void unknown_key(const std::string& key, SourceLoc loc, const Phrase& where,
                   const std::vector<std::string>& known);

  /// Reports a type error for the value at hand and skips it.
  void wrong_type(const Phrase& what, const std::string& expected);

 private:
  /// The keys of one mapping so far, for reporting duplicates; the first few live on
  /// the stack (no allocation for the usual short mapping), the rest in a hash set so
  /// that a mapping of many keys is checked in linear time.
  struct SeenKeys {
    std::array<std::string, 12> first;
    std::size_t count = 0;
    std::unordered_set<std::string> more;
    bool contains(const std::string& key) const;
    void add(std::string key);
  };
  std::string describe_next();
  /// A number written as "=EXPR": compiled, folded to its value unless it uses t.
  std::optional<double> expression(const Phrase& what);
  /// An expression whose value must be whole and within [min, max]; else reported as
  /// not being `range`, with the value and the text it came from.
  std::optional<double> whole_expression(const Phrase& what, double min, double max,
                                         const std::string& range);
  void count_number() {
    if (capture_) ++capture_->count;
  }
  bool begin(const Phrase& what, YamlEventKind kind);
  /// Consumes the end of a mapping or list (or notes the end of the file).
  bool at_end_of_container();
  std::optional<YamlEvent> next_key(const Phrase& what, SeenKeys& seen);

  YamlEvents& events_;
  Diagnostics& diag_;
  const ExpressionEnv* env_ = nullptr;
  TimeCapture* capture_ = nullptr;
};

/// What a message says of a vector parameter named where an expression takes a number.
std::string vector_parameter_problem(const std::string& name);

/// A number as a message shows it (%g).
std::string cx_number(double value);
/// A whole text as a number (a YAML scalar, a CSV field); false when empty or when
/// anything follows the number.
bool parse_number(std::string_view text, double& out);

}  // namespace quatray
