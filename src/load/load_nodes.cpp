// Reading the node hierarchy (a node's "rotate" is read by load_rotation.cpp).
#include <unordered_map>

#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {

ExpressionChannels& channels_of(NodeDraft& draft) {
  if (!draft.channels) draft.channels.emplace();
  return *draft.channels;
}

void read_scale(Context& cx, Node& node, NodeDraft& draft, const std::string& path,
                const Phrase& what) {
  const SourceLoc at = cx.in.loc();
  const bool uniform = !cx.in.at_sequence();
  TimeCapture times{path + ".scale", !uniform, 0, {}};
  const auto scale = cx.in.timed(&times, [&]() -> std::optional<Vec3> {
    if (!uniform) return cx.in.vec3(what);
    if (auto s = cx.in.number(what)) return Vec3(*s);
    return std::nullopt;
  });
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
    VectorExpressions e = kNoExpressions;
    if (auto v = read_timed_vec3(cx, what, path + ".translate", e)) {
      node.parent_from_local.translation = *v;
      if (any_expression(e)) channels_of(draft).translate = e;
    }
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
