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
};

std::optional<Quat> read_quaternion_value(Context& cx, const Phrase& what) {
  if (cx.in.at_mapping()) {
    std::optional<double> c[4];
    const char* names[4] = {"w", "x", "y", "z"};
    const SourceLoc at = cx.in.loc();
    cx.in.mapping(what, [&](const std::string& key, SourceLoc loc) {
      for (int i = 0; i < 4; ++i)
        if (key == names[i]) return void(c[i] = cx.in.number(in_quotes(key) + " in " + what));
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
  auto v = cx.in.numbers(what + " [w, x, y, z]", 4);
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

RotationForm read_form_keys(Context& cx, const Phrase& where) {
  RotationForm f;
  const std::vector<std::string> keys = {"axis", "angle", "quaternion", "euler", "order", "matrix"};
  auto read = [&](auto value) {
    if (!value) f.complete = false;
    return value;
  };
  cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "axis") {
      f.axis_loc = cx.in.loc();
      f.axis = read(cx.in.vec3(what));
      f.forms.push_back("axis");
    } else if (key == "angle") {
      f.angle_degrees = read(cx.in.number(what));
    } else if (key == "quaternion") {
      f.quaternion_loc = cx.in.loc();
      f.quaternion = read(read_quaternion_value(cx, what));
      f.forms.push_back("quaternion");
    } else if (key == "euler") {
      f.euler_degrees = read(cx.in.vec3(what));
      f.forms.push_back("euler");
    } else if (key == "order") {
      if (auto name = read(cx.in.keyword(what, {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})))
        f.order = euler_order_from_name(*name);
    } else if (key == "matrix") {
      f.matrix_loc = cx.in.loc();
      f.matrix = read(read_matrix_value(cx, what));
      f.forms.push_back("matrix");
    } else {
      f.complete = false;
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  return f;
}

std::optional<Quat> quaternion_of(Context& cx, const RotationForm& f, SourceLoc at,
                                  const Phrase& where) {
  if (f.forms.empty()) {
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
    if (is_zero(*f.axis)) {
      cx.diag.error(f.axis_loc, "rotation axis in " + where + " is zero");
      return std::nullopt;
    }
    if (!f.angle_degrees) return std::nullopt;
    return quat_from_axis_angle(*f.axis, radians_from_degrees(*f.angle_degrees));
  }
  if (form == "quaternion") {
    if (is_zero(*f.quaternion)) {
      cx.diag.error(f.quaternion_loc, "quaternion in " + where + " is zero");
      return std::nullopt;
    }
    return unit_quaternion(*f.quaternion);
  }
  if (form == "euler")
    return quat_from_euler(glm::radians(*f.euler_degrees), f.order.value_or(EulerOrder::XYZ));
  if (auto problem = rotation_matrix_problem(*f.matrix)) {
    cx.diag.error(f.matrix_loc, "matrix in " + where + " is not a rotation: " +
                                    std::string(*problem) + " (within 1e-4)");
    return std::nullopt;
  }
  return quat_from_rotation_matrix(*f.matrix);
}

}  // namespace

std::optional<Quat> read_rotation(Context& cx, const Phrase& where,
                                  std::optional<Vec3>* euler_xyz) {
  const SourceLoc at = cx.in.loc();
  if (cx.in.at_sequence()) {
    Quat composed(1, 0, 0, 0);
    bool ok = true;
    cx.in.sequence(where, [&](std::size_t i) {
      auto q = read_rotation(cx, where + "[" + std::to_string(i) + "]");
      ok = ok && q.has_value();
      if (q) composed = then(composed, *q);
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
  const RotationForm form = read_form_keys(cx, where);
  if (euler_xyz && form.euler_degrees && form.forms.size() == 1 &&
      form.order.value_or(EulerOrder::XYZ) == EulerOrder::XYZ)
    *euler_xyz = glm::radians(*form.euler_degrees);
  return quaternion_of(cx, form, at, where);
}

namespace {

void read_scale(Context& cx, Node& node, const Phrase& what) {
  const SourceLoc at = cx.in.loc();
  std::optional<Vec3> scale;
  if (cx.in.at_sequence()) {
    scale = cx.in.vec3(what);
  } else if (auto s = cx.in.number(what)) {
    scale = Vec3(*s);
  }
  if (!scale) return;
  if (scale->x == 0 || scale->y == 0 || scale->z == 0) {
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
    if (auto v = cx.in.vec3(what)) node.parent_from_local.translation = *v;
  } else if (key == "rotate") {
    static const Phrase rotate_where = "rotate of " + where;
    if (auto q = read_rotation(cx, rotate_where)) node.parent_from_local.rotation = *q;
  } else if (key == "scale") {
    read_scale(cx, node, what);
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
  } else if (key == "import" || key == "animation") {
    const SourceLoc at = cx.in.loc();
    if (auto v = cx.in.string(what)) (key == "import" ? draft.import : draft.animation) = {*v, at};
  } else {
    cx.in.unknown_key(key, key_loc, where,
                      {"name", "shape", "material", "translate", "rotate", "scale", "animate",
                       "children", "scatter", "instances", "import", "animation"});
  }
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
  const NodeDraft draft = cx.node_drafts[index];  // a copy: importing adds drafts
  if (!draft.import.name.empty())
    expand_import(cx, index, draft.import, draft.animation);
  else if (!draft.animation.name.empty())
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
