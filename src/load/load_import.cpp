// `import: file.gltf` on a node: the file's node hierarchy becomes the node's
// children, with its names, TRS (glTF's [x, y, z, w] quaternions turned scalar
// first), one prototype per glTF mesh however many nodes use it, and the file's
// animations as sampled tracks with glTF's own interpolation, and its skins: each
// skinned node's mesh deforms with the imported joint nodes.
#include <tiny_gltf.h>

#include <cstdio>
#include <unordered_map>
#include <unordered_set>

#include "load/gltf_document.hpp"
#include "load/gltf_skin.hpp"
#include "load/loader_context.hpp"
#include "scene/located.hpp"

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

  /// Every imported node with a mesh and a skin gets a Skin of the imported joints.
  void skins(SkinMethod method) {
    for (std::size_t g = 0; g < m_.nodes.size(); ++g) {  // in file order: deterministic
      const tinygltf::Node& source = m_.nodes[g];
      const auto imported = scene_node_of_.find(int(g));
      if (imported == scene_node_of_.end()) continue;
      if (source.skin < 0 || source.mesh < 0) continue;  // a skin without a mesh moves nothing
      const int index = imported->second;
      const std::string where = "nodes[" + std::to_string(g) + "]";
      if (std::size_t(source.skin) >= m_.skins.size())
        doc_.fail(where + " refers to skins[" + std::to_string(source.skin) +
                  "], but the file has " + std::to_string(m_.skins.size()) + " skins");
      Skin skin = skin_of(source.skin);
      skin.method = method;
      check_weights(source.mesh, skin.joints.size(), where);
      cx_.scene.shapes[cx_.scene.nodes[index].shape].gltf_skinned = true;
      cx_.scene.skins.push_back(std::move(skin));
      cx_.scene.nodes[index].skin = int(cx_.scene.skins.size() - 1);
    }
    for (std::size_t mesh = 0; mesh < m_.meshes.size(); ++mesh)
      for (const tinygltf::Primitive& p : m_.meshes[mesh].primitives)
        if (!p.targets.empty() && shape_of_mesh_.count(int(mesh))) {
          warn("meshes[" + std::to_string(mesh) + "]" + mesh_name(mesh) +
               " has morph targets, which quatray does not draw (it shows the base mesh)");
          return;  // once per file
        }
  }

  void animations(const std::string& only, SourceLoc only_loc) {
    bool found = only.empty();
    std::vector<std::string> names;
    for (std::size_t a = 0; a < m_.animations.size(); ++a) {
      const std::string name = doc_.animation_name(a);
      names.push_back(name);
      if (!only.empty() && name != only) continue;
      found = true;
      for (std::size_t c = 0; c < m_.animations[a].channels.size(); ++c) add_channel(a, c);
    }
    if (found) return;
    cx_.diag.error(only_loc, "no animation " + in_quotes(only) + " in " + doc_.path() +
                                 (names.empty() ? " (it has none)" : did_you_mean(only, names)));
  }

 private:
  void add_node(int g, int parent, int depth) {
    // The Document checked every index and that the nodes form trees (no cycles).
    const std::string where = "nodes[" + std::to_string(g) + "]";
    if (depth > kMaxDepth)
      doc_.fail(where + " is nested deeper than " + std::to_string(kMaxDepth) + " levels");
    const tinygltf::Node& source = m_.nodes[g];
    Node node;
    node.name = unique_name(source.name.empty() ? where : source.name, g);
    node.parent = parent;
    node.loc = cx_.scene.nodes[owner_].loc;
    doc_.node_trs(g, node.parent_from_local.translation, node.parent_from_local.rotation,
                  node.parent_from_local.scale);
    if (source.mesh >= 0) node.shape = shape_for_mesh(source.mesh, where);
    const int index = int(cx_.scene.nodes.size());
    scene_node_of_[g] = index;
    cx_.scene.nodes.push_back(node);
    cx_.node_drafts.emplace_back();
    for (int child : source.children) add_node(child, index, depth + 1);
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

  /// A warning about the file ("FILE: warning: ..."), by default on stderr: it still loads.
  void warn(const std::string& what) const {
    const std::string line = located(doc_.path(), {}, "warning", what);
    if (cx_.warn)
      cx_.warn(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  }

  std::string mesh_name(std::size_t mesh) const {
    return m_.meshes[mesh].name.empty() ? "" : " (" + in_quotes(m_.meshes[mesh].name) + ")";
  }

  /// skins[s] with its joints as the scene nodes imported for them.
  Skin skin_of(int s) {
    const tinygltf::Skin& source = m_.skins[s];
    const std::string where = "skins[" + std::to_string(s) + "]";
    if (source.joints.empty()) doc_.fail(where + " has no joints");
    if (source.joints.size() > (1u << 16))
      doc_.fail(where + " has " + std::to_string(source.joints.size()) +
                " joints; quatray reads skins of up to 65536");
    Skin skin;
    skin.loc = cx_.scene.nodes[owner_].loc;
    for (std::size_t j = 0; j < source.joints.size(); ++j) {
      const int g = source.joints[j];
      const std::string joint = where + ".joints[" + std::to_string(j) + "]";
      if (g < 0 || std::size_t(g) >= m_.nodes.size())
        doc_.fail(joint + " refers to nodes[" + std::to_string(g) + "], but the file has " +
                  std::to_string(m_.nodes.size()) + " nodes");
      const auto found = scene_node_of_.find(g);
      if (found == scene_node_of_.end())
        doc_.fail(joint + " is nodes[" + std::to_string(g) +
                  "], which is not a node of the scene the file shows");
      skin.joints.push_back(found->second);
    }
    for (const glm::dmat4& m : gltf::inverse_bind_matrices(doc_, s)) skin.inverse_bind.push_back(m);
    return skin;
  }

  /// Every primitive of a skinned mesh has weights naming joints of its skin; a mesh
  /// whose weights do not sum to 1 is warned about once.
  void check_weights(int mesh, std::size_t joints, const std::string& node) {
    for (std::size_t p = 0; p < m_.meshes[mesh].primitives.size(); ++p) {
      const gltf::Influences in = gltf::read_influences(doc_, mesh, p, joints);
      const std::string where =
          "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(p) + "]";
      if (in.count == 0)
        doc_.fail(where + " has no JOINTS_0 and WEIGHTS_0, but " + node + " skins it");
      if (in.unnormalised == 0 || !warned_meshes_.insert(mesh).second) continue;
      char sum[32];
      std::snprintf(sum, sizeof sum, "%.6g", in.first_sum);
      warn(where + mesh_name(std::size_t(mesh)) + ": the skin weights of " +
           std::to_string(in.unnormalised) + " of " + std::to_string(in.weights.size() / in.count) +
           " vertices do not sum to 1 (vertex " + std::to_string(in.first_unnormalised) + ": " +
           sum + "); each is divided by its sum");
    }
  }

  Context& cx_;
  const gltf::Document& doc_;
  const tinygltf::Model& m_;
  int owner_;
  std::string prefix_;
  std::unordered_map<int, int> scene_node_of_;  ///< glTF node → scene node
  std::unordered_map<int, int> shape_of_mesh_;  ///< glTF mesh → prototype
  std::unordered_set<std::string> used_names_;
  std::unordered_set<int> warned_meshes_;
};

}  // namespace

void expand_import(Context& cx, int owner, const NameRef& file, const NameRef& animation,
                   const NameRef& skin_method) {
  SkinMethod method = SkinMethod::Linear;
  if (skin_method.name == "dual_quaternion")
    method = SkinMethod::DualQuaternion;
  else if (!skin_method.name.empty() && skin_method.name != "linear")
    cx.diag.error(skin_method.loc,
                  in_quotes("skin_method") + " of node " + in_quotes(cx.scene.nodes[owner].name) +
                      " must be linear or dual_quaternion, got " + in_quotes(skin_method.name));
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
  const std::size_t motions_before = cx.scene.motions.size(), skins_before = cx.scene.skins.size();
  try {
    const gltf::Document doc(resolved, cx.access);
    Importer importer(cx, doc, owner);
    importer.nodes();
    importer.skins(method);
    importer.animations(animation.name, animation.loc);
  } catch (const gltf::GltfError& e) {
    // Leave nothing half-imported behind: the scene fails to load anyway, but later
    // checks should not trip over a partial hierarchy.
    cx.scene.nodes.resize(nodes_before), cx.node_drafts.resize(nodes_before);
    cx.scene.shapes.resize(shapes_before), cx.scene.motions.resize(motions_before);
    cx.scene.skins.resize(skins_before);
    cx.diag.error_in_file(file.loc, e.file, e.problem, "imported by " + who + " here");
  }
}

}  // namespace quatray::loading
