#include "scene/label_template.hpp"

#include <algorithm>
#include <cctype>

namespace quatray {

namespace {

constexpr int kMaxDecimals = 17;  // a double's significant digits: more only pads zeros

struct QueryName {
  std::string_view name;
  LabelQuery query;
};
constexpr QueryName kQueries[] = {
    {"q", LabelQuery::Q},       {"local_q", LabelQuery::LocalQ}, {"angle", LabelQuery::Angle},
    {"axis", LabelQuery::Axis}, {"euler", LabelQuery::Euler},    {"matrix", LabelQuery::Matrix},
    {"pos", LabelQuery::Pos},
};

LabelQuery query_named(std::string_view name) {
  for (const QueryName& q : kQueries)
    if (q.name == name) return q.query;
  return LabelQuery::None;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// The name a value starts with ([A-Za-z_][A-Za-z0-9_]*), or "".
std::string_view leading_name(std::string_view s) {
  std::size_t n = 0;
  while (n < s.size() && (std::isalpha(static_cast<unsigned char>(s[n])) || s[n] == '_' ||
                          (n > 0 && std::isdigit(static_cast<unsigned char>(s[n])))))
    ++n;
  return s.substr(0, n);
}

constexpr std::size_t kExcerpt = 24;  // characters of the text quoted around a stray brace

bool continues_character(std::string_view text, std::size_t i) {
  return i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80;
}

/// text[start, end), at most kExcerpt bytes of it from the side `keep_start` says, cut
/// between UTF-8 characters, "..." where it was cut.
std::string excerpt(std::string_view text, std::size_t start, std::size_t end, bool keep_start) {
  end = std::min(end, text.size());
  std::string before, after;
  if (end - start > kExcerpt) {
    if (keep_start) {
      end = start + kExcerpt, after = "...";
      while (end > start && continues_character(text, end)) --end;
    } else {
      start = end - kExcerpt, before = "...";
      while (start > 0 && continues_character(text, start)) --start;
    }
  }
  return before + std::string(text.substr(start, end - start)) + after;
}

class PieceParser {
 public:
  PieceParser(std::string_view source, std::size_t offset, const expr::Names& names,
              const NodeLookup& lookup)
      : source_(source), offset_(offset), names_(names), lookup_(lookup) {}

  LabelPiece parse() {
    LabelPiece piece;
    piece.is_value = true;
    piece.source = std::string(source_);
    std::string_view inside = source_.substr(1, source_.size() - 2);
    // The format follows the first ':' after the last ')', so that a node's name in a
    // query may hold ':'.
    const std::size_t paren = inside.rfind(')');
    const std::size_t colon = inside.find(':', paren == std::string_view::npos ? 0 : paren);
    if (colon != std::string_view::npos) {
      piece.decimals = decimals(inside.substr(colon + 1));
      inside = inside.substr(0, colon);
    }
    const std::string_view value = trimmed(inside);
    if (value.empty()) fail("an empty value " + piece.source, "write {{ and }} for literal braces");
    const std::string_view name = leading_name(value);
    const std::string_view after = trimmed(value.substr(name.size()));
    piece.query = after.empty() || after.front() != '(' ? LabelQuery::None : query_named(name);
    if (piece.query == LabelQuery::None) {
      piece.expression = compile(inside);
      return piece;
    }
    if (after.find(')') == std::string_view::npos)
      fail("no ) closes " + std::string(name) + "( in " + piece.source);
    if (after.back() != ')')
      fail(std::string(name) + "(NODE) cannot be part of an expression, in " + piece.source,
           "write it as a value of its own, {" + std::string(name) + "(NODE)}");
    std::string_view argument = trimmed(after.substr(1, after.size() - 2));
    if (piece.query == LabelQuery::Euler) {
      const std::size_t comma = argument.rfind(',');
      const auto order = comma == std::string_view::npos
                             ? std::nullopt
                             : euler_order_from_name(trimmed(argument.substr(comma + 1)));
      if (!order)
        fail("euler needs a node and an order in " + piece.source,
             "e.g. euler(arm, XYZ); the orders are XYZ, XZY, YXZ, YZX, ZXY and ZYX");
      piece.order = *order;
      argument = trimmed(argument.substr(0, comma));
    }
    if (argument.empty())
      fail(std::string(name) + " needs a node in " + piece.source,
           "e.g. {" + std::string(name) +
               (piece.query == LabelQuery::Euler ? "(arm, XYZ)}" : "(arm)}"));
    const std::optional<NodeRef> node = lookup_(std::string(argument));
    if (!node) {
      LabelTemplateError e(offset_,
                           "unknown node \"" + std::string(argument) + "\" in " + piece.source);
      e.unknown_node = std::string(argument);
      throw e;
    }
    piece.node = node->node;
    piece.copy = node->copy;
    return piece;
  }

 private:
  [[noreturn]] void fail(const std::string& message, const std::string& hint = "") const {
    throw LabelTemplateError(offset_, message, hint);
  }

  int decimals(std::string_view spec) const {
    const auto bad = [&] {
      fail("bad format \"" + std::string(spec) + "\" in " + std::string(source_),
           "write .Nf for N decimals, N from 0 to " + std::to_string(kMaxDecimals));
    };
    if (spec.size() < 3 || spec.size() > 4 || spec.front() != '.' || spec.back() != 'f') bad();
    int n = 0;
    for (char c : spec.substr(1, spec.size() - 2)) {
      if (!std::isdigit(static_cast<unsigned char>(c))) bad();
      n = 10 * n + (c - '0');
    }
    if (n > kMaxDecimals) bad();
    return n;
  }

  expr::Expression compile(std::string_view text) const {
    try {
      return expr::Expression::compile(text, names_);
    } catch (const expr::ExpressionError& e) {
      if (query_named(e.unknown) != LabelQuery::None)
        fail(e.unknown + "(NODE) cannot be part of an expression, in " + std::string(source_),
             "write it as a value of its own, {" + e.unknown + "(NODE)}");
      const std::string message = e.what();
      const bool unknown_function = message.rfind("unknown function", 0) == 0;
      LabelTemplateError error(offset_, message + " in " + std::string(source_),
                               unknown_function ? "the node queries are q, local_q, angle, "
                                                  "axis, euler, matrix and pos"
                                                : "");
      if (message.rfind("unknown name", 0) == 0) error.unknown_name = e.unknown;
      throw error;
    }
  }

  std::string_view source_;
  std::size_t offset_;
  const expr::Names& names_;
  const NodeLookup& lookup_;
};

}  // namespace

bool LabelTemplate::has_values() const {
  for (const LabelPiece& p : pieces)
    if (p.is_value) return true;
  return false;
}

LabelTemplate parse_label_template(std::string_view text, const expr::Names& names,
                                   const NodeLookup& lookup) {
  LabelTemplate t;
  std::string literal;
  const auto flush = [&] {
    if (literal.empty()) return;
    LabelPiece piece;
    piece.literal = std::move(literal);
    t.pieces.push_back(std::move(piece));
    literal.clear();
  };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const bool doubled = i + 1 < text.size() && text[i + 1] == c;
    if ((c == '{' || c == '}') && doubled) {
      literal += c;
      i += 2;
    } else if (c == '}') {
      throw LabelTemplateError(i,
                               "a } that closes no { in \"" + excerpt(text, 0, i + 1, false) + "\"",
                               "write }} for a literal brace");
    } else if (c == '{') {
      const std::size_t close = text.find_first_of("{}", i + 1);
      if (close == std::string_view::npos || text[close] == '{')
        throw LabelTemplateError(i, "unclosed { in \"" + excerpt(text, i, close, true) + "\"",
                                 "write {{ for a literal brace");
      flush();
      t.pieces.push_back(PieceParser(text.substr(i, close + 1 - i), i, names, lookup).parse());
      i = close + 1;
    } else {
      literal += c;
      ++i;
    }
  }
  flush();
  return t;
}

bool is_language_code(std::string_view code) {
  const auto all = [](std::string_view s, char from, char to) {
    for (char c : s)
      if (c < from || c > to) return false;
    return true;
  };
  const std::size_t dash = code.find('-');
  const std::string_view language = code.substr(0, dash);
  if (language.size() < 2 || language.size() > 3 || !all(language, 'a', 'z')) return false;
  if (dash == std::string_view::npos) return true;
  const std::string_view region = code.substr(dash + 1);
  return (region.size() == 2 && all(region, 'A', 'Z')) ||
         (region.size() == 3 && all(region, '0', '9'));
}

}  // namespace quatray
