// Expressions: the scene format's grammar, functions and errors, evaluated from their
// compiled programs.
#include <catch2/catch.hpp>
#include <cmath>

#include "math/expression.hpp"

using quatray::expr::Expression;
using quatray::expr::ExpressionError;
using quatray::expr::Names;

namespace {

struct Bound {
  Names names;
  std::vector<double> slots;
  double eval(const std::string& text) const {
    return Expression::compile(text, names).evaluate(slots.data());
  }
};

Bound with_t_and_phi(double t, double phi) {
  Bound b;
  b.names.add("t");
  b.names.add("phi");
  b.slots = {t, phi};
  return b;
}

double eval(const std::string& text) {
  return with_t_and_phi(0, 0).eval(text);
}

std::string error_of(const std::string& text, std::size_t* offset = nullptr) {
  try {
    Expression::compile(text, with_t_and_phi(0, 0).names);
  } catch (const ExpressionError& e) {
    if (offset) *offset = e.offset;
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Numbers are read as YAML writes them", "[expression]") {
  CHECK(eval("2") == 2);
  CHECK(eval("-0.5") == -0.5);
  CHECK(eval(".5") == 0.5);
  CHECK(eval("1e3") == 1000);
  CHECK(eval("2.5E-2") == 0.025);
  CHECK(eval("3.") == 3);
  CHECK(eval("  1 +\t2  ") == 3);
}

TEST_CASE("Operators bind as the format says", "[expression]") {
  CHECK(eval("1 + 2 * 3") == 7);
  CHECK(eval("(1 + 2) * 3") == 9);
  CHECK(eval("8 / 4 / 2") == 1);  // left-associative
  CHECK(eval("7 - 2 - 1") == 4);
  CHECK(eval("-2^2") == -4);    // ^ binds tighter than unary minus
  CHECK(eval("2^-1") == 0.5);   // a unary minus may start an exponent
  CHECK(eval("2^3^2") == 512);  // right-associative
  CHECK(eval("-(2)^2") == -4);
  CHECK(eval("(-2)^2") == 4);
  CHECK(eval("2*-3") == -6);
  CHECK(eval("--1") == 1);
}

TEST_CASE("Functions in radians and in degrees", "[expression]") {
  CHECK(eval("sin(pi/2)") == Approx(1));
  CHECK(eval("cos(0)") == 1);
  CHECK(eval("atan2(1, 1)") == Approx(std::atan(1.0)));
  CHECK(eval("atan2d(1, -1)") == Approx(135));
  CHECK(eval("asind(1)") == Approx(90));
  CHECK(eval("acosd(0)") == Approx(90));
  CHECK(eval("atand(1)") == Approx(45));
  // Quarter turns are exact in degrees: no -0 or 6e-17 where a lecture expects 0.
  CHECK(eval("cosd(90)") == 0);
  CHECK_FALSE(std::signbit(eval("cosd(270)")));
  CHECK(eval("sind(-90)") == -1);
  CHECK(eval("sind(450)") == 1);
  CHECK(eval("cosd(180)") == -1);
  CHECK(eval("sind(30)") == Approx(0.5));
  CHECK(eval("tand(45)") == Approx(1));
  CHECK(eval("rad(180)") == Approx(M_PI));
  CHECK(eval("deg(pi)") == Approx(180));
  CHECK(eval("sqrt(16) + abs(-2) + exp(0) + log(exp(2))") == Approx(9));
  CHECK(eval("floor(-1.5)") == -2);
  CHECK(eval("ceil(-1.5)") == -1);
  CHECK(eval("round(2.5)") == 3);  // half away from zero
  CHECK(eval("round(-2.5)") == -3);
  CHECK(eval("min(1, 2) + max(1, 2)") == 3);
  CHECK(eval("clamp(5, 0, 1)") == 1);
  CHECK(eval("clamp(-5, 0, 1)") == 0);
  CHECK(eval("pow(2, 10)") == 1024);
  CHECK(eval("lerp(10, 20, 1.5)") == 25);  // u is not clamped
  CHECK(eval("smoothstep(0.5)") == 0.5);
  CHECK(eval("smoothstep(0.25)") == Approx(3 * 0.0625 - 2 * 0.015625));
  CHECK(eval("smoothstep(2)") == 1);
  CHECK(eval("smoothstep(-1)") == 0);
}

TEST_CASE("Variables are read from their slots at every evaluation", "[expression]") {
  Names names;
  const int t = names.add("t");
  const int phi = names.add("phi");
  const Expression e = Expression::compile("2*cosd(90*t) + phi", names);
  CHECK(e.uses(t));
  CHECK(e.uses(phi));
  CHECK_FALSE(e.is_constant());
  double slots[2] = {0, 1};
  CHECK(e.evaluate(slots) == 3);
  slots[0] = 1;
  CHECK(e.evaluate(slots) == 1);
  slots[1] = 10;
  CHECK(e.evaluate(slots) == 10);
  // Squares (compiled as a product) and other powers of a variable.
  const Expression squares = Expression::compile("(t + 1)^2 - t^3 + 2^t", names);
  slots[0] = 3;
  CHECK(squares.evaluate(slots) == 16 - 27 + 8);
  CHECK(Expression::compile("-t^2", names).evaluate(slots) == -9);
  CHECK(Expression::compile("t^2^0.5", names).evaluate(slots) == Approx(std::pow(3, std::sqrt(2))));
  // Degrees reduced to a turn stay exact at whole quarter turns of any size.
  CHECK(Expression::compile("cosd(90 * t)", names).evaluate(slots) == 0);
  slots[0] = -1e6;
  CHECK(Expression::compile("sind(90 * t)", names).evaluate(slots) == 0);
  slots[0] = 0.5;
  CHECK(Expression::compile("sind(2000 + t)", names).evaluate(slots) ==
        Approx(std::sin(200.5 * M_PI / 180)));
  const Expression only_phi = Expression::compile("2*phi", names);
  CHECK_FALSE(only_phi.uses(t));
}

TEST_CASE("An expression of constants is folded when compiled", "[expression]") {
  const Expression e = Expression::compile("2*pi + sind(90)", Names{});
  CHECK(e.is_constant());
  CHECK(e.evaluate(nullptr) == Approx(2 * M_PI + 1));
}

TEST_CASE("Bad expressions say what and where", "[expression][errors]") {
  std::size_t at = 0;
  CHECK(error_of("2*tt", &at) == "unknown name tt");
  CHECK(at == 2);
  CHECK(error_of("sine(1)", &at) == "unknown function sine");
  CHECK(at == 0);
  CHECK(error_of("atan2(1)") == "atan2 takes 2 arguments, not 1");
  CHECK(error_of("sin(1, 2)") == "sin takes 1 argument, not 2");
  CHECK(error_of("1 +", &at) == "the expression ends where a value was expected");
  CHECK(at == 3);
  CHECK(error_of("(1 + 2", &at) == "expected a closing ')', found the end");
  CHECK(error_of("1 2", &at) == "unexpected '2'");
  CHECK(at == 2);
  CHECK(error_of("") == "an empty expression");
  CHECK(error_of("2 ** 3") == "expected a value, found '*'");
  CHECK(error_of("sin") == "the function sin needs its arguments: sin(...)");
  CHECK(error_of(std::string(1000, '(') + "1" + std::string(1000, ')')).find("nested deeper") == 0);
  CHECK(error_of(std::string(1000, '-') + "1").find("nested deeper") == 0);
  CHECK(error_of("1,2") == "unexpected ','");
}

TEST_CASE("Function names are known", "[expression]") {
  CHECK(quatray::expr::is_function_name("smoothstep"));
  CHECK(quatray::expr::is_function_name("atan2d"));
  CHECK_FALSE(quatray::expr::is_function_name("phi"));
}
