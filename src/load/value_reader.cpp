#include "load/value_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace quatray {

std::string cx_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

void ValueReader::skip() {
  int depth = 0;
  do {
    const YamlEvent e = events_.next();
    switch (e.kind) {
      case YamlEventKind::MappingStart:
      case YamlEventKind::SequenceStart:
        ++depth;
        break;
      case YamlEventKind::MappingEnd:
      case YamlEventKind::SequenceEnd:
        --depth;
        break;
      case YamlEventKind::End:
        return;
      default:
        break;
    }
  } while (depth > 0);
}

std::string ValueReader::describe_next() {
  const YamlEvent& e = peek();
  switch (e.kind) {
    case YamlEventKind::MappingStart:
      return "a mapping";
    case YamlEventKind::SequenceStart:
      return "a list";
    case YamlEventKind::Scalar:
      return e.value.empty() && !e.quoted ? "nothing" : in_quotes(e.value);
    default:
      return "the end of the file";
  }
}

void ValueReader::wrong_type(const Phrase& what, const std::string& expected) {
  if (!peek().reported)
    diag_.error(loc(), what + " must be " + expected + ", got " + describe_next());
  skip();
}

bool parse_number(std::string_view text, double& out) {
  if (text.empty()) return false;
  // std::from_chars is several times faster than strtod (a scene is mostly numbers);
  // strtod stays for what it does not take (a leading '+', hex, out-of-range values).
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, out);
  if (error == std::errc() && stop == end) return true;
  const std::string terminated(text);  // strtod needs a terminated string
  char* strtod_end = nullptr;
  out = std::strtod(terminated.c_str(), &strtod_end);
  return strtod_end == terminated.c_str() + terminated.size();
}

std::string vector_parameter_problem(const std::string& name) {
  return "parameter " + in_quotes(name) + " is a vector, and an expression takes numbers";
}

namespace {

bool is_expression(const YamlEvent& e) {
  return e.kind == YamlEventKind::Scalar && !e.value.empty() && e.value[0] == '=';
}

std::string expression_problem(const expr::ExpressionError& error, const ExpressionEnv& env) {
  const expr::Names& names = env.names;
  std::string message = error.what();
  if (error.unknown.empty()) return message;
  for (const std::string& v : env.vector_params)
    if (v == error.unknown && message.rfind("unknown name ", 0) == 0)
      return vector_parameter_problem(v) + " (write $" + v + " where a whole vector goes)";
  // A call suggests a function, a bare name a parameter (or t, frame, fps, pi).
  std::vector<std::string> known;
  if (message.rfind("unknown function ", 0) == 0) {
    known = expr::function_names();
  } else {
    known = names.all();
    known.push_back("pi");
  }
  if (message.rfind("unknown name ", 0) == 0) message = "unknown name " + in_quotes(error.unknown);
  return message + did_you_mean(error.unknown, known);
}

}  // namespace

std::optional<double> ValueReader::expression(const Phrase& what) {
  const YamlEvent e = events_.next();
  const int index = capture_ ? capture_->count++ : 0;
  if (!env_) {
    diag_.error(e.loc, what + " must be a number, got " + in_quotes(e.value) +
                           " (expressions are not read here)");
    return std::nullopt;
  }
  std::optional<expr::Expression> program;
  try {
    program = expr::Expression::compile(std::string_view(e.value).substr(1), env_->names);
  } catch (const expr::ExpressionError& error) {
    diag_.error(e.loc, "in the expression " + in_quotes(e.value) + " of " + what + ": " +
                           expression_problem(error, *env_));
    return std::nullopt;
  }
  const double value = program->evaluate(env_->slots.data());
  if (program->uses(kSlotTime) || program->uses(kSlotFrame)) {
    if (!capture_ || !env_->kept) {
      diag_.error(e.loc, "the expression " + in_quotes(e.value) + " of " + what +
                             " uses t or frame, which may not drive it (time may drive node "
                             "translate, rotate and scale; camera position, look_at, up and "
                             "fov; light direction, position and intensity; label at, offset "
                             "and size)");
      return std::nullopt;
    }
    capture_->animated.emplace_back(index, static_cast<int>(env_->kept->size()));
    env_->kept->push_back({std::move(*program), e.value, capture_->name(index), e.loc});
    return std::isfinite(value) ? value : 0.0;  // checked at each moment drawn
  }
  if (!std::isfinite(value)) {
    // Worded as for an expression of t at a moment (scene/moment.cpp) less the moment,
    // naming the value by the same key where time could drive it.
    if (capture_)
      diag_.error(e.loc, in_quotes(e.value) + " of " + capture_->name(index) + " is not finite");
    else
      diag_.error(e.loc, in_quotes(e.value) + " of " + what + " is not finite");
    return std::nullopt;
  }
  return value;
}

std::optional<double> ValueReader::number(const Phrase& what) {
  const YamlEvent& e = peek();
  if (is_expression(e)) return expression(what);
  count_number();
  double value = 0;
  if (e.kind != YamlEventKind::Scalar || e.quoted) {
    wrong_type(what, "a number");
    return std::nullopt;
  }
  const bool special = e.value == ".inf" || e.value == "-.inf" || e.value == ".nan" ||
                       e.value == ".Inf" || e.value == "-.Inf" || e.value == ".NaN";
  if (!special && !parse_number(e.value, value)) {
    wrong_type(what, "a number");
    return std::nullopt;
  }
  if (special || !std::isfinite(value)) {
    diag_.error(e.loc, what + " must be a finite number, got " + in_quotes(e.value));
    skip();
    return std::nullopt;
  }
  events_.next();
  return value;
}

std::optional<double> ValueReader::positive(const Phrase& what) {
  const SourceLoc at = loc();
  const std::string text = peek().value;
  auto v = number(what);
  if (v && !(*v > 0)) {
    diag_.error(at, what + " must be greater than 0, got " + text);
    return std::nullopt;
  }
  return v;
}

std::optional<double> ValueReader::non_negative(const Phrase& what) {
  const SourceLoc at = loc();
  const std::string text = peek().value;
  auto v = number(what);
  if (v && *v < 0) {
    diag_.error(at, what + " must not be negative, got " + text);
    return std::nullopt;
  }
  return v;
}

std::optional<double> ValueReader::whole_expression(const Phrase& what, double min, double max,
                                                    const std::string& range) {
  const SourceLoc at = loc();
  const std::string text = peek().value;
  const auto v = expression(what);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || *v < min || *v > max) {
    diag_.error(at,
                what + " must be " + range + ", got " + cx_number(*v) + " from " + in_quotes(text));
    return std::nullopt;
  }
  return v;
}

std::optional<int> ValueReader::integer(const Phrase& what, int min, int max) {
  const YamlEvent& e = peek();
  const std::string range =
      "a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  if (is_expression(e)) {
    const auto v = whole_expression(what, min, max, range);
    if (!v) return std::nullopt;
    return static_cast<int>(*v);
  }
  double value = 0;
  if (e.kind != YamlEventKind::Scalar || e.quoted || !parse_number(e.value, value) ||
      !std::isfinite(value) || value != std::floor(value) || value < min || value > max) {
    wrong_type(what, range);
    return std::nullopt;
  }
  events_.next();
  return static_cast<int>(value);
}

std::optional<uint64_t> ValueReader::unsigned64(const Phrase& what) {
  const YamlEvent& e = peek();
  if (is_expression(e)) {
    // An expression's value is a double: exact for whole numbers up to 2^53.
    const auto v = whole_expression(what, 0, 9007199254740992.0,
                                    "a whole number from 0 to 2^53 when computed");
    if (!v) return std::nullopt;
    return static_cast<uint64_t>(*v);
  }
  if (e.kind == YamlEventKind::Scalar && !e.quoted && !e.value.empty() &&
      e.value.find_first_not_of("0123456789") == std::string::npos) {
    errno = 0;
    const unsigned long long v = std::strtoull(e.value.c_str(), nullptr, 10);
    if (errno == 0) {
      events_.next();
      return static_cast<uint64_t>(v);
    }
  }
  wrong_type(what, "a whole number from 0 to 18446744073709551615");
  return std::nullopt;
}

std::optional<bool> ValueReader::boolean(const Phrase& what) {
  const YamlEvent& e = peek();
  if (e.kind == YamlEventKind::Scalar && !e.quoted) {
    for (const char* t : {"true", "True", "TRUE", "yes", "on"})
      if (e.value == t) return events_.next(), true;
    for (const char* f : {"false", "False", "FALSE", "no", "off"})
      if (e.value == f) return events_.next(), false;
  }
  wrong_type(what, "true or false");
  return std::nullopt;
}

std::optional<std::string> ValueReader::string(const Phrase& what) {
  const YamlEvent& e = peek();
  if (e.kind != YamlEventKind::Scalar || (e.value.empty() && !e.quoted) || e.reported) {
    wrong_type(what, "a string");
    return std::nullopt;
  }
  return events_.next().value;
}

std::optional<std::vector<double>> ValueReader::numbers(const Phrase& what, std::size_t count,
                                                        const char* layout) {
  auto expected = [count, layout] {
    return (count ? "a list of " + std::to_string(count) + " numbers"
                  : std::string("a list of numbers")) +
           (layout ? std::string(" ") + layout : "");
  };
  if (!at_sequence()) {
    wrong_type(what, expected());
    return std::nullopt;
  }
  const SourceLoc start = loc();
  events_.next();
  std::vector<double> values;
  values.reserve(count ? count : 4);
  bool ok = true;
  while (peek().kind != YamlEventKind::SequenceEnd && peek().kind != YamlEventKind::End) {
    // The common case without building a message: a plain, finite number.
    const YamlEvent& e = peek();
    double value = 0;
    if (e.kind == YamlEventKind::Scalar && !e.quoted && parse_number(e.value, value) &&
        std::isfinite(value)) {
      events_.next();
      count_number();
      values.push_back(value);
      continue;
    }
    auto v = number(what.element(values.size()));
    ok = ok && v.has_value();
    values.push_back(v.value_or(0.0));
  }
  events_.next();
  if (ok && count && values.size() != count) {
    diag_.error(start, what + " must be " + expected() + ", got " + std::to_string(values.size()));
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<Vec3> ValueReader::vec3(const Phrase& what) {
  auto v = numbers(what, 3);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Color> ValueReader::color(const Phrase& what) {
  const SourceLoc at = loc();
  auto c = vec3(what);
  if (c && (c->r < 0 || c->g < 0 || c->b < 0)) {
    diag_.error(at, what + " must have components of 0 or more");
    return std::nullopt;
  }
  return c;
}

std::optional<std::string> ValueReader::keyword(const Phrase& what,
                                                const std::vector<std::string>& words) {
  const SourceLoc at = loc();
  auto s = string(what);
  if (!s) return std::nullopt;
  for (const auto& w : words)
    if (*s == w) return s;
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  diag_.error(
      at, what + " must be one of " + list + ", got " + in_quotes(*s) + did_you_mean(*s, words));
  return std::nullopt;
}

bool ValueReader::begin(const Phrase& what, YamlEventKind kind) {
  const bool is_mapping = kind == YamlEventKind::MappingStart;
  if (peek().kind != kind) {
    wrong_type(what, is_mapping ? "a mapping" : "a list");
    return false;
  }
  events_.next();
  return true;
}

bool ValueReader::at_end_of_container() {
  const YamlEventKind k = peek().kind;
  if (k == YamlEventKind::MappingEnd || k == YamlEventKind::SequenceEnd ||
      k == YamlEventKind::End) {
    events_.next();
    return true;
  }
  return false;
}

bool ValueReader::SeenKeys::contains(const std::string& key) const {
  for (std::size_t i = 0; i < std::min(count, first.size()); ++i)
    if (first[i] == key) return true;
  return more.count(key) > 0;
}

void ValueReader::SeenKeys::add(std::string key) {
  if (count < first.size())
    first[count] = std::move(key);
  else
    more.insert(std::move(key));
  ++count;
}

std::optional<YamlEvent> ValueReader::next_key(const Phrase& what, SeenKeys& seen) {
  while (!at_end_of_container()) {
    if (peek().kind != YamlEventKind::Scalar) {
      diag_.error(loc(), "a key in " + what + " must be a plain name");
      skip();
      skip();
      continue;
    }
    YamlEvent k = events_.next();
    if (seen.contains(k.value)) {
      diag_.error(k.loc, "duplicate key " + in_quotes(k.value) + " in " + what);
      skip();
      continue;
    }
    seen.add(k.value);
    return k;
  }
  return std::nullopt;
}

void ValueReader::unknown_key(const std::string& key, SourceLoc key_loc, const Phrase& where,
                              const std::vector<std::string>& known) {
  diag_.error(key_loc, "unknown key " + in_quotes(key) + " in " + where + did_you_mean(key, known));
  skip();
}

}  // namespace quatray
