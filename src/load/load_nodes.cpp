// Reading the node hierarchy and the rotation forms a node's "rotate" may take.
#include <cmath>
#include <unordered_map>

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

/// Reads with `capture` set when `times` is (a node's own rotate), else with time
/// not allowed.
template <typename Read>
auto timed(Context& cx, TimeCapture* capture, Read read) {
  TimeCapture* before = cx.in.capture(capture);
  auto value = read();
  cx.in.capture(before);
  return value;
}

std::optional<Quat> read_quaternion_value(Context& cx, const Phrase& what, RotationForm& f,
                                          bool times) {
  if (cx.in.at_mapping()) {
    f.quaternion_as_keys = true;
    std::optional<double> c[4];
    const char* names[4] = {"w", "x", "y", "z"};
    const SourceLoc at = cx.in.loc();
    cx.in.mapping(what, [&](const std::string& key, SourceLoc loc) {
      for (int i = 0; i < 4; ++i)
        if (key == names[i])
          return void(c[i] = timed(cx, times ? &f.wxyz_t[i] : nullptr,
                                   [&] { return cx.in.number(in_quotes(key) + " in " + what); }));
      cx.in.unknown_key(key, loc, what, {"w", "x", "y", "z"});
    });
    for (int i = 0; i < 4; ++i) {
      if (!c[i]) {
        cx.diag.error(at,
                      what + " needs all of w, x, y and z (" + names[i] + " is missing or wrong)");
        return std::nullopt;
      }
    }
    return quat_wxyz(*c[0], *c[1], *c[2], *c[3]);
  }
  auto v = timed(cx, times ? &f.quaternion_t : nullptr,
                 [&] { return cx.in.numbers(what + " [w, x, y, z]", 4); });
  if (!v) return std::nullopt;
  return quat_wxyz((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
}

std::optional<Mat3> read_matrix_value(Context& cx, const Phrase& what) {
  std::array<std::array<double, 3>, 3> rows{};
  bool ok = true;
  std::size_t count = 0;
  const SourceLoc at = cx.in.loc();
  if (!cx.in.sequence(what, [&](std::size_t r) {
        auto row = cx.in.numbers(what + " row " + std::to_string(r), 3);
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
  f.wxyz_t[0].key = key_path + ".quaternion.w", f.wxyz_t[1].key = key_path + ".quaternion.x";
  f.wxyz_t[2].key = key_path + ".quaternion.y", f.wxyz_t[3].key = key_path + ".quaternion.z";
  for (TimeCapture& c : f.wxyz_t) c.indexed = false;
  const std::vector<std::string> keys = {"axis", "angle", "quaternion", "euler", "order", "matrix"};
  auto read = [&](auto value) {
    if (!value) f.complete = false;
    return value;
  };
  cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "axis") {
      f.axis_loc = cx.in.loc();
      f.axis = read(timed(cx, part(f.axis_t, "axis", true), [&] { return cx.in.vec3(what); }));
      f.forms.push_back("axis");
    } else if (key == "angle") {
      f.angle_degrees =
          read(timed(cx, part(f.angle_t, "angle", false), [&] { return cx.in.number(what); }));
    } else if (key == "quaternion") {
      f.quaternion_loc = cx.in.loc();
      part(f.quaternion_t, "quaternion", true);
      f.quaternion = read(read_quaternion_value(cx, what, f, times));
      f.forms.push_back("quaternion");
    } else if (key == "euler") {
      f.euler_degrees =
          read(timed(cx, part(f.euler_t, "euler", true), [&] { return cx.in.vec3(what); }));
      f.forms.push_back("euler");
    } else if (key == "order") {
      if (auto name = read(cx.in.keyword(what, {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})))
        f.order = euler_order_from_name(*name);
    } else if (key == "matrix") {
      f.matrix_loc = cx.in.loc();
      f.matrix = read(
          timed(cx, part(f.matrix_t, "matrix", true), [&] { return read_matrix_value(cx, what); }));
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
      auto q = read_rotation(cx, where + index, nullptr, steps ? &item : nullptr);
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

namespace {

ExpressionChannels& channels_of(NodeDraft& draft) {
  if (!draft.channels) draft.channels.emplace();
  return *draft.channels;
}

void read_scale(Context& cx, Node& node, NodeDraft& draft, const std::string& path,
                const Phrase& what) {
  const SourceLoc at = cx.in.loc();
  std::optional<Vec3> scale;
  const bool uniform = !cx.in.at_sequence();
  TimeCapture times{path + ".scale", !uniform, 0, {}};
  {
    Capturing capturing(cx.in, times);
    if (!uniform) {
      scale = cx.in.vec3(what);
    } else if (auto s = cx.in.number(what)) {
      scale = Vec3(*s);
    }
  }
  if (!scale) return;
  if (!times.animated.empty()) {
    VectorExpressions& e = channels_of(draft).scale;
    for (int i = 0; i < 3; ++i) e[i] = times.expression_at(uniform ? 0 : i);
  }
  // A scale that is an expression of t may pass through 0 (a grow-in from nothing): at
  // such a moment the node is not drawn (accel/instances.cpp), as with keyed scales.
  if (times.animated.empty() && (scale->x == 0 || scale->y == 0 || scale->z == 0)) {
    cx.diag.error(at, what + " must not be zero in any axis");
    return;
  }
  node.parent_from_local.scale = *scale;
}

void read_node(Context& cx, int parent, const std::string& path);

/// Deeper hierarchies are surely mistakes, and would make paths (and messages) huge.
constexpr int kMaxNodeDepth = 64;

int depth_of(const Context& cx, int index) {
  int depth = 0;
  for (int n = index; n >= 0; n = cx.scene.nodes[n].parent) ++depth;
  return depth;
}

/// The node being read, as messages name it (its name is filled in once it is read).
const Phrase& this_node() {
  static const Phrase where = "node " + Phrase::node_name();
  return where;
}

/// `"key" in node NAME`: the same phrase for every node, so made once per key rather
/// than once per node (a scene may have a million nodes).
const Phrase& node_key_label(const std::string& key) {
  static std::unordered_map<std::string, Phrase> labels;
  auto found = labels.find(key);
  if (found == labels.end())
    found = labels.emplace(key, in_quotes(key) + " in " + this_node()).first;
  return found->second;
}

void read_node_key(Context& cx, int index, const std::string& path, const std::string& key,
                   SourceLoc key_loc) {
  const Phrase& where = this_node();
  const Phrase& what = node_key_label(key);
  Node& node = cx.scene.nodes[index];
  NodeDraft& draft = cx.node_drafts[index];
  if (key == "name") {
    draft.name_loc = cx.in.loc();
    if (auto v = cx.in.string(what)) node.name = *v, draft.named = true;
  } else if (key == "shape") {
    const SourceLoc at = cx.in.loc();
    if (auto v = cx.in.string(what)) draft.shape = {*v, at};
  } else if (key == "material") {
    const SourceLoc at = cx.in.loc();
    if (auto v = cx.in.string(what)) draft.material = {*v, at};
  } else if (key == "translate") {
    TimeCapture times{path + ".translate", true, 0, {}};
    std::optional<Vec3> v;
    {
      Capturing capturing(cx.in, times);
      v = cx.in.vec3(what);
    }
    if (v) node.parent_from_local.translation = *v;
    if (v && !times.animated.empty())
      for (int i = 0; i < 3; ++i) channels_of(draft).translate[i] = times.expression_at(i);
  } else if (key == "rotate") {
    static const Phrase rotate_where = "rotate of " + where;
    RotationSteps steps{path + ".rotate", {}, false};
    if (auto q = read_rotation(cx, rotate_where, nullptr, &steps)) {
      node.parent_from_local.rotation = *q;
      if (steps.animated) channels_of(draft).rotate = std::move(steps.steps);
    }
  } else if (key == "scale") {
    read_scale(cx, node, draft, path, what);
  } else if (key == "children") {
    cx.in.sequence(what, [&](std::size_t i) {
      if (depth_of(cx, index) >= kMaxNodeDepth) {
        cx.diag.error(cx.in.loc(), "nodes nested deeper than " + std::to_string(kMaxNodeDepth) +
                                       " levels (" + this_node() + "); flatten the hierarchy");
        cx.in.skip();
        return;
      }
      read_node(cx, index, path + ".children[" + std::to_string(i) + "]");
    });
  } else if (key == "animate") {
    if (auto m = read_motion(cx, "animate of " + where)) cx.scene.nodes[index].motion = *m;
  } else if (key == "scatter" || key == "instances") {
    if (draft.many_loc.line) {
      cx.diag.error(key_loc, where + " has both scatter and instances; give one");
      cx.in.skip();
      return;
    }
    draft.many_loc = key_loc;
    auto set = key == "scatter" ? read_scatter(cx, "scatter in " + where)
                                : read_instances(cx, "instances in " + where);
    if (set) {
      cx.scene.instance_sets.push_back(std::move(*set));
      cx.scene.nodes[index].instance_set = static_cast<int>(cx.scene.instance_sets.size() - 1);
    }
  } else if (key == "skin") {
    static const Phrase skin_where = "skin of " + where;
    read_skin(cx, draft, key_loc, skin_where);
  } else if (key == "import" || key == "animation" || key == "skin_method") {
    const SourceLoc at = cx.in.loc();
    if (auto v = cx.in.string(what))
      (key == "import"      ? draft.import
       : key == "animation" ? draft.animation
                            : draft.skin_method) = {*v, at};
  } else {
    cx.in.unknown_key(
        key, key_loc, where,
        {"name", "shape", "material", "translate", "rotate", "scale", "animate", "children",
         "scatter", "instances", "import", "animation", "skin", "skin_method"});
  }
}

/// A node's own expressions of t join its motion (made for them if it has none).
void attach_channels(Context& cx, int index) {
  NodeDraft& draft = cx.node_drafts[index];
  if (!draft.channels) return;
  Node& node = cx.scene.nodes[index];
  if (node.motion < 0) {
    cx.scene.motions.emplace_back();
    node.motion = static_cast<int>(cx.scene.motions.size() - 1);
  }
  cx.scene.motions[node.motion].expressions = std::move(draft.channels);
  draft.channels.reset();
}

void read_node(Context& cx, int parent, const std::string& path) {
  const int index = static_cast<int>(cx.scene.nodes.size());
  Node node;
  node.name = path;
  node.parent = parent;
  node.loc = cx.in.loc();
  cx.scene.nodes.push_back(node);
  cx.node_drafts.emplace_back();
  const std::size_t first_message = cx.diag.size();
  cx.in.mapping(this_node(), [&](const std::string& key, SourceLoc loc) {
    read_node_key(cx, index, path, key, loc);
  });
  cx.diag.name_node(first_message, in_quotes(cx.scene.nodes[index].name));
  attach_channels(cx, index);
  const NodeDraft draft = cx.node_drafts[index];  // a copy: importing adds drafts
  if (!draft.import.name.empty())
    expand_import(cx, index, draft.import, draft.animation, draft.skin_method);
  else if (!draft.skin_method.name.empty())
    cx.diag.error(draft.skin_method.loc,
                  in_quotes("skin_method") + " in node " + in_quotes(cx.scene.nodes[index].name) +
                      " is for the skins of an " + in_quotes("import") + ", and the node has none");
  if (draft.import.name.empty() && !draft.animation.name.empty())
    cx.diag.error(draft.animation.loc, in_quotes("animation") + " in node " +
                                           in_quotes(cx.scene.nodes[index].name) +
                                           " chooses among the animations of an " +
                                           in_quotes("import") + ", and the node has none");
}

}  // namespace

void read_nodes(Context& cx) {
  cx.in.sequence("nodes",
                 [&](std::size_t i) { read_node(cx, -1, "nodes[" + std::to_string(i) + "]"); });
}

}  // namespace quatray::loading
