#pragma once
// Expressions of the scene format ("=2*cosd(90*t)"): parsed once when the scene loads
// into a short postfix program over numbered variables, then evaluated at every moment
// drawn (per node, per shutter step, per frame) without parsing again. An expression
// with no variables is folded to its value when compiled.
//
// Grammar (the scene format's): decimal numbers as YAML writes them (2, -0.5, .5, 1e3,
// 2.5E-2), names, + - * /, ^ (power, right-associative, binding tighter than unary
// minus: -2^2 = -4, and 2^-1 = 0.5), parentheses, calls f(a, b). Functions: sin cos tan
// (radians), asin acos atan atan2(y, x) (giving radians), sind cosd tand (degrees),
// asind acosd atand atan2d(y, x) (giving degrees), rad deg sqrt abs exp floor ceil log
// round (half away from zero), min max clamp(x, lo, hi) pow lerp(a, b, u)
// smoothstep(u). Depends on nothing but the standard library.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace quatray::expr {

/// A problem in an expression's text; `offset` is the byte in the text it starts at.
/// For an unknown name, `unknown` holds it, so the caller can suggest a known one.
struct ExpressionError : std::runtime_error {
  ExpressionError(std::size_t offset, const std::string& message, std::string unknown = "")
      : std::runtime_error(message), offset(offset), unknown(std::move(unknown)) {}
  std::size_t offset;
  std::string unknown;
};

/// The names an expression may use, each bound to a slot of the array evaluation reads.
class Names {
 public:
  /// Binds `name` to the next slot and returns it.
  int add(const std::string& name);
  /// The slot of `name`, or -1.
  int slot(std::string_view name) const;
  const std::vector<std::string>& all() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> slots_;  ///< a scene may declare thousands
};

/// True for the names of the functions above (which parameters may not take).
bool is_function_name(std::string_view name);
/// Their names, for suggesting one.
std::vector<std::string> function_names();

class Expression {
 public:
  /// A constant expression.
  explicit Expression(double value = 0);
  /// Parses `text` (without the leading '='). Throws ExpressionError: a syntax error,
  /// an unknown name or function, a wrong argument count, nesting deeper than 256.
  static Expression compile(std::string_view text, const Names& names);

  /// The value with variable slot k holding slots[k].
  double evaluate(const double* slots) const;
  /// True when the value depends on slot `k`.
  bool uses(int k) const;
  bool is_constant() const { return program_.size() == 1 && program_[0].op == Op::Constant; }

 private:
  enum class Op {
    Constant,
    Variable,
    Negate,
    Square,
    Add,
    Subtract,
    Multiply,
    Divide,
    Power,
    Call
  };
  struct Step {
    Op op;
    double value = 0;                             // Constant
    int slot = 0;                                 // Variable; argument count for Call
    double (*function)(const double*) = nullptr;  // Call
  };
  friend class Parser;
  static constexpr int kMaxDepth = 512;  // enough for any text the nesting limit lets through
  std::vector<Step> program_;
  int depth_ = 1;  // the evaluation stack's largest size
};

}  // namespace quatray::expr
