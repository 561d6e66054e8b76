// A quick look at a glTF model given instead of a scene (`quatray render model.glb`):
// a scene that imports it, with a camera framing where its meshes go over the
// animation played, lights, a floor under it, and that animation's length as the
// scene's duration.
#include "load/model_scene.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "load/gltf_document.hpp"
#include "load/gltf_skin.hpp"
#include "load/loader.hpp"
#include "math/transform.hpp"
#include "scene/diagnostics.hpp"
#include "scene/pose.hpp"

namespace quatray {

namespace {

struct Bounds {
  Vec3 low{std::numeric_limits<double>::infinity()};
  Vec3 high{-std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) { low = glm::min(low, p), high = glm::max(high, p); }
  bool empty() const { return !(low.x <= high.x); }
};

/// Adds the corners of meshes[mesh]'s POSITION bounds (the accessors' min and max,
/// which glTF requires) carried through `world`.
void add_mesh_bounds(const gltf::Document& doc, int mesh, const Mat4& world, Bounds& b) {
  const tinygltf::Model& m = doc.model();
  if (mesh < 0 || std::size_t(mesh) >= m.meshes.size()) return;
  for (const auto& p : m.meshes[mesh].primitives) {
    const auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end() || pos->second < 0 ||
        std::size_t(pos->second) >= m.accessors.size())
      continue;
    const auto& a = m.accessors[pos->second];
    if (a.minValues.size() != 3 || a.maxValues.size() != 3) continue;
    for (int corner = 0; corner < 8; ++corner)
      b.add(transform_point(world, Vec3(corner & 1 ? a.maxValues[0] : a.minValues[0],
                                        corner & 2 ? a.maxValues[1] : a.minValues[1],
                                        corner & 4 ? a.maxValues[2] : a.minValues[2])));
  }
}

/// The rest-pose bounds of every mesh in the file's scene.
Bounds rest_bounds(const gltf::Document& doc) {
  Bounds b;
  doc.for_each_node_at_rest(
      [&](int n, const Mat4& world) { add_mesh_bounds(doc, doc.model().nodes[n].mesh, world, b); });
  return b;
}

/// Moments sampled over the animation, and at most this many vertices of a skinned
/// mesh posed at each (every k-th beyond): enough to frame it, bounded in time.
constexpr int kFramingMoments = 48;
constexpr std::size_t kFramingVertices = 50000;

/// `b` grown to where the imported meshes reach over [0, length]: a mesh node's bounds
/// through its world transform at each moment, a skinned mesh's vertices posed by
/// glTF's linear-blend formula Σ wᵢ Jᵢ(t) IBMᵢ v (dual quaternions stay within a hair).
Bounds animated_bounds(const gltf::Document& doc, const Scene& scene, double length, Bounds b) {
  struct Skinned {
    int node;
    std::vector<std::vector<float>> positions;
    std::vector<gltf::Influences> influences;
  };
  std::vector<Skinned> skinned;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    if (node.skin < 0 || node.shape < 0 || !scene.skins[node.skin].from_gltf()) continue;
    const int mesh = scene.shapes[node.shape].gltf_mesh;
    Skinned s{int(i), {}, {}};
    for (std::size_t p = 0; p < doc.model().meshes[mesh].primitives.size(); ++p) {
      const auto& attributes = doc.model().meshes[mesh].primitives[p].attributes;
      s.positions.push_back(
          doc.floats(attributes.at("POSITION"), 3, "POSITION", gltf::Document::Use::Positions));
      s.influences.push_back(
          gltf::read_influences(doc, mesh, p, scene.skins[node.skin].joints.size()));
    }
    skinned.push_back(std::move(s));
  }
  std::vector<Mat4> joint_matrices;
  for (int k = 0; k < kFramingMoments; ++k) {
    const std::vector<PosedNode> posed = pose(scene, length * k / (kFramingMoments - 1));
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
      const Node& node = scene.nodes[i];
      if (node.shape >= 0 && node.skin < 0 && scene.shapes[node.shape].gltf_mesh >= 0 &&
          scene.shapes[node.shape].file == doc.path())
        add_mesh_bounds(doc, scene.shapes[node.shape].gltf_mesh, posed[i].world_from_local, b);
    }
    for (const Skinned& s : skinned) {
      const Skin& skin = scene.skins[scene.nodes[s.node].skin];
      joint_matrices.clear();
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        joint_matrices.push_back(posed[skin.joints[j]].world_from_local * skin.inverse_bind[j]);
      for (std::size_t p = 0; p < s.positions.size(); ++p) {
        const std::vector<float>& xyz = s.positions[p];
        const gltf::Influences& in = s.influences[p];
        const std::size_t n = xyz.size() / 3;
        const std::size_t step = std::max<std::size_t>(1, n / kFramingVertices);
        for (std::size_t v = 0; v < n; v += step) {
          Mat4 m(0.0);
          for (int c = 0; c < in.count; ++c) {
            const std::size_t at = v * std::size_t(in.count) + std::size_t(c);
            m += double(in.weights[at]) * joint_matrices[in.joints[at]];
          }
          b.add(transform_point(m, Vec3(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2])));
        }
      }
    }
  }
  return b;
}

/// The last key time of animations[a]: how long the quick look animates.
double animation_length(const gltf::Document& doc, std::size_t a) {
  double end = 0;
  const auto& accessors = doc.model().accessors;
  for (const auto& sampler : doc.model().animations[a].samplers)
    if (sampler.input >= 0 && std::size_t(sampler.input) < accessors.size() &&
        accessors[sampler.input].maxValues.size() == 1)
      end = std::max(end, accessors[sampler.input].maxValues[0]);
  return end;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string vec(const Vec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", v.x, v.y, v.z);
  return text;
}

/// The index of the animation the quick look plays: `wanted`, else the first; -1 for none.
int chosen_animation(const gltf::Document& doc, const std::string& wanted) {
  std::vector<std::string> names;
  for (std::size_t a = 0; a < doc.model().animations.size(); ++a) {
    names.push_back(doc.animation_name(a));
    if (names.back() == wanted) return int(a);
  }
  if (wanted.empty()) return names.empty() ? -1 : 0;
  const std::string guess = did_you_mean(wanted, names);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + in_quotes(n);
  doc.fail("no animation " + in_quotes(wanted) +
           (names.empty()   ? " (the file has none)"
            : guess.empty() ? " (it has " + known + ")"
                            : guess));
}

/// Where the camera looks from and at, and where the floor lies, to frame `b`.
struct Framing {
  Vec3 eye, centre, floor;
  double radius;
};

Framing framing(const Bounds& b) {
  Framing f;
  f.centre = 0.5 * (b.low + b.high);
  f.radius = std::max(1e-6, 0.5 * glm::length(b.high - b.low));
  const double fov = 35;
  // glTF faces +Z with +Y up: look from the front, a little right and above.
  const Vec3 direction = glm::normalize(Vec3(0.55, 0.45, 1.0));
  f.eye = f.centre + direction * (f.radius / std::sin(glm::radians(fov / 2)));
  f.floor = Vec3(f.centre.x, b.low.y, f.centre.z);
  return f;
}

/// The made-up scene's text, framing `b`.
std::string scene_text(const std::string& path, const std::string& absolute, const Bounds& b,
                       double length, const std::string& animation) {
  const Framing f = framing(b);
  const Vec3 &eye = f.eye, &centre = f.centre;
  const double radius = f.radius;
  std::string text;
  text += "output: {width: 960, height: 540, samples: 16}\n";
  text += "camera: {position: " + vec(eye) + ", look_at: " + vec(centre) + ", fov: 35}\n";
  text += "background: {top: [0.55, 0.65, 0.8], bottom: [0.93, 0.94, 0.96]}\n";
  text += "ambient: 0.15\n";
  text += "lights:\n  - {type: directional, direction: [-0.5, -1.5, -1], intensity: 0.85}\n";
  text += "  - {type: directional, direction: [0.8, -0.4, 0.6], intensity: 0.3, shadows: false}\n";
  if (length > 0) text += "animation: {duration: " + std::to_string(length) + ", fps: 30}\n";
  text +=
      "materials:\n  floor: {color: [0.8, 0.8, 0.82], color2: [0.7, 0.71, 0.74], pattern: "
      "checker, scale: 1}\n";
  text += "nodes:\n";
  text += "  - {name: floor, shape: plane, material: floor, translate: " + vec(f.floor) +
          ", scale: " + std::to_string(radius) + "}\n";
  text += "  - {name: " + quoted(std::filesystem::path(path).stem().string()) +
          ", import: " + quoted(absolute) +
          (animation.empty() ? std::string() : ", animation: " + quoted(animation)) + "}\n";
  return text;
}

Scene loaded(const std::string& text, const std::string& path, const WarningSink& warn) {
  try {
    LoadOptions options;
    options.warn = warn;
    Scene scene = load_scene_text(text, path, options);
    scene.name = std::filesystem::path(path).stem().string();
    scene.quick_look = true;
    return scene;
  } catch (const SceneError& e) {
    // The messages point into the made-up scene; keep only those about the file.
    SceneError about_the_file;
    for (const auto& line : e.messages)
      if (line.find(": note: imported by") == std::string::npos)
        about_the_file.messages.push_back(line);
    throw about_the_file;
  }
}

}  // namespace

Scene load_model_file(const std::string& path, const std::string& wanted, const WarningSink& warn) {
  try {
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    const gltf::Document doc(absolute);
    const int chosen = chosen_animation(doc, wanted);
    const std::string animation = chosen >= 0 ? doc.animation_name(std::size_t(chosen)) : "";
    const double length = chosen >= 0 ? animation_length(doc, std::size_t(chosen)) : 0.0;
    Bounds b = rest_bounds(doc);
    if (b.empty()) b.add(Vec3(-1)), b.add(Vec3(1));
    Scene scene = loaded(scene_text(path, absolute, b, length, animation), path, warn);
    if (length <= 0 && scene.skins.empty()) return scene;
    // Framed on the whole animation (skins posed, not only their nodes' rest places):
    // the camera and the floor move to where the model goes (the floor is nodes[0]).
    const Framing f = framing(animated_bounds(doc, scene, length, b));
    scene.camera.position = f.eye, scene.camera.look_at = f.centre;
    scene.nodes[0].parent_from_local.translation = f.floor;
    scene.nodes[0].parent_from_local.scale = Vec3(f.radius);
    return scene;
  } catch (const gltf::GltfError& e) {
    throw SceneError{{e.what()}};
  }
}

}  // namespace quatray
