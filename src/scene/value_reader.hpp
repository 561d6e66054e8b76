#pragma once
// Typed reading of YAML values for the scene loader. Each reader consumes one whole
// value; on a type error it reports "WHAT must be ..., got ..." at the value, skips
// it and returns nothing, so loading goes on and finds the next problem too.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/yaml_events.hpp"

namespace quatray {

/// Quote a name for a message: "name".
std::string in_quotes(const std::string& s);

class ValueReader {
 public:
  ValueReader(YamlEvents& events, Diagnostics& diag) : events_(events), diag_(diag) {}

  Diagnostics& diag() { return diag_; }
  const YamlEvent& peek() { return events_.peek(); }
  SourceLoc loc() { return events_.peek().loc; }
  bool at_mapping() { return peek().kind == YamlEventKind::MappingStart; }
  bool at_sequence() { return peek().kind == YamlEventKind::SequenceStart; }
  bool at_scalar() { return peek().kind == YamlEventKind::Scalar; }

  void skip();

  std::optional<double> number(const std::string& what);
  std::optional<double> positive(const std::string& what);
  std::optional<double> non_negative(const std::string& what);
  std::optional<int> integer(const std::string& what, int min, int max);
  /// A whole number from 0 to 2⁶⁴ − 1 (seeds).
  std::optional<uint64_t> unsigned64(const std::string& what);
  std::optional<bool> boolean(const std::string& what);
  std::optional<std::string> string(const std::string& what);
  /// A sequence of exactly `count` numbers (count 0: any length).
  std::optional<std::vector<double>> numbers(const std::string& what, std::size_t count);
  std::optional<Vec3> vec3(const std::string& what);
  /// [r, g, b] with components ≥ 0.
  std::optional<Color> color(const std::string& what);
  /// One of the given words.
  std::optional<std::string> keyword(const std::string& what,
                                     const std::vector<std::string>& words);

  /// Walks a mapping, calling on_key for each key; on_key must consume the value.
  /// Reports a non-mapping value and duplicate keys. Returns false if not a mapping.
  bool mapping(const std::string& what,
               const std::function<void(const std::string& key, SourceLoc key_loc)>& on_key);
  /// Walks a sequence, calling on_item(index) at each item; on_item must consume it.
  bool sequence(const std::string& what, const std::function<void(std::size_t index)>& on_item);

  /// Reports an unknown key (suggesting the closest known one) and skips its value.
  void unknown_key(const std::string& key, SourceLoc loc, const std::string& where,
                   const std::vector<std::string>& known);

  /// Reports a type error for the value at hand and skips it.
  void wrong_type(const std::string& what, const std::string& expected);

 private:
  std::string describe_next();

  YamlEvents& events_;
  Diagnostics& diag_;
};

}  // namespace quatray
