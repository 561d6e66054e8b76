#pragma once
// The plain scene description: what a scene file says, resolved (names turned into
// indices, defaults filled in, rotations turned into quaternions) but not yet posed
// or handed to a ray tracer. Every entity keeps where it was written, for messages.
//
// Depends on math/ only. Nothing here knows about YAML, Embree or images.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "math/interpolation.hpp"
#include "math/transform.hpp"
#include "scene/label_template.hpp"
#include "scene/parameters.hpp"
#include "scene/source_loc.hpp"

namespace quatray {

using Color = glm::dvec3;  ///< linear RGB, components usually in [0, 1]

struct OutputSettings {
  int width = 960;
  int height = 540;
  int samples = 16;    ///< samples per pixel
  int max_depth = 4;   ///< reflection bounces
  std::string file;    ///< still path; empty: out/<scene name>.png
  std::string frames;  ///< sequence pattern; empty: out/<scene name>/frame_####.png
  SourceLoc frames_loc;
  bool alpha = false;  ///< background pixels get alpha 0
  double time = 0.0;   ///< extension: the moment a still shows without --time or --frame
  std::string lang;    ///< the labels' language without --lang; empty: each label's first
  /// Extension `label_units: output`: label positions and sizes are pixels of the image
  /// `width` x `height` describe, scaled to an image made at another size (--width,
  /// check). The contract's default, `image`: pixels of the image made, whatever its size.
  bool labels_in_output_pixels = false;
};

struct Background {
  Color top{0.0};
  Color bottom{0.0};  ///< equal to top for a plain colour
};

enum class Projection { Perspective, Orthographic };

/// A number that may be an expression of time: `value` as loaded (at t = 0), or, with
/// `expression` >= 0, Scene::expressions[expression] evaluated at each moment drawn.
struct AnimatedNumber {
  double value = 0;
  int expression = -1;
  bool animated() const { return expression >= 0; }
};

/// Components of a vector written with expressions of time (-1: the loaded value).
using VectorExpressions = std::array<int, 3>;
constexpr VectorExpressions kNoExpressions{-1, -1, -1};
inline bool any_expression(const VectorExpressions& e) {
  return e[0] >= 0 || e[1] >= 0 || e[2] >= 0;
}

struct Camera {
  Vec3 position{0, 0, 10};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_degrees = 40.0;  ///< vertical field of view (perspective)
  Projection projection = Projection::Perspective;
  double height = 10.0;  ///< world units visible vertically (orthographic)
  double shutter = 0.0;  ///< in frames (1/fps); 0 = no motion blur
  // Animated by expressions of t (Scene::expressions), or following a node.
  VectorExpressions position_expr = kNoExpressions, look_at_expr = kNoExpressions,
                    up_expr = kNoExpressions;
  int fov_expr = -1;
  std::string look_at_node_name;  ///< `look_at: NODE` (or NODE[k], a copy)
  NodeRef look_at_node;  ///< resolved (node -1: none); its world origin at the moment drawn
  SourceLoc loc, look_at_loc;
};

enum class LightType { Directional, Point };

struct Light {
  LightType type = LightType::Directional;
  Vec3 direction{-1, -2, -1.5};  ///< directional: the way the light travels
  Vec3 position{0.0};            ///< point: falls off as 1/d²
  Color color{1.0};
  double intensity = 1.0;
  bool shadows = true;
  VectorExpressions direction_expr = kNoExpressions, position_expr = kNoExpressions;
  int intensity_expr = -1;
  SourceLoc loc;
};

enum class Pattern { None, Checker, Stripes };

struct Material {
  std::string name;
  Color color{0.8};
  double diffuse = 0.9;
  double specular = 0.0;
  double shininess = 32.0;
  double reflect = 0.0;
  Color emission{0.0};  ///< added unlit (an extension: a glowing sun, a highlighted part)
  Pattern pattern = Pattern::None;
  Color color2{0.2};
  double pattern_scale = 1.0;  ///< cells per unit length, in the shape's object space
  SourceLoc loc;
};

enum class ShapeType { Sphere, Box, Cylinder, Cone, Torus, Plane, Arrow, Axes, Mesh };

/// A prototype: built once, instanced by every node that names it.
struct ShapeDesc {
  std::string name;
  ShapeType type = ShapeType::Sphere;
  double radius = 0.0;  ///< sphere, cylinder, cone (base), arrow (shaft); 0 = type default
  Vec3 size{0.0};       ///< box edges; plane x and z extent
  double height = 0.0;  ///< cylinder, cone
  double major = 0.0;   ///< torus
  double minor = 0.0;   ///< torus
  double length = 0.0;  ///< arrow, axes
  std::array<int, 2> segments{0, 0};  ///< tessellation [around, across]; 0 = default
  std::string file;                   ///< mesh: path resolved against the scene file's folder
  int gltf_mesh = -1;  ///< a glTF file's meshes[gltf_mesh] (-1: all its meshes, in rest pose)
  bool gltf_skinned = false;  ///< a node skins it: read its JOINTS_n/WEIGHTS_n too
  SourceLoc loc;
  SourceLoc file_loc;      ///< where the mesh file was named
  SourceLoc segments_loc;  ///< where segments was given
  std::string defined_in;  ///< the included file that defines it ("": the scene file)
};

/// Constant angular velocity about an axis of the parent frame, applied after the
/// node's rotation: R(t) = q(axis, speed · t) · R.
struct Spin {
  Vec3 axis{0, 1, 0};  ///< unit
  double radians_per_second = 0;
};

/// One rotation form of a `rotate` written with expressions of time, with its numbers
/// in a fixed order: axis x, y, z and angle (degrees); quaternion w, x, y, z; Euler
/// angles (degrees) about X, Y, Z; or a matrix's 9 numbers row by row.
struct RotationStep {
  enum class Form { AxisAngle, Quaternion, Euler, Matrix } form = Form::AxisAngle;
  EulerOrder order = EulerOrder::XYZ;
  std::vector<AnimatedNumber> numbers;
  std::string key;  ///< e.g. nodes[0].rotate[1], for messages
  SourceLoc loc;
};

/// A node's `rotate`, `translate` and `scale` where they use t: evaluated at each moment.
struct ExpressionChannels {
  std::vector<RotationStep> rotate;  ///< applied first to last; empty: rotate is static
  VectorExpressions translate = kNoExpressions;
  VectorExpressions scale = kNoExpressions;  ///< a uniform scale has all three the same
};

/// A node's time-varying motion. Each channel comes from the keys that set it; a
/// channel no key sets keeps the node's static value.
struct NodeMotion {
  std::optional<Spin> spin;
  std::vector<RotationKey> rotation_keys;
  std::vector<VectorKey> translation_keys;
  std::vector<VectorKey> scale_keys;
  Interpolation interpolation = Interpolation::Slerp;
  Ease ease = Ease::Linear;
  bool shorter_arc = true;  ///< extension: false interpolates the keys' quaternions as written
  /// From an imported glTF animation: each channel with its own sampler (and glTF's
  /// semantics), replacing the node's static value.
  std::optional<SampledTrack> sampled_translation, sampled_rotation, sampled_scale;
  /// Expressions of t in the node's own rotate, translate or scale; applied before keys
  /// and spin (keys replace what they key; spin turns the result).
  std::optional<ExpressionChannels> expressions;
};

/// What `scatter` draws its copies from (spec: Many instances).
struct ScatterSpec {
  long long count = 0;
  uint64_t seed = 0;
  Vec3 low{0.0}, high{0.0};  ///< the box `within`, in the node's frame
  enum class Orientation { Uniform, Fixed, Euler } orientation = Orientation::Uniform;
  /// Orientation::Euler (an extension, for teaching): angles about X, Y, Z uniform in
  /// [0°, 360°) from the same three draws, turned in this order. Not uniform over the
  /// rotations: it crowds the orientations near gimbal lock.
  EulerOrder euler_order = EulerOrder::XYZ;
  double scale_min = 1, scale_max = 1;
  std::optional<double> spin_degrees_per_second;
};

/// Many copies of one node's shape (from `scatter` or `instances`), kept compact so a
/// million stay small: copy k sits at T(position) · R(rotation) · S(scale) in the
/// node's frame, turning about its spin axis at spin speed when there is a spin.
/// Rendering uses the copies in single precision; explain reports them exactly, in
/// double (scene/copies.hpp reads both).
struct InstanceSet {
  /// Scatter's copies (and hand-made sets) in single precision.
  std::vector<glm::vec3> positions;
  std::vector<glm::quat> rotations;  ///< unit
  std::vector<float> scales;         ///< empty: all 1
  std::vector<glm::vec3> spin_axes;  ///< empty: no spin; unit, in the node's frame
  double spin_radians_per_second = 0;
  /// Scatter: what the copies were drawn from, so that copy k can be drawn again in
  /// double (a million copies in double would cost 44 MB more).
  std::optional<ScatterSpec> scatter;
  /// `instances`: the CSV's rows as parsed, rotations normalised in double. The single
  /// precision vectors above are then empty: rendering rounds these as it uses them,
  /// which gives the same floats as storing them rounded.
  std::vector<Vec3> csv_positions;
  std::vector<Quat> csv_rotations;
  std::vector<double> csv_scales;  ///< empty: all 1
  std::size_t size() const {
    return csv_positions.empty() ? positions.size() : csv_positions.size();
  }
};

enum class SkinMethod { Linear, DualQuaternion };

/// A node's `skin`: its shape's mesh deforms with joint nodes (spec: Skins). A scene
/// skin's joints are a chain whose weights come from the bind pose, the scene at t = 0
/// (scene/skin_weights.hpp); a glTF skin's weights are its mesh's JOINTS_n/WEIGHTS_n
/// and its bind pose is in its inverse bind matrices.
struct Skin {
  std::vector<int> joints;  ///< indices into Scene::nodes (a scene skin: in chain order)
  SkinMethod method = SkinMethod::Linear;
  double blend = 0.2;  ///< blend region around an inner joint: ± blend · L / 2, in [0, 1]
  /// glTF skins: per joint, its inverse bind matrix (the mesh's frame to the joint's at
  /// bind time); empty for a scene skin.
  std::vector<Mat4> inverse_bind;
  bool from_gltf() const { return !inverse_bind.empty(); }
  SourceLoc loc;
};

/// A node of the hierarchy. Nodes are stored parents before children.
struct Node {
  std::string name;       ///< unique; defaults to the node's path, e.g. nodes[2].children[0]
  int parent = -1;        ///< index into Scene::nodes, -1 for a root
  int shape = -1;         ///< index into Scene::shapes, -1 for a pure group
  int material = 0;       ///< index into Scene::materials, inherited from the parent
  Trs parent_from_local;  ///< T · R · S, at rest
  int motion = -1;        ///< index into Scene::motions, -1 for a static node
  int instance_set = -1;  ///< index into Scene::instance_sets: many copies instead of one
  int skin = -1;          ///< index into Scene::skins: the shape deforms with joints
  SourceLoc loc;
};

struct AnimationSettings {
  double duration = 0.0;  ///< seconds; 0 = no animation block
  double fps = 24.0;
  SourceLoc loc;
};

/// How `quatray check` renders and judges this scene (a quatray extension; each
/// field unset falls back to the command line, then to the defaults).
struct CheckSettings {
  std::optional<int> width, height, samples;
  std::vector<int> frames;  ///< animated scenes: the frames to check
  std::optional<double> fail, fail_percent, hard_fail, warn, warn_percent;
};

enum class LabelAlign { Left, Center, Right };

/// One language's text of a label whose `text` is a map from language code to text.
struct LabelTranslation {
  std::string language;
  std::string text;
  SourceLoc loc;  ///< the text
};

/// Text drawn over the image (spec: Labels). `text` is Pango markup.
struct Label {
  std::string text;
  glm::dvec2 at{0.0};   ///< pixels from the image's top-left (when not anchored)
  std::string anchor;   ///< a node name (or NODE[k], a copy): the text sits at its projected origin
  NodeRef anchor_node;  ///< resolved `anchor` (node -1: none)
  glm::dvec2 offset{0.0};  ///< extension: pixels added to the anchor or `at` point
  double size = 24.0;      ///< em size in pixels
  Color color{1.0};
  std::string font;                     ///< extension: a font family; empty: DejaVu Sans
  LabelAlign align = LabelAlign::Left;  ///< extension: which point of the box's top edge sits there
  std::array<int, 2> at_expr{-1, -1}, offset_expr{-1, -1};  ///< expressions of t (-1: none)
  int size_expr = -1;
  SourceLoc loc, text_loc, anchor_loc, font_loc;
  /// `text` parsed once: its literal pieces and the values filled in at each moment drawn
  /// (scene/label_text.hpp). For a map of languages, `text` is the chosen language's.
  LabelTemplate text_template;
  /// `text` as a map of languages, in file order (else empty); text_loc is then the
  /// chosen language's string, translations_loc the map.
  std::vector<LabelTranslation> translations;
  SourceLoc translations_loc;
};

struct Scene {
  std::string source_path;               ///< the scene file as named on the command line
  std::vector<std::string> input_files;  ///< every file the scene reads (itself, meshes, CSVs)
  std::string name;                      ///< file name without folder and extension
  bool quick_look = false;  ///< made up around a model file: its own lines are not the user's
  int format = 1;
  OutputSettings output;
  Background background;
  Color ambient{0.05};
  Camera camera;
  std::vector<Light> lights;
  std::vector<Material> materials;  ///< [0] is "default"
  std::vector<ShapeDesc> shapes;    ///< the built-ins first, then the scene's own
  std::vector<Node> nodes;
  std::vector<NodeMotion> motions;
  std::vector<InstanceSet> instance_sets;
  std::vector<Skin> skins;
  AnimationSettings animation;
  std::vector<Label> labels;
  CheckSettings check;
  std::vector<Param> params;                 ///< after --set
  std::vector<SceneExpression> expressions;  ///< every "=..." that is not folded to a number
};

}  // namespace quatray
