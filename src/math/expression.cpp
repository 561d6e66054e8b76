#include "math/expression.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace quatray::expr {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Degrees reduced to [0, 360), so that the trigonometry in degrees is exact at the
/// quarter turns a lecture uses (cosd(90) is 0, not 6e-17, and cosd(270) prints as 0,
/// not -0) and accurate for large angles.
double reduced_degrees(double d) {
  if (d >= 0 && d < 360) return d;
  // Not fmod, which costs as much as the sine: exact for whole degrees (so 450 is 90),
  // within an ulp of d otherwise, which d's own rounding already is.
  const double r = d - 360.0 * std::floor(d / 360.0);
  return r >= 360.0 ? 0.0 : r;
}
double sind(double d) {
  const double r = reduced_degrees(d);
  if (r == 0 || r == 180) return 0;
  if (r == 90) return 1;
  if (r == 270) return -1;
  return std::sin(r * (kPi / 180));
}
double cosd(double d) {
  return sind(d + 90);
}

using Function = double (*)(const double*);
struct FunctionInfo {
  const char* name;
  int arity;
  Function function;
};

// clang-format off
const FunctionInfo kFunctions[] = {
    {"sin", 1, [](const double* a) { return std::sin(a[0]); }},
    {"cos", 1, [](const double* a) { return std::cos(a[0]); }},
    {"tan", 1, [](const double* a) { return std::tan(a[0]); }},
    {"asin", 1, [](const double* a) { return std::asin(a[0]); }},
    {"acos", 1, [](const double* a) { return std::acos(a[0]); }},
    {"atan", 1, [](const double* a) { return std::atan(a[0]); }},
    {"atan2", 2, [](const double* a) { return std::atan2(a[0], a[1]); }},
    {"sind", 1, [](const double* a) { return sind(a[0]); }},
    {"cosd", 1, [](const double* a) { return cosd(a[0]); }},
    {"tand", 1, [](const double* a) { return sind(a[0]) / cosd(a[0]); }},
    {"asind", 1, [](const double* a) { return std::asin(a[0]) * (180 / kPi); }},
    {"acosd", 1, [](const double* a) { return std::acos(a[0]) * (180 / kPi); }},
    {"atand", 1, [](const double* a) { return std::atan(a[0]) * (180 / kPi); }},
    {"atan2d", 2, [](const double* a) { return std::atan2(a[0], a[1]) * (180 / kPi); }},
    {"rad", 1, [](const double* a) { return a[0] * (kPi / 180); }},
    {"deg", 1, [](const double* a) { return a[0] * (180 / kPi); }},
    {"sqrt", 1, [](const double* a) { return std::sqrt(a[0]); }},
    {"abs", 1, [](const double* a) { return std::fabs(a[0]); }},
    {"exp", 1, [](const double* a) { return std::exp(a[0]); }},
    {"log", 1, [](const double* a) { return std::log(a[0]); }},
    {"floor", 1, [](const double* a) { return std::floor(a[0]); }},
    {"ceil", 1, [](const double* a) { return std::ceil(a[0]); }},
    {"round", 1, [](const double* a) { return std::round(a[0]); }},  // half away from zero
    {"min", 2, [](const double* a) { return std::min(a[0], a[1]); }},
    {"max", 2, [](const double* a) { return std::max(a[0], a[1]); }},
    {"clamp", 3, [](const double* a) { return std::min(std::max(a[0], a[1]), a[2]); }},
    {"pow", 2, [](const double* a) { return std::pow(a[0], a[1]); }},
    {"lerp", 3, [](const double* a) { return a[0] + (a[1] - a[0]) * a[2]; }},
    {"smoothstep", 1, [](const double* a) {
       const double u = std::min(std::max(a[0], 0.0), 1.0);
       return u * u * (3 - 2 * u); }},
};
// clang-format on

const FunctionInfo* find_function(std::string_view name) {
  for (const FunctionInfo& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

}  // namespace

int Names::add(const std::string& name) {
  names_.push_back(name);
  const int slot = static_cast<int>(names_.size()) - 1;
  slots_.emplace(name, slot);  // the first binding of a name wins, as a scan would find
  return slot;
}

int Names::slot(std::string_view name) const {
  const auto found = slots_.find(std::string(name));
  return found == slots_.end() ? -1 : found->second;
}

bool is_function_name(std::string_view name) {
  return find_function(name) != nullptr;
}

std::vector<std::string> function_names() {
  std::vector<std::string> names;
  for (const FunctionInfo& f : kFunctions) names.emplace_back(f.name);
  return names;
}

/// Recursive descent over the grammar, lowest precedence first:
///   sum     := product (('+' | '-') product)*
///   product := unary (('*' | '/') unary)*
///   unary   := ('-' | '+') unary | power
///   power   := primary ('^' unary)?        (so -2^2 = -(2^2), 2^-1 and 2^3^2 = 2^(3^2))
///   primary := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
class Parser {
 public:
  Parser(std::string_view text, const Names& names) : text_(text), names_(names) {}

  Expression parse() {
    skip_spaces();
    if (at_end()) throw ExpressionError(pos_, "an empty expression");
    sum();
    if (!at_end()) throw ExpressionError(pos_, "unexpected " + describe_here());
    return std::move(out_);
  }

 private:
  using Op = Expression::Op;

  void sum() {
    // Parentheses and calls nest by recursion: bounded, so no text can exhaust the stack.
    if (++nesting_ > kMaxNesting)
      throw ExpressionError(pos_, "nested deeper than " + std::to_string(kMaxNesting));
    product();
    while (peek() == '+' || peek() == '-') {
      const Op op = take() == '+' ? Op::Add : Op::Subtract;
      product();
      emit({op}, -1);
    }
    --nesting_;
  }
  void product() {
    unary();
    while (peek() == '*' || peek() == '/') {
      const Op op = take() == '*' ? Op::Multiply : Op::Divide;
      unary();
      emit({op}, -1);
    }
  }
  void unary() {
    if (++nesting_ > kMaxNesting)
      throw ExpressionError(pos_, "nested deeper than " + std::to_string(kMaxNesting));
    struct Leave {
      int& n;
      ~Leave() { --n; }
    } leave{nesting_};
    if (peek() == '-') {
      take();
      unary();
      emit({Op::Negate}, 0);
    } else if (peek() == '+') {
      take();
      unary();
    } else {
      power();
    }
  }
  void power() {
    primary();
    if (peek() == '^') {
      take();
      unary();
      // x^2 as x*x: the same correctly rounded value, without pow's cost (most of an
      // expression's time where it squares).
      if (out_.program_.back().op == Op::Constant && out_.program_.back().value == 2) {
        out_.program_.pop_back();
        depth_ -= 1;
        return emit({Op::Square}, 0);
      }
      emit({Op::Power}, -1);
    }
  }
  void primary() {
    const char c = peek();
    if (is_digit(c) || (c == '.' && is_digit(peek_at(1)))) return number();
    if (is_name_start(c)) return name();
    if (c == '(') {
      take();
      sum();
      expect(')', "a closing ')'");
      return;
    }
    throw ExpressionError(pos_, at_end() ? "the expression ends where a value was expected"
                                         : "expected a value, found " + describe_here());
  }
  void number() {
    const std::size_t start = pos_;
    while (is_digit(raw())) ++pos_;
    if (raw() == '.') {
      ++pos_;
      while (is_digit(raw())) ++pos_;
    }
    if (raw() == 'e' || raw() == 'E') {
      std::size_t p = pos_ + 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
      if (p < text_.size() && is_digit(text_[p])) {
        pos_ = p;
        while (is_digit(raw())) ++pos_;
      }
    }
    const std::string digits(text_.substr(start, pos_ - start));
    emit({Op::Constant, std::strtod(digits.c_str(), nullptr)}, 1);
    skip_spaces();
  }
  void name() {
    const std::size_t start = pos_;
    while (is_name_char(raw())) ++pos_;
    const std::string_view word = text_.substr(start, pos_ - start);
    skip_spaces();
    if (peek() == '(') return call(word, start);
    if (is_function_name(word))
      throw ExpressionError(start, "the function " + std::string(word) +
                                       " needs its arguments: " + std::string(word) + "(...)");
    if (word == "pi") return emit({Op::Constant, kPi}, 1);
    const int slot = names_.slot(word);
    if (slot < 0)
      throw ExpressionError(start, "unknown name " + std::string(word), std::string(word));
    Expression::Step step{Op::Variable};
    step.slot = slot;
    emit(step, 1);
  }
  void call(std::string_view word, std::size_t start) {
    const FunctionInfo* f = find_function(word);
    if (!f)
      throw ExpressionError(start, "unknown function " + std::string(word), std::string(word));
    take();  // '('
    int count = 0;
    if (peek() != ')') {
      do {
        sum();
        ++count;
      } while (peek() == ',' && take());
    }
    expect(')', "',' or ')' in the call of " + std::string(word));
    if (count != f->arity)
      throw ExpressionError(start, std::string(word) + " takes " + std::to_string(f->arity) +
                                       (f->arity == 1 ? " argument" : " arguments") + ", not " +
                                       std::to_string(count));
    Expression::Step step{Op::Call};
    step.slot = count;
    step.function = f->function;
    emit(step, 1 - count);
  }

  void emit(const Expression::Step& step, int stack_change) {
    out_.program_.push_back(step);
    depth_ += stack_change;
    out_.depth_ = std::max(out_.depth_, depth_);
  }
  void expect(char c, const std::string& what) {
    if (peek() != c) throw ExpressionError(pos_, "expected " + what + ", found " + describe_here());
    take();
  }
  std::string describe_here() const {
    if (at_end()) return "the end";
    return std::string("'") + text_[pos_] + "'";
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char raw() const { return at_end() ? '\0' : text_[pos_]; }
  char peek() const { return raw(); }
  char peek_at(std::size_t k) const { return pos_ + k < text_.size() ? text_[pos_ + k] : '\0'; }
  char take() {
    const char c = text_[pos_++];
    skip_spaces();
    return c;
  }
  void skip_spaces() {
    while (!at_end() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }

  std::string_view text_;
  const Names& names_;
  static constexpr int kMaxNesting = 256;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int nesting_ = 0;
  Expression out_{0};
};

Expression::Expression(double value) : program_{{Op::Constant, value}} {}

Expression Expression::compile(std::string_view text, const Names& names) {
  Expression e = Parser(text, names).parse();
  if (e.depth_ > kMaxDepth)
    throw ExpressionError(
        0, "too many values pending at once (more than " + std::to_string(kMaxDepth) + ")");
  e.program_.erase(e.program_.begin());  // the placeholder constant of Expression{0}
  const bool constant = std::none_of(e.program_.begin(), e.program_.end(),
                                     [](const Step& s) { return s.op == Op::Variable; });
  if (constant) return Expression(e.evaluate(nullptr));
  return e;
}

double Expression::evaluate(const double* slots) const {
  double stack[kMaxDepth];  // compile() refuses programs that would need more
  stack[0] = 0;             // a compiled program always leaves its value here; this tells GCC so
  int top = 0;
  for (const Step& s : program_) {
    switch (s.op) {
      case Op::Constant:
        stack[top++] = s.value;
        break;
      case Op::Variable:
        stack[top++] = slots[s.slot];
        break;
      case Op::Negate:
        stack[top - 1] = -stack[top - 1];
        break;
      case Op::Square:
        stack[top - 1] *= stack[top - 1];
        break;
      case Op::Add:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Op::Subtract:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Op::Multiply:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Op::Divide:
        --top;
        stack[top - 1] /= stack[top];
        break;
      case Op::Power:
        --top;
        stack[top - 1] = std::pow(stack[top - 1], stack[top]);
        break;
      case Op::Call:
        top -= s.slot;
        stack[top] = s.function(stack + top);
        ++top;
        break;
    }
  }
  return stack[0];
}

bool Expression::uses(int k) const {
  return std::any_of(program_.begin(), program_.end(),
                     [k](const Step& s) { return s.op == Op::Variable && s.slot == k; });
}

}  // namespace quatray::expr
