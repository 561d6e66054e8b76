#pragma once
// Internal to the scene loader: state shared by the parts that read each section.

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "load/input_file.hpp"
#include "load/loader.hpp"
#include "load/value_reader.hpp"

namespace quatray::loading {

/// A name written in the file, to be resolved once everything is read.
struct NameRef {
  std::string name;
  SourceLoc loc;
};

/// A node's `skin` as written: the joints are resolved once every node is read.
struct SkinDraft {
  Skin skin;                    ///< method and blend; joints still empty
  std::vector<NameRef> joints;  ///< as written
  SourceLoc loc;                ///< the "skin" key
  SourceLoc values_loc, joints_loc;
};

struct NodeDraft {
  NameRef shape;     ///< empty name: a pure group
  NameRef material;  ///< empty name: inherit
  SourceLoc name_loc;
  bool named = false;
  SourceLoc many_loc;                          ///< where scatter or instances was given
  NameRef import;                              ///< a glTF file whose nodes become children
  NameRef animation;                           ///< which of its animations (empty name: all)
  NameRef skin_method;                         ///< how its skins deform (empty name: linear)
  std::optional<ExpressionChannels> channels;  ///< its own rotate/translate/scale of t
  std::optional<SkinDraft> skin;
};

struct Context {
  YamlEvents& events;
  ValueReader& in;
  Diagnostics& diag;
  Scene& scene;
  std::string scene_folder;            ///< mesh paths are relative to it
  ReadAccess access;                   ///< where the scene may read files
  ReadAccess output_access;            ///< where its `output` may write: also the current folder
  std::vector<NodeDraft> node_drafts;  ///< parallel to scene.nodes
  WarningSink warn;                    ///< LoadOptions::warn
};

/// A vector whose components may be expressions of t, named KEY[i] in messages about
/// them; their indices in scene.expressions go to `e` (-1: none).
std::optional<Vec3> read_timed_vec3(Context& cx, const Phrase& what, const std::string& key,
                                    VectorExpressions& e);
/// A number that may be an expression of t, named KEY; its index goes to `e`.
std::optional<double> read_timed_number(Context& cx, const Phrase& what, const std::string& key,
                                        int& e);

void read_output(Context& cx);
void read_camera(Context& cx);
void read_background(Context& cx);
void read_ambient(Context& cx);
void read_lights(Context& cx);
void read_animation(Context& cx);
void read_check(Context& cx);
void read_labels(Context& cx);
/// Once the whole scene is read: each label's text in `language` (--lang; empty: the
/// scene's output.lang, else each label's first), parsed for its values.
void finish_labels(Context& cx, const std::string& language);
void read_materials(Context& cx);

/// Finds the nodes that label values, the camera's look_at and labels' anchors name: a
/// node by its name (the first of that name), or copy k of a node with copies as
/// "<name>[k]" (spec: Many instances).
class NodeNames {
 public:
  explicit NodeNames(const Scene& scene);
  std::optional<NodeRef> operator()(const std::string& name) const;
  /// What to say about a name that is no node, " (...)" or "": the closest node name, or
  /// how many copies the node it names a copy of has.
  std::string hint(const std::string& name) const;

 private:
  const Scene& scene_;
  std::unordered_map<std::string, int> index_;
};
void read_shapes(Context& cx);
void add_builtin_shapes(Scene& scene);
/// About how many bytes a built-in shape's tessellation takes, with Embree's BVH. A
/// sphere takes none (Embree's analytic sphere) unless `sphere_as_mesh` (a skinned one).
double tessellation_bytes(const ShapeDesc& shape, bool sphere_as_mesh = false);
/// Empty, or why meshes of `bytes` in all could not fit in this machine's memory.
std::string tessellation_memory_problem(double bytes);
void read_nodes(Context& cx);
/// A node's "skin" mapping into draft.skin (load_skin.cpp).
void read_skin(Context& cx, NodeDraft& draft, SourceLoc key_loc, const Phrase& where);
/// A node's own rotate, kept as its forms when a number in it is an expression of t.
struct RotationSteps {
  std::string key;  ///< e.g. nodes[0].rotate
  std::vector<RotationStep> steps;
  bool animated = false;
};

/// A rotation value: one form, or a list applied first to last. `where` names the
/// owner in messages. When the value is a single XYZ Euler form, its angles (radians)
/// go to *euler_xyz, for interpolating the written angles.
/// With `steps`, its numbers may be expressions of t (a node's own rotate).
std::optional<Quat> read_rotation(Context& cx, const Phrase& where,
                                  std::optional<Vec3>* euler_xyz = nullptr,
                                  RotationSteps* steps = nullptr);
/// A node's "scatter" and "instances" (load_many.cpp).
std::optional<InstanceSet> read_scatter(Context& cx, const Phrase& where);
std::optional<InstanceSet> read_instances(Context& cx, const Phrase& where);

/// The file a scene names at `loc` ("mesh file" `written` of `owner`), resolved against
/// the scene's folder; an error there, and nothing, when it is missing or outside the
/// folders the scene may read.
std::optional<std::string> readable_path(Context& cx, const std::string& written, SourceLoc loc,
                                         const std::string& kind, const Phrase& owner);

/// Expands a node's `import` (load_import.cpp): the glTF file's nodes, meshes and
/// animations become the node's children, prototypes and motions.
/// `skin_method` (linear or dual_quaternion) is how the file's skins deform.
void expand_import(Context& cx, int owner, const NameRef& file, const NameRef& animation,
                   const NameRef& skin_method);

/// A node's "animate" mapping; returns an index into scene.motions.
std::optional<int> read_motion(Context& cx, const Phrase& where);

}  // namespace quatray::loading
