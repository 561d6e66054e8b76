// Label values: templates parsed once ({EXPR}, {EXPR:.Nf}, node queries, {{ and }}),
// filled in at the moment drawn with the numbers explain prints, and their errors
// (explain and animate on them: tests/cli/test_cli_label_values.cpp).
#include <cmath>
#include <random>

#include "label_scenes.hpp"
#include "label_support.hpp"
#include "loader_support.hpp"
#include "overlay/labels.hpp"
#include "scene/label_text.hpp"

using namespace quatray;
using namespace quatray::test::label_values;

namespace {

std::string text_of(const std::string& text, double time = 0) {
  const Scene s = with_labels("  - {text: \"" + text + "\", at: [0, 0]}\n");
  return texts_at(s, time).front();
}

/// What parsing `text` throws (the scene's names, no parameters; nodes "arm" and "arm:2").
LabelTemplateError template_error(const std::string& text) {
  const NodeLookup lookup = [](const std::string& name) -> std::optional<NodeRef> {
    if (name == "arm") return NodeRef{0};
    if (name == "arm:2") return NodeRef{1};
    return std::nullopt;
  };
  try {
    parse_label_template(text, expression_names({}), lookup);
  } catch (const LabelTemplateError& e) {
    return e;
  }
  FAIL("no error for " << text);
  return LabelTemplateError(0, "");
}

}  // namespace

TEST_CASE("A label template splits into literals and values", "[labels]") {
  const NodeLookup lookup = [](const std::string& name) -> std::optional<NodeRef> {
    if (name == "arm") return NodeRef{0};
    if (name == "a:b") return NodeRef{1};
    return std::nullopt;
  };
  const expr::Names names = expression_names({});
  const LabelTemplate t = parse_label_template(
      "φ = {{ {t} }} {t:.0f} {2*t:.6f} {q(arm):.2f}{ euler( a:b , ZYX ):.1f}{angle(a:b)}", names,
      lookup);
  REQUIRE(t.pieces.size() == 10);
  CHECK(t.pieces[0].literal == "φ = { ");
  CHECK(t.pieces[1].is_value);
  CHECK(t.pieces[1].query == LabelQuery::None);
  CHECK(t.pieces[1].decimals == 3);  // the default
  CHECK(t.pieces[1].source == "{t}");
  CHECK(t.pieces[2].literal == " } ");
  CHECK(t.pieces[3].decimals == 0);
  CHECK(t.pieces[5].decimals == 6);
  const double slots[] = {1.5, 36, 24};
  CHECK(t.pieces[5].expression.evaluate(slots) == 3.0);
  CHECK(t.pieces[7].query == LabelQuery::Q);
  CHECK(t.pieces[7].node == 0);
  CHECK(t.pieces[7].decimals == 2);
  CHECK(t.pieces[8].query == LabelQuery::Euler);  // spaces around, ':' in the node's name
  CHECK(t.pieces[8].node == 1);
  CHECK(t.pieces[8].order == EulerOrder::ZYX);
  CHECK(t.pieces[8].decimals == 1);
  CHECK(t.pieces[9].query == LabelQuery::Angle);
  CHECK(t.pieces[9].node == 1);
  CHECK_FALSE(parse_label_template("no values {{here}}", names, lookup).has_values());
  CHECK(parse_label_template("", names, lookup).pieces.empty());
}

TEST_CASE("Template errors name the piece and where it starts", "[labels][errors]") {
  struct Case {
    const char* text;
    std::size_t offset;
    const char* message;
    const char* hint;
  };
  const Case cases[] = {
      {"ab {t", 3, "unclosed { in \"{t\"", "write {{ for a literal brace"},
      {"a {t {t}", 2, "unclosed { in \"{t \"", "write {{ for a literal brace"},
      {"a } b", 2, "a } that closes no { in \"a }\"", "write }} for a literal brace"},
      {"x {t:.2g}", 2, "bad format \".2g\" in {t:.2g}", "write .Nf for N decimals, N from 0 to 17"},
      {"{t:.18f}", 0, "bad format \".18f\" in {t:.18f}",
       "write .Nf for N decimals, N from 0 to 17"},
      {"{t:}", 0, "bad format \"\" in {t:}", "write .Nf for N decimals, N from 0 to 17"},
      {"é{}", 2, "an empty value {}", "write {{ and }} for literal braces"},
      {"{q(ar)}", 0, "unknown node \"ar\" in {q(ar)}", ""},
      {"{q()}", 0, "q needs a node in {q()}", "e.g. {q(arm)}"},
      {"{q(arm}", 0, "no ) closes q( in {q(arm}", ""},
      {"{euler(arm)}", 0, "euler needs a node and an order in {euler(arm)}",
       "e.g. euler(arm, XYZ); the orders are XYZ, XZY, YXZ, YZX, ZXY and ZYX"},
      {"{euler(arm, XYW)}", 0, "euler needs a node and an order in {euler(arm, XYW)}",
       "e.g. euler(arm, XYZ); the orders are XYZ, XZY, YXZ, YZX, ZXY and ZYX"},
      {"{angle(arm)*2}", 0, "angle(NODE) cannot be part of an expression, in {angle(arm)*2}",
       "write it as a value of its own, {angle(NODE)}"},
      {"{2*angle(arm)}", 0, "angle(NODE) cannot be part of an expression, in {2*angle(arm)}",
       "write it as a value of its own, {angle(NODE)}"},
      {"{2*}", 0, "the expression ends where a value was expected in {2*}", ""},
      {"{quat(arm)}", 0, "unknown function quat in {quat(arm)}",
       "the node queries are q, local_q, angle, axis, euler, matrix and pos"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const LabelTemplateError e = template_error(c.text);
    CHECK(e.offset == c.offset);
    CHECK(std::string(e.what()) == c.message);
    CHECK(e.hint == c.hint);
  }
  CHECK(template_error("{q( ar )}").unknown_node == "ar");
  CHECK(template_error("{2*tt}").unknown_name == "tt");
  CHECK(template_error("{2*tt}").unknown_node.empty());
}

TEST_CASE("Template errors are scene errors at the label's text", "[labels][errors]") {
  const auto first = [](const std::string& labels) {
    return test::first_error(kScene + "labels:\n" + labels);
  };
  const std::string at = "test.yaml:" + std::to_string(kLabelsLine + 1) + ":12: error: ";
  CHECK(first("  - {text: \"q = {q(chlid)}\", at: [0, 0]}\n") ==
        at + "unknown node \"chlid\" in {q(chlid)} in \"text\" of labels[0] (did you mean "
             "\"child\"?)");
  CHECK(first("  - {text: \"t = {t:.2f\", at: [0, 0]}\n") ==
        at + "unclosed { in \"{t:.2f\" in \"text\" of labels[0] (write {{ for a literal brace)");
  CHECK(first("  - {text: \"{frme}\", at: [0, 0]}\n") ==
        at + "unknown name frme in {frme} in \"text\" of labels[0] (did you mean \"frame\"?)");
  // A vector parameter is declared, but is no number: said so, rather than "unknown".
  CHECK(test::first_error("params: {ax: [1, 2, 3]}\ncamera: {}\nnodes: []\nlabels:\n"
                          "  - {text: \"{ax}\", at: [0, 0]}\n") ==
        "test.yaml:5:12: error: unknown name ax in {ax} in \"text\" of labels[0] (parameter "
        "\"ax\" is a vector, and an expression takes numbers)");
  CHECK(first("  - {text: \"{t:3}\", at: [0, 0]}\n") ==
        at + "bad format \"3\" in {t:3} in \"text\" of labels[0] (write .Nf for N decimals, N "
             "from 0 to 17)");
  // A copy past the last, or of a node without copies, is an unknown node.
  CHECK(first("  - {text: \"{pos(boxes[3])}\", at: [0, 0]}\n") ==
        at + "unknown node \"boxes[3]\" in {pos(boxes[3])} in \"text\" of labels[0] (\"boxes\" "
             "has 3 copies, boxes[0] to boxes[2])");
  CHECK(first("  - {text: \"{pos(child[0])}\", at: [0, 0]}\n") ==
        at + "unknown node \"child[0]\" in {pos(child[0])} in \"text\" of labels[0] (\"child\" "
             "has no copies)");
  // Every label's problem at once.
  const auto errors = test::errors_of(kScene +
                                      "labels:\n"
                                      "  - {text: \"{t\", at: [0, 0]}\n"
                                      "  - {text: \"}\", at: [0, 0]}\n");
  CHECK(errors.size() == 2);
}

TEST_CASE("Numbers: fixed decimals, ASCII minus, no negative zero", "[labels]") {
  CHECK(fixed(1.5, 2) == "1.50");
  CHECK(fixed(-2.25, 1) == "-2.2");  // printf's rounding of the double nearest -2.25
  CHECK(fixed(-0.0004, 3) == "0.000");
  CHECK(fixed(-0.0, 3) == "0.000");
  CHECK(fixed(-0.0006, 3) == "-0.001");
  CHECK(fixed(-7, 0) == "-7");
  CHECK(fixed(123456.5, 0).size() == 6);
  CHECK(fixed(1e300, 17).size() == 301 + 1 + 17);  // no buffer overflows
  CHECK(fixed(1.0 / 3.0, 17) == "0.33333333333333331");
}

TEST_CASE("Expression values at the moment drawn", "[labels]") {
  CHECK(text_of("t = {t:.2f}", 1.5) == "t = 1.50");
  CHECK(text_of("frame {frame:.0f} of {fps:.0f}", 1.5) == "frame 36 of 24");
  CHECK(text_of("{sind(30):.6f} {-2^2:.0f} {pi:.5f}") == "0.500000 -4 3.14159");
  CHECK(text_of("{{t}} = {t:.1f}, }}", 2) == "{t} = 2.0, }");
  CHECK(text_of("{-t:.1f}", 0) == "0.0");
  // Without braces a text is as written, byte for byte.
  const std::string plain = "<i>q</i><sub>2</sub> ≠ \\\"[1, 2]\\\"";
  CHECK(text_of(plain) == "<i>q</i><sub>2</sub> ≠ \"[1, 2]\"");
}

TEST_CASE("matrix() prints three rows [a, b, c], unpadded, and -0 prints as 0", "[labels]") {
  CHECK(text_of("{matrix(turned):.2f}") ==
        "[0.00, -1.00, 0.00]\n"
        "[1.00, 0.00, 0.00]\n"
        "[0.00, 0.00, 1.00]");
  CHECK(text_of("{matrix(parent):.0f}") == "[1, 0, 0]\n[0, 0, -1]\n[0, 1, 0]");
  CHECK(text_of("{matrix(child):.1f}") == "[0.0, 0.0, 1.0]\n[1.0, 0.0, 0.0]\n[0.0, 1.0, 0.0]");
  CHECK(text_of("{q(turned):.3f} {axis(turned):.1f} {angle(turned):.0f}") ==
        "[0.707, 0.000, 0.000, 0.707] [0.0, 0.0, 1.0] 90");
}

TEST_CASE("euler() inverts the scene format's Euler angles for every order", "[labels]") {
  // The child's world rotation, q_x(90°) q_y(90°), as XYZ and as ZYX angles.
  CHECK(text_of("{euler(child, XYZ):.6f}") == "[90.000000, 0.000000, 90.000000]");
  CHECK(text_of("{euler(child, ZYX):.6f}") == "[0.000000, 90.000000, 90.000000]");
  const Scene s = with_labels(
      "  - {text: \"{euler(child, XYZ):.17f} {euler(child, ZYX):.17f}\", "
      "at: [0, 0]}\n");
  const Quat world = pose(s, 0)[test::index_named(s, "child")].world_rotation;
  const std::vector<double> both = numbers_in(texts_at(s, 0).front());
  REQUIRE(both.size() == 6);
  for (int k = 0; k < 2; ++k) {
    const Vec3 degrees(both[3 * k], both[3 * k + 1], both[3 * k + 2]);
    const Vec3 radians(radians_from_degrees(degrees.x), radians_from_degrees(degrees.y),
                       radians_from_degrees(degrees.z));
    CHECK(test::same_rotation(quat_from_euler(radians, k ? EulerOrder::ZYX : EulerOrder::XYZ),
                              world, 1e-12));
  }
  // Round trips for random rotations, every order, and at gimbal lock.
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
                           EulerOrder::ZXY, EulerOrder::ZYX}) {
    INFO(euler_order_name(order));
    for (int i = 0; i < 200; ++i) {
      const Quat q = unit_quaternion(test::random_quat(rng));
      CHECK(test::same_rotation(quat_from_euler(euler_from_quat(q, order), order), q, 1e-9));
    }
    const std::string_view name = euler_order_name(order);
    const int middle = name[1] - 'X';
    for (double lock : {kPi / 2, -kPi / 2}) {
      Vec3 angles(angle(rng), angle(rng), angle(rng));
      angles[middle] = lock;
      const Quat q = quat_from_euler(angles, order);
      const Vec3 back = euler_from_quat(q, order);
      CHECK(back[middle] == Approx(lock));
      CHECK(test::same_rotation(quat_from_euler(back, order), q, 1e-9));
    }
    // Angles inside the ranges it returns come back as they were.
    Vec3 angles(angle(rng), angle(rng) / 2, angle(rng));
    std::swap(angles[1], angles[middle]);
    const Vec3 back = euler_from_quat(quat_from_euler(angles, order), order);
    CHECK(test::near(back, angles, 1e-9));
  }
}

TEST_CASE("Drawn labels show their values at the moment drawn", "[labels]") {
  const Scene valued = with_labels("  - {text: \"t = {t:.2f}\", at: [10, 10]}\n");
  const Scene literal = with_labels("  - {text: \"t = 1.50\", at: [10, 10]}\n");
  const auto flat = [] {
    return Image{320, 180, std::vector<glm::vec4>(320 * 180, glm::vec4(0.1f, 0.2f, 0.3f, 1))};
  };
  Image a = flat(), b = flat(), c = flat();
  test::draw_labels(valued, 1.5, a);
  test::draw_labels(literal, 0, b);
  test::draw_labels(valued, 0, c);
  CHECK(a.pixels == b.pixels);
  CHECK(a.pixels != c.pixels);
}
