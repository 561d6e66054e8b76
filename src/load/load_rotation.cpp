// Reading a rotation: the forms a "rotate" (a node's, a key's, a copy's) may take, one
// mapping or a list composed in order, each form's numbers possibly expressions of t.
#include <array>

#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {

/// The parts of one rotation mapping, as written.
struct RotationForm {
  std::optional<Vec3> axis;
  SourceLoc axis_loc;
  std::optional<double> angle_degrees;
  std::optional<Quat> quaternion;
  SourceLoc quaternion_loc;
  std::optional<Vec3> euler_degrees;
  std::optional<EulerOrder> order;
  std::optional<Mat3> matrix;
  SourceLoc matrix_loc;
  std::vector<std::string> forms;  ///< the forms named, in file order
  bool complete = true;            ///< false when a part failed to read
  /// Where a node's own rotate is read, the expressions of t of each part (quaternion:
  /// as a list, or w, x, y, z as keys).
  TimeCapture axis_t, angle_t, quaternion_t, euler_t, matrix_t, wxyz_t[4];
  bool quaternion_as_keys = false;
};

std::optional<Quat> read_quaternion_value(Context& cx, const Phrase& what, RotationForm& f,
                                          bool times) {
  if (cx.in.at_mapping()) {
    f.quaternion_as_keys = true;
    std::optional<double> c[4];
    bool given[4] = {};     // even when bad (reported): one error, not two
    bool misspelt = false;  // an unknown key (reported) is likely the one missing
    const char* names[4] = {"w", "x", "y", "z"};
    const SourceLoc at = cx.in.loc();
    cx.in.mapping(what, [&](const std::string& key, SourceLoc loc) {
      for (int i = 0; i < 4; ++i)
        if (key == names[i]) {
          given[i] = true;
          return void(c[i] = cx.in.timed(times ? &f.wxyz_t[i] : nullptr, [&] {
            return cx.in.number(in_quotes(key) + " in " + what);
          }));
        }
      misspelt = true;
      cx.in.unknown_key(key, loc, what, {"w", "x", "y", "z"});
    });
    for (int i = 0; i < 4; ++i)
      if (!given[i] && !misspelt) {
        cx.diag.error(at, what + " needs all of w, x, y and z (" + names[i] + " is missing)");
        return std::nullopt;
      }
    for (int i = 0; i < 4; ++i)
      if (!c[i]) return std::nullopt;
    return quat_wxyz(*c[0], *c[1], *c[2], *c[3]);
  }
  auto v = cx.in.timed(times ? &f.quaternion_t : nullptr,
                       [&] { return cx.in.numbers(what, 4, "[w, x, y, z]"); });
  if (!v) return std::nullopt;
  return quat_wxyz((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
}

std::optional<Mat3> read_matrix_value(Context& cx, const Phrase& what) {
  std::array<std::array<double, 3>, 3> rows{};
  bool ok = true;
  std::size_t count = 0;
  const SourceLoc at = cx.in.loc();
  if (!cx.in.sequence(what, [&](std::size_t r) {
        auto row = cx.in.numbers(what.element(r), 3);
        if (row && r < 3) std::copy(row->begin(), row->end(), rows[r].begin());
        ok = ok && row.has_value();
        count = r + 1;
      }))
    return std::nullopt;
  if (ok && count != 3) {
    cx.diag.error(at,
                  what + " must have 3 rows of 3 numbers, got " + std::to_string(count) + " rows");
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return mat3_from_rows(rows);
}

/// `key` names a node's own rotate in messages about its expressions of t ("" elsewhere:
/// time is not allowed).
RotationForm read_form_keys(Context& cx, const Phrase& where, const std::string& key_path) {
  RotationForm f;
  const bool times = !key_path.empty();
  auto part = [&](TimeCapture& c, const char* name, bool indexed) -> TimeCapture* {
    if (!times) return nullptr;
    c.key = key_path + "." + name;
    c.indexed = indexed;
    return &c;
  };
  for (int i = 0; i < 4; ++i) f.wxyz_t[i] = {key_path + ".quaternion." + "wxyz"[i], false, 0, {}};
  const std::vector<std::string> keys = {"axis", "angle", "quaternion", "euler", "order", "matrix"};
  auto read = [&](auto value) {
    if (!value) f.complete = false;
    return value;
  };
  cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "axis") {
      f.axis_loc = cx.in.loc();
      f.axis = read(cx.in.timed(part(f.axis_t, "axis", true), [&] { return cx.in.vec3(what); }));
      f.forms.push_back("axis");
    } else if (key == "angle") {
      f.angle_degrees =
          read(cx.in.timed(part(f.angle_t, "angle", false), [&] { return cx.in.number(what); }));
    } else if (key == "quaternion") {
      f.quaternion_loc = cx.in.loc();
      part(f.quaternion_t, "quaternion", true);
      f.quaternion = read(read_quaternion_value(cx, what, f, times));
      f.forms.push_back("quaternion");
    } else if (key == "euler") {
      f.euler_degrees =
          read(cx.in.timed(part(f.euler_t, "euler", true), [&] { return cx.in.vec3(what); }));
      f.forms.push_back("euler");
    } else if (key == "order") {
      if (auto name = read(cx.in.keyword(what, {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})))
        f.order = euler_order_from_name(*name);
    } else if (key == "matrix") {
      f.matrix_loc = cx.in.loc();
      f.matrix = read(cx.in.timed(part(f.matrix_t, "matrix", true),
                                  [&] { return read_matrix_value(cx, what); }));
      f.forms.push_back("matrix");
    } else {
      f.complete = false;
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  return f;
}

/// The rotation a form gives at t = 0. A form whose numbers are expressions of t is
/// checked at each drawn moment instead (scene/moment.cpp): a zero axis at t = 0 is fine
/// when the moment drawn is another, so such a form never fails here for its value.
std::optional<Quat> quaternion_of(Context& cx, const RotationForm& f, SourceLoc at,
                                  const Phrase& where, bool animated) {
  if (f.forms.empty()) {
    // After an unknown key (a misspelt form, already reported) this would say it again.
    if (f.complete)
      cx.diag.error(at, where + " needs one of axis + angle, quaternion, euler or matrix");
    return std::nullopt;
  }
  if (f.forms.size() > 1) {
    cx.diag.error(at, where + " gives both " + f.forms[0] + " and " + f.forms[1] +
                          "; to compose rotations write a list [first, second]");
    return std::nullopt;
  }
  const std::string& form = f.forms[0];
  if (form != "axis" && f.angle_degrees)
    cx.diag.error(at, where + ": \"angle\" goes with \"axis\"");
  if (form != "euler" && f.order) cx.diag.error(at, where + ": \"order\" goes with \"euler\"");
  if (form == "axis" && !f.angle_degrees && f.complete)
    cx.diag.error(at, where + " gives an axis but no \"angle\" (degrees)");
  if (!f.complete) return std::nullopt;
  if (form == "axis") {
    if (!f.angle_degrees) return std::nullopt;
    if (is_zero(*f.axis)) {
      if (animated) return Quat(1, 0, 0, 0);
      cx.diag.error(f.axis_loc, "rotation axis in " + where + " is zero");
      return std::nullopt;
    }
    return quat_from_axis_angle(*f.axis, radians_from_degrees(*f.angle_degrees));
  }
  if (form == "quaternion") {
    if (is_zero(*f.quaternion)) {
      if (animated) return Quat(1, 0, 0, 0);
      cx.diag.error(f.quaternion_loc, "quaternion in " + where + " is zero");
      return std::nullopt;
    }
    return unit_quaternion(*f.quaternion);
  }
  if (form == "euler")
    return quat_from_euler(glm::radians(*f.euler_degrees), f.order.value_or(EulerOrder::XYZ));
  if (auto problem = rotation_matrix_problem(*f.matrix)) {
    if (animated) return Quat(1, 0, 0, 0);
    cx.diag.error(f.matrix_loc, "matrix in " + where + " is not a rotation: " +
                                    std::string(*problem) + " (within 1e-4)");
    return std::nullopt;
  }
  return quat_from_rotation_matrix(*f.matrix);
}

bool any_animated(const RotationForm& f) {
  for (const TimeCapture* c : {&f.axis_t, &f.angle_t, &f.quaternion_t, &f.euler_t, &f.matrix_t,
                               &f.wxyz_t[0], &f.wxyz_t[1], &f.wxyz_t[2], &f.wxyz_t[3]})
    if (!c->animated.empty()) return true;
  return false;
}

/// One complete form as a RotationStep: its numbers, each with its expression of t.
RotationStep step_of(const RotationForm& f, const std::string& key, SourceLoc at) {
  RotationStep step;
  step.key = key;
  step.loc = at;
  auto add = [&](double v, const TimeCapture& c, int index) {
    step.numbers.push_back({v, c.expression_at(index)});
  };
  const std::string& form = f.forms[0];
  if (form == "axis") {
    step.form = RotationStep::Form::AxisAngle;
    for (int i = 0; i < 3; ++i) add((*f.axis)[i], f.axis_t, i);
    add(*f.angle_degrees, f.angle_t, 0);
  } else if (form == "quaternion") {
    step.form = RotationStep::Form::Quaternion;
    const Quat& q = *f.quaternion;
    const double wxyz[4] = {q.w, q.x, q.y, q.z};
    for (int i = 0; i < 4; ++i)
      add(wxyz[i], f.quaternion_as_keys ? f.wxyz_t[i] : f.quaternion_t,
          f.quaternion_as_keys ? 0 : i);
  } else if (form == "euler") {
    step.form = RotationStep::Form::Euler;
    step.order = f.order.value_or(EulerOrder::XYZ);
    for (int i = 0; i < 3; ++i) add((*f.euler_degrees)[i], f.euler_t, i);
  } else {
    step.form = RotationStep::Form::Matrix;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) add((*f.matrix)[c][r], f.matrix_t, 3 * r + c);
  }
  return step;
}

}  // namespace

std::optional<Quat> read_rotation(Context& cx, const Phrase& where, std::optional<Vec3>* euler_xyz,
                                  RotationSteps* steps) {
  const SourceLoc at = cx.in.loc();
  if (cx.in.at_sequence()) {
    Quat composed(1, 0, 0, 0);
    bool ok = true;
    cx.in.sequence(where, [&](std::size_t i) {
      const std::string index = "[" + std::to_string(i) + "]";
      RotationSteps item{steps ? steps->key + index : "", {}, false};
      auto q = read_rotation(cx, where.element(i), nullptr, steps ? &item : nullptr);
      ok = ok && q.has_value();
      if (q) composed = then(composed, *q);
      if (steps) {
        steps->animated = steps->animated || item.animated;
        for (RotationStep& s : item.steps) steps->steps.push_back(std::move(s));
      }
    });
    if (!ok) return std::nullopt;
    return composed;
  }
  if (!cx.in.at_mapping()) {
    cx.in.wrong_type(
        where,
        "a rotation mapping ({axis, angle}, {quaternion}, {euler}, {matrix}) or a list of them");
    return std::nullopt;
  }
  const RotationForm form = read_form_keys(cx, where, steps ? steps->key : "");
  if (euler_xyz && form.euler_degrees && form.forms.size() == 1 &&
      form.order.value_or(EulerOrder::XYZ) == EulerOrder::XYZ)
    *euler_xyz = glm::radians(*form.euler_degrees);
  const bool animated = steps && any_animated(form);
  auto q = quaternion_of(cx, form, at, where, animated);
  if (q && steps) {
    steps->steps.push_back(step_of(form, steps->key, at));
    steps->animated = steps->animated || animated;
  }
  return q;
}

}  // namespace quatray::loading
