// `import: file.gltf` on a node: the file's node hierarchy becomes the node's
// children, with its names, TRS (glTF's [x, y, z, w] quaternions turned scalar
// first), one prototype per glTF mesh however many nodes use it, and the file's
// animations as sampled tracks with glTF's own interpolation.
#include <tiny_gltf.h>

#include <filesystem>
#include <functional>
#include <unordered_map>
#include <unordered_set>

#include "load/gltf_document.hpp"
#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {

constexpr int kMaxDepth = 64;

class Importer {
 public:
  Importer(Context& cx, const gltf::Document& doc, int owner)
      : cx_(cx), doc_(doc), m_(doc.model()), owner_(owner) {
    prefix_ = cx.scene.nodes[owner].name;
  }

  void nodes() {
    int depth = 0;
    for (int n = owner_; n >= 0; n = cx_.scene.nodes[n].parent) ++depth;
    for (int root : doc_.root_nodes()) add_node(root, owner_, depth + 1);
  }

  void animations(const std::string& only, SourceLoc only_loc) {
    bool found = only.empty();
    std::vector<std::string> names;
    for (std::size_t a = 0; a < m_.animations.size(); ++a) {
      const std::string name = animation_name(a);
      names.push_back(name);
      if (!only.empty() && name != only) continue;
      found = true;
      for (std::size_t c = 0; c < m_.animations[a].channels.size(); ++c) add_channel(a, c);
    }
    if (found) return;
    const std::string guess = closest_match(only, names);
    cx_.diag.error(only_loc, "no animation " + in_quotes(only) + " in " + doc_.path() +
                                 (names.empty()   ? " (it has none)"
                                  : guess.empty() ? ""
                                                  : " (did you mean " + in_quotes(guess) + "?)"));
  }

 private:
  std::string animation_name(std::size_t a) const {
    return m_.animations[a].name.empty() ? "animations[" + std::to_string(a) + "]"
                                         : m_.animations[a].name;
  }

  void add_node(int g, int parent, int depth) {
    const std::string where = "nodes[" + std::to_string(g) + "]";
    if (g < 0 || std::size_t(g) >= m_.nodes.size())
      doc_.fail("a node refers to " + where + ", but the file has " +
                std::to_string(m_.nodes.size()) + " nodes");
    if (!visiting_.insert(g).second) doc_.fail(where + " is its own ancestor");
    if (depth > kMaxDepth)
      doc_.fail(where + " is nested deeper than " + std::to_string(kMaxDepth) + " levels");
    const tinygltf::Node& source = m_.nodes[g];
    Node node;
    node.name = unique_name(source.name.empty() ? where : source.name, g);
    node.parent = parent;
    node.loc = cx_.scene.nodes[owner_].loc;
    doc_.node_trs(g, node.parent_from_local.translation, node.parent_from_local.rotation, node.parent_from_local.scale);
    if (source.mesh >= 0) node.shape = shape_for_mesh(source.mesh, where);
    const int index = int(cx_.scene.nodes.size());
    scene_node_of_[g] = index;
    cx_.scene.nodes.push_back(node);
    cx_.node_drafts.emplace_back();
    for (int child : source.children) add_node(child, index, depth + 1);
    visiting_.erase(g);
  }

  /// "<importing node>/<glTF name>", numbered when the file repeats a name.
  std::string unique_name(const std::string& name, int g) {
    std::string full = prefix_ + "/" + name;
    if (!used_names_.insert(full).second) {
      full += "#" + std::to_string(g);
      used_names_.insert(full);
    }
    return full;
  }

  int shape_for_mesh(int mesh, const std::string& where) {
    if (std::size_t(mesh) >= m_.meshes.size())
      doc_.fail(where + " refers to meshes[" + std::to_string(mesh) + "], but the file has " +
                std::to_string(m_.meshes.size()) + " meshes");
    const auto found = shape_of_mesh_.find(mesh);
    if (found != shape_of_mesh_.end()) return found->second;
    ShapeDesc shape;
    shape.name = prefix_ + "#" +
                 (m_.meshes[mesh].name.empty() ? "meshes[" + std::to_string(mesh) + "]"
                                               : m_.meshes[mesh].name);
    shape.type = ShapeType::Mesh;
    shape.file = doc_.path();
    shape.gltf_mesh = mesh;
    shape.loc = cx_.scene.nodes[owner_].loc;
    cx_.scene.shapes.push_back(shape);
    return shape_of_mesh_[mesh] = int(cx_.scene.shapes.size() - 1);
  }

  void add_channel(std::size_t a, std::size_t c) {
    const tinygltf::Animation& animation = m_.animations[a];
    const tinygltf::AnimationChannel& channel = animation.channels[c];
    const std::string where =
        "animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "]";
    const std::string& path = channel.target_path;
    if (path == "weights") return;  // morph targets: not drawn here
    if (path != "translation" && path != "rotation" && path != "scale")
      doc_.fail(where + " animates " + in_quotes(path) +
                " (glTF knows translation, rotation, scale and weights)");
    // Without a node the target is an extension's (glTF 2.0): nothing quatray draws.
    if (channel.target_node == -1) return;
    if (channel.target_node < 0 || std::size_t(channel.target_node) >= m_.nodes.size())
      doc_.fail(where +
                (animation.name.empty() ? std::string() : " (" + in_quotes(animation.name) + ")") +
                " targets nodes[" + std::to_string(channel.target_node) + "], but the file has " +
                std::to_string(m_.nodes.size()) + " nodes");
    const auto target = scene_node_of_.find(channel.target_node);
    if (target == scene_node_of_.end()) return;  // a node outside the scene shown
    if (channel.sampler < 0 || std::size_t(channel.sampler) >= animation.samplers.size())
      doc_.fail(where + " refers to samplers[" + std::to_string(channel.sampler) +
                "], but the animation has " + std::to_string(animation.samplers.size()));
    const SampledTrack track = read_sampler(a, std::size_t(channel.sampler), path == "rotation");
    Node& node = cx_.scene.nodes[target->second];
    if (node.motion < 0) {
      cx_.scene.motions.emplace_back();
      node.motion = int(cx_.scene.motions.size() - 1);
    }
    NodeMotion& motion = cx_.scene.motions[node.motion];
    (path == "translation" ? motion.sampled_translation
     : path == "rotation"  ? motion.sampled_rotation
                           : motion.sampled_scale) = track;
  }

  SampledTrack read_sampler(std::size_t a, std::size_t s, bool rotation) const {
    const tinygltf::AnimationSampler& sampler = m_.animations[a].samplers[s];
    const std::string where =
        "animations[" + std::to_string(a) + "].samplers[" + std::to_string(s) + "]";
    SampledTrack track;
    if (sampler.interpolation == "STEP")
      track.mode = SampledTrack::Mode::Step;
    else if (sampler.interpolation == "CUBICSPLINE")
      track.mode = SampledTrack::Mode::CubicSpline;
    else if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty())
      track.mode = SampledTrack::Mode::Linear;
    else
      doc_.fail(where + " has interpolation " + in_quotes(sampler.interpolation) +
                " (glTF knows STEP, LINEAR and CUBICSPLINE)");
    for (float t : doc_.floats(sampler.input, 1, where + " input")) track.times.push_back(t);
    if (track.times.empty()) doc_.fail(where + " has no keys");
    for (std::size_t i = 1; i < track.times.size(); ++i)
      if (!(track.times[i] > track.times[i - 1]))
        doc_.fail(where + " input times must increase (key " + std::to_string(i) + ")");
    const int width = rotation ? 4 : 3;
    const std::vector<float> out =
        doc_.floats(sampler.output, width, where + " output",
                    rotation ? gltf::Document::Use::RotationKeys : gltf::Document::Use::Floats);
    const std::size_t per_key = track.mode == SampledTrack::Mode::CubicSpline ? 3 : 1;
    if (out.size() != track.times.size() * per_key * std::size_t(width))
      doc_.fail(where + " has " + std::to_string(track.times.size()) + " key times but " +
                std::to_string(out.size() / width) + " output values (" +
                (per_key == 3 ? "CUBICSPLINE needs 3 per key: in-tangent, value, out-tangent)"
                              : "one per key)"));
    const auto element = [&](std::size_t e) {
      glm::dvec4 v(0.0);
      for (int k = 0; k < width; ++k) v[k] = out[e * width + std::size_t(k)];
      return v;
    };
    // Integer keys are unit only to within their step, and slerp wants unit keys.
    const bool quantized =
        rotation && m_.accessors[sampler.output].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    const auto value = [&](std::size_t e) {
      const glm::dvec4 v = element(e);
      return quantized && glm::length(v) > 0 ? glm::normalize(v) : v;
    };
    for (std::size_t i = 0; i < track.times.size(); ++i) {
      if (per_key == 3) {
        track.in_tangents.push_back(element(3 * i));
        track.values.push_back(value(3 * i + 1));
        track.out_tangents.push_back(element(3 * i + 2));
      } else {
        track.values.push_back(value(i));
      }
    }
    return track;
  }

  Context& cx_;
  const gltf::Document& doc_;
  const tinygltf::Model& m_;
  int owner_;
  std::string prefix_;
  std::unordered_map<int, int> scene_node_of_;  ///< glTF node → scene node
  std::unordered_map<int, int> shape_of_mesh_;  ///< glTF mesh → prototype
  std::unordered_set<int> visiting_;
  std::unordered_set<std::string> used_names_;
};

}  // namespace

void expand_import(Context& cx, int owner, const NameRef& file, const NameRef& animation) {
  const std::string who = "node " + in_quotes(cx.scene.nodes[owner].name);
  if (!gltf::is_gltf_path(file.name)) {
    cx.diag.error(file.loc, "import of " + who + " must be a glTF file (.gltf or .glb), got " +
                                in_quotes(file.name));
    return;
  }
  const auto path = readable_path(cx, file.name, file.loc, "import", who);
  if (!path) return;
  const std::string resolved = *path;
  cx.scene.input_files.push_back(resolved);
  const std::size_t nodes_before = cx.scene.nodes.size(), shapes_before = cx.scene.shapes.size();
  const std::size_t motions_before = cx.scene.motions.size();
  try {
    const gltf::Document doc(resolved, cx.access);
    Importer importer(cx, doc, owner);
    importer.nodes();
    importer.animations(animation.name, animation.loc);
  } catch (const gltf::GltfError& e) {
    // Leave nothing half-imported behind: the scene fails to load anyway, but later
    // checks should not trip over a partial hierarchy.
    cx.scene.nodes.resize(nodes_before), cx.node_drafts.resize(nodes_before);
    cx.scene.shapes.resize(shapes_before), cx.scene.motions.resize(motions_before);
    cx.diag.error_in_file(file.loc, e.file, e.problem, "imported by " + who + " here");
  }
}

}  // namespace quatray::loading
