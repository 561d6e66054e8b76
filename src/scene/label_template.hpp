#pragma once
// A label's text as a template of values (spec: "Label values and languages"):
// "φ = {angle(arm):.1f}°" is parsed once, when the scene loads, into pieces (literal
// text, an expression, or a query about a node), and filled in at every moment drawn
// (scene/label_text.hpp). Depends on math/ only: nodes are named through a lookup the
// caller gives.
//
// Syntax: {EXPR} or {EXPR:.Nf} (N decimals, 0 to 17; default 3); {{ and }} are literal
// braces. EXPR is an expression (math/expression.hpp) over the scene's names, or a
// query: q(NODE), local_q(NODE), angle(NODE), axis(NODE), euler(NODE, ORDER),
// matrix(NODE), pos(NODE). NODE is a node's name as written, spaces around it ignored,
// or "<name>[k]" for copy k of a node with copies. The format is what follows the last
// ':' after the last ')', so node names may hold ':' (never braces).

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "math/expression.hpp"
#include "math/rotation.hpp"

namespace quatray {

enum class LabelQuery { None, Q, LocalQ, Angle, Axis, Euler, Matrix, Pos };

/// One piece of a label's text.
struct LabelPiece {
  std::string literal;  ///< query None and no expression: the text itself (braces unescaped)
  bool is_value = false;
  LabelQuery query = LabelQuery::None;  ///< None for an expression
  expr::Expression expression;          ///< a value that is no query
  int node = -1;                        ///< a query's node, an index into Scene::nodes
  long copy = -1;                       ///< and copy k of it, or -1 for the node itself
  EulerOrder order = EulerOrder::XYZ;   ///< euler()
  int decimals = 3;
  std::string source;  ///< as written, braces included: "{angle(arm):.1f}", for messages
};

struct LabelTemplate {
  std::vector<LabelPiece> pieces;
  /// True when some piece is a value (the text changes with the moment).
  bool has_values() const;
};

/// A problem in a template, e.g. `unknown node "ar" in {q(ar)}`: `offset` is the byte of
/// the text where the piece starts; `hint` says how to write it instead; `unknown_node`
/// or `unknown_name` is set for an unknown node or expression name, so that the caller
/// can suggest a known one.
struct LabelTemplateError : std::runtime_error {
  LabelTemplateError(std::size_t offset, const std::string& message, std::string hint = "")
      : std::runtime_error(message), offset(offset), hint(std::move(hint)) {}
  std::size_t offset;
  std::string hint;
  std::string unknown_node, unknown_name;
};

/// A node a query names: scene.nodes[node], or copy k of it (copy -1: the node).
struct NodeRef {
  int node = -1;
  long copy = -1;
};
using NodeLookup = std::function<std::optional<NodeRef>(const std::string& name)>;

/// Parses `text`; expressions are compiled against `names`. Throws LabelTemplateError.
LabelTemplate parse_label_template(std::string_view text, const expr::Names& names,
                                   const NodeLookup& lookup);

/// A language code: two or three lowercase letters, optionally a region, "-" and two
/// capital letters or three digits (en, uk, pt-BR, es-419).
bool is_language_code(std::string_view code);
/// What a message says a language code is.
inline constexpr const char* kLanguageCodeForm =
    "two or three lowercase letters, optionally a region: en, uk, pt-BR, es-419";

}  // namespace quatray
