// The scene loader's top level: the file's sections, then resolving names.
#include "load/loader.hpp"

#include "load/input_file.hpp"

#include <algorithm>
#include <filesystem>
#include <unordered_map>

#include "load/gltf_document.hpp"
#include "load/includes.hpp"
#include "load/load_params.hpp"
#include "load/loader_context.hpp"
#include "scene/located.hpp"

namespace quatray {

namespace {

using loading::Context;

void read_format(Context& cx) {
  const SourceLoc at = cx.in.loc();
  if (auto v = cx.in.integer(in_quotes("format"), -1000000, 1000000)) {
    cx.scene.format = *v;
    if (*v != 1)
      cx.diag.error(at, "unsupported " + in_quotes("format") + " " + std::to_string(*v) +
                            " (this quatray reads format 1)");
  }
}

/// The top level's keys (the candidates, in order, for an unknown key's suggestion),
/// each with its reader and whether an included file may hold it. `params` and
/// `include` are read first, by read_preamble: here they are skipped.
struct Section {
  const char* key;
  void (*read)(Context&);
  bool includable;
};
constexpr Section kSections[] = {{"format", read_format, true},
                                 {"output", loading::read_output, true},
                                 {"background", loading::read_background, true},
                                 {"ambient", loading::read_ambient, true},
                                 {"camera", loading::read_camera, false},
                                 {"lights", loading::read_lights, true},
                                 {"materials", loading::read_materials, true},
                                 {"shapes", loading::read_shapes, true},
                                 {"nodes", loading::read_nodes, false},
                                 {"animation", loading::read_animation, false},
                                 {"labels", loading::read_labels, false},
                                 {"check", loading::read_check, false},
                                 {"params", [](Context& cx) { cx.in.skip(); }, true},
                                 {"include", [](Context& cx) { cx.in.skip(); }, true}};

void read_top_level(Context& cx, bool included) {
  if (cx.in.peek().kind == YamlEventKind::End) {
    if (cx.diag.empty()) cx.diag.error({1, 1}, "the scene file is empty");
    return;
  }
  const SourceLoc top = cx.in.loc();
  bool has_camera = false, has_nodes = false;
  const bool ok = cx.in.mapping("the scene", [&](const std::string& key, SourceLoc loc) {
    const Section* section = nullptr;
    for (const Section& s : kSections)
      if (key == s.key) section = &s;
    if (!section) {
      std::vector<std::string> keys;
      for (const Section& s : kSections) keys.push_back(s.key);
      cx.in.unknown_key(key, loc, "the scene", keys);
    } else if (included && !section->includable) {
      cx.diag.error(loc, in_quotes(key) +
                             " may not be in an included file (it may hold format, include, "
                             "params, materials, shapes, lights, output, background, ambient)");
      cx.in.skip();
    } else {
      has_camera = has_camera || key == "camera";
      has_nodes = has_nodes || key == "nodes";
      section->read(cx);
    }
  });
  if (cx.in.peek().kind != YamlEventKind::End) cx.in.skip();  // reports a second document
  if (!ok || cx.events.failed() || included) return;
  if (!has_camera)
    cx.diag.error(top, "the scene has no " + in_quotes("camera") + " (it is required)");
  if (!has_nodes)
    cx.diag.error(top, "the scene has no " + in_quotes("nodes") + " (it is required)");
}

template <typename T>
std::vector<std::string> names_of(const std::vector<T>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return names;
}

/// Each name's first index, so that looking names up stays linear in the scene's size.
class IndexByName {
 public:
  template <typename T>
  explicit IndexByName(const std::vector<T>& items) {
    for (std::size_t i = 0; i < items.size(); ++i)
      first_.emplace(items[i].name, static_cast<int>(i));
  }
  int operator()(const std::string& name) const {
    const auto found = first_.find(name);
    return found == first_.end() ? -1 : found->second;
  }

 private:
  std::unordered_map<std::string, int> first_;
};

template <typename T>
void report_unknown(Context& cx, const char* kind, const loading::NameRef& ref,
                    const std::vector<T>& known, const Node& node) {
  cx.diag.error(ref.loc, "unknown " + std::string(kind) + " " + in_quotes(ref.name) + " in node " +
                             in_quotes(node.name) + did_you_mean(ref.name, names_of(known)));
}

void resolve_names(Context& cx) {
  Scene& scene = cx.scene;
  const IndexByName shape_index(scene.shapes), material_index(scene.materials);
  std::unordered_map<std::string, int> first_with_name;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    Node& node = scene.nodes[i];
    const loading::NodeDraft& draft = cx.node_drafts[i];
    if (!draft.shape.name.empty()) {
      node.shape = shape_index(draft.shape.name);
      if (node.shape < 0) report_unknown(cx, "shape", draft.shape, scene.shapes, node);
    }
    node.material = node.parent >= 0 ? scene.nodes[node.parent].material : 0;
    if (!draft.material.name.empty()) {
      const int m = material_index(draft.material.name);
      if (m < 0)
        report_unknown(cx, "material", draft.material, scene.materials, node);
      else
        node.material = m;
    }
    if (draft.many_loc.line && node.shape < 0 && draft.shape.name.empty())
      cx.diag.error(draft.many_loc, "node " + in_quotes(node.name) +
                                        " has scatter or instances but no shape to copy");
    auto [it, inserted] = first_with_name.emplace(node.name, static_cast<int>(i));
    if (!inserted) {
      const Node& first = scene.nodes[it->second];
      const SourceLoc first_loc =
          cx.node_drafts[it->second].named ? cx.node_drafts[it->second].name_loc : first.loc;
      cx.diag.error_with_note(draft.named ? draft.name_loc : node.loc,
                              "duplicate node name " + in_quotes(node.name), first_loc,
                              "node " + in_quotes(first.name) + " is first defined here");
    }
  }
}

/// The shapes nodes use are each tessellated once, and once more for every node that
/// skins one (each deforms its own copy, spheres as meshes): together they must fit.
void check_tessellation_memory(Context& cx) {
  std::vector<bool> used(cx.scene.shapes.size(), false);
  std::vector<int> skinned(cx.scene.shapes.size(), 0);
  for (const Node& node : cx.scene.nodes) {
    if (node.shape < 0) continue;
    if (node.skin >= 0)
      ++skinned[node.shape];
    else
      used[node.shape] = true;
  }
  double total = 0, largest = 0;
  const ShapeDesc* biggest = nullptr;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const ShapeDesc& shape = cx.scene.shapes[i];
    const double bytes = (used[i] ? loading::tessellation_bytes(shape) : 0.0) +
                         skinned[i] * loading::tessellation_bytes(shape, true);
    total += bytes;
    if (bytes > largest) largest = bytes, biggest = &shape;
  }
  if (!biggest) return;
  // One shape's own tessellation too big is reported at its segments already.
  if (!loading::tessellation_memory_problem(loading::tessellation_bytes(*biggest)).empty()) return;
  if (const std::string problem = loading::tessellation_memory_problem(total); !problem.empty())
    cx.diag.error(
        biggest->segments_loc.line ? biggest->segments_loc : biggest->loc,
        "the shapes the nodes use, the largest " + in_quotes(biggest->name) + "," + problem);
}

/// Finds a node by name for what names one: a skin's joint, the camera's look_at, a
/// label's anchor. A joint is a node; the others may also name a copy.
class NodeFinder {
 public:
  explicit NodeFinder(Context& cx) : cx_(cx), names_(cx.scene) {}
  /// The node, or nothing and the error "unknown node NAME as ROLE".
  std::optional<NodeRef> operator()(const std::string& name, SourceLoc loc, const std::string& role,
                                    bool copies) const {
    std::optional<NodeRef> found = names_(name);
    if (found && found->copy >= 0 && !copies) found.reset();
    if (!found)
      cx_.diag.error(
          loc, "unknown node " + in_quotes(name) + " as " + role +
                   (copies ? names_.hint(name) : did_you_mean(name, names_of(cx_.scene.nodes))));
    return found;
  }

 private:
  Context& cx_;
  loading::NodeNames names_;
};

/// A skin's joints by name, and what it may deform: one node's shape.
void resolve_skins(Context& cx, const NodeFinder& find_node) {
  for (std::size_t i = 0; i < cx.scene.nodes.size(); ++i) {
    const std::optional<loading::SkinDraft>& draft = cx.node_drafts[i].skin;
    if (!draft) continue;
    Node& node = cx.scene.nodes[i];
    bool ok = !draft->joints.empty();
    if (node.shape < 0) {
      if (cx.node_drafts[i].shape.name.empty())
        cx.diag.error(draft->loc,
                      "node " + in_quotes(node.name) + " has a skin but no shape to deform");
      ok = false;
    }
    if (node.instance_set >= 0) {
      cx.diag.error(draft->loc, "node " + in_quotes(node.name) +
                                    " has both a skin and scatter or instances; give one");
      ok = false;
    }
    Skin skin = draft->skin;
    skin.loc = draft->loc;
    for (const loading::NameRef& joint : draft->joints) {
      const std::optional<NodeRef> found = find_node(
          joint.name, joint.loc, "a joint in the skin of node " + in_quotes(node.name), false);
      if (found) skin.joints.push_back(found->node);
      ok = ok && found;
    }
    if (!ok) continue;
    cx.scene.skins.push_back(std::move(skin));
    node.skin = static_cast<int>(cx.scene.skins.size() - 1);
  }
}

void resolve_anchors(Context& cx) {
  const NodeFinder find_node(cx);
  Camera& camera = cx.scene.camera;
  if (!camera.look_at_node_name.empty())
    if (const auto found = find_node(camera.look_at_node_name, camera.look_at_loc,
                                     in_quotes("look_at") + " of the camera", true))
      camera.look_at_node = *found;
  for (std::size_t i = 0; i < cx.scene.labels.size(); ++i) {
    Label& label = cx.scene.labels[i];
    if (label.anchor.empty()) continue;
    if (const auto found =
            find_node(label.anchor, label.anchor_loc,
                      in_quotes("anchor") + " of labels[" + std::to_string(i) + "]", true))
      label.anchor_node = *found;
  }
  resolve_skins(cx, find_node);
}

}  // namespace

namespace loading {

std::optional<std::string> readable_path(Context& cx, const std::string& written, SourceLoc loc,
                                         const std::string& kind, const Phrase& owner) {
  const Phrase what = kind + " " + in_quotes(written) + " of " + owner;
  std::filesystem::path path(written);
  if (path.is_relative()) path = std::filesystem::path(cx.scene_folder) / path;
  const std::string resolved = path.lexically_normal().string();
  const std::string refusal = cx.access.refusal(resolved);
  if (!refusal.empty()) {
    cx.diag.error(loc, what + " may not be read: " + refusal);
    return std::nullopt;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    cx.diag.error(loc, what + " not found (looked for " + resolved +
                           (std::filesystem::exists(resolved, ec) ? ", not a regular file)" : ")"));
    return std::nullopt;
  }
  return resolved;
}

}  // namespace loading

namespace {

Scene fresh_scene(const std::string& path) {
  Scene scene;
  scene.source_path = path;
  scene.input_files.push_back(path);
  scene.name = std::filesystem::path(path).stem().string();
  Material grey;
  grey.name = "default";
  scene.materials.push_back(grey);
  loading::add_builtin_shapes(scene);
  scene.lights.push_back(Light{});
  return scene;
}

struct Access {
  ReadAccess read;    ///< where the scene may read files
  ReadAccess output;  ///< where its `output` may write: also the current folder
  WarningSink warn;
};

/// Reads one file's sections into `scene`: an included file's (fewer keys are allowed,
/// its relative paths are relative to its own folder), or the scene's own.
/// `language` is the labels' (--lang).
void read_file(Scene& scene, std::string text, const std::string& path, Diagnostics& diag,
               const ExpressionEnv& expressions, const Access& access, bool included,
               const std::string& language = "") {
  YamlEvents events(std::move(text), diag);
  events.set_parameters(&scene.params);
  ValueReader in(events, diag);
  in.set_expressions(&expressions);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  Context cx{events,        in, diag,       scene, folder.empty() ? "." : folder, access.read,
             access.output, {}, access.warn};
  read_top_level(cx, included);
  if (included || events.failed()) return;
  resolve_names(cx);
  resolve_anchors(cx);
  check_tessellation_memory(cx);  // after the skins are resolved: each costs a copy
  loading::finish_labels(cx, language);
}

}  // namespace

Scene load_scene_text(std::string text, const std::string& path, const LoadOptions& options) {
  Diagnostics diag(path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string scene_folder = folder.empty() ? "." : folder;
  std::vector<std::string> allowed = allowed_folders(options.allowed_folders);
  Access access{ReadAccess(scene_folder, allowed), {}, options.warn};
  allowed.push_back(".");
  access.output = ReadAccess(scene_folder, allowed);

  // Parameters first, from the included files and then the scene's own (which win).
  loading::Preamble preamble = loading::read_preamble(text, diag);
  std::vector<loading::IncludedFile> included;
  std::error_code ec;
  std::vector<std::string> chain = {std::filesystem::weakly_canonical(path, ec).string()};
  loading::read_included_files(path, preamble.includes, access.read, diag, chain, included);
  std::vector<Param> params;
  for (const loading::IncludedFile& file : included)
    loading::merge_params(params, file.preamble.params);
  loading::merge_params(params, preamble.params);
  loading::apply_sets(params, options.sets);

  Scene scene = fresh_scene(path);
  scene.params = std::move(params);
  const double fps = options.fps.value_or(
      loading::written_fps(preamble, scene.params, diag).value_or(scene.animation.fps));
  ExpressionEnv expressions{expression_names(scene.params),
                            expression_slots(scene.params, fps, 0.0),
                            &scene.expressions,
                            {}};
  for (const Param& p : scene.params)
    if (p.vector) expressions.vector_params.push_back(p.name);
  std::vector<std::string> messages;
  for (loading::IncludedFile& file : included) {
    scene.input_files.push_back(file.path);
    read_file(scene, std::move(file.text), file.path, file.diag, expressions, access, true);
    for (std::string& m : file.diag.formatted()) messages.push_back(std::move(m));
  }
  read_file(scene, std::move(text), path, diag, expressions, access, false, options.language);
  if (options.fps) scene.animation.fps = *options.fps;
  if (options.check_labels) options.check_labels(scene, diag, messages.empty() && diag.empty());
  for (std::string& m : diag.formatted()) messages.push_back(std::move(m));
  if (!messages.empty()) throw SceneError{std::move(messages)};
  return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
  std::string text;
  try {
    text = read_input_file(path);
  } catch (const InputFileError& e) {
    throw SceneError{{located(path, SourceLoc{}, "error",
                              std::string("cannot read the scene file: ") + e.what())}};
  }
  return load_scene_text(std::move(text), path, options);
}

}  // namespace quatray
