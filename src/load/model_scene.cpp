// A quick look at a glTF model given instead of a scene (`quatray render model.glb`):
// a scene that imports it, with a camera framing its bounds at rest, a light, a
// floor under it, and its animations' length as the animation's duration.
#include "load/model_scene.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>

#include "load/gltf_document.hpp"
#include "load/loader.hpp"
#include "math/transform.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

struct Bounds {
  Vec3 low{std::numeric_limits<double>::infinity()};
  Vec3 high{-std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) { low = glm::min(low, p), high = glm::max(high, p); }
  bool empty() const { return !(low.x <= high.x); }
};

/// The rest-pose bounds of every mesh in the file's scene, from the POSITION
/// accessors' min and max (which glTF requires) carried through the node transforms.
Bounds rest_bounds(const gltf::Document& doc) {
  const tinygltf::Model& m = doc.model();
  Bounds b;
  doc.for_each_node_at_rest([&](int n, const Mat4& world) {
    const int mesh = m.nodes[n].mesh;
    if (mesh >= 0 && std::size_t(mesh) < m.meshes.size())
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
  });
  return b;
}

/// animations[a]'s name as the importer knows it ("animations[a]" when it has none).
std::string animation_name(const gltf::Document& doc, std::size_t a) {
  const std::string& name = doc.model().animations[a].name;
  return name.empty() ? "animations[" + std::to_string(a) + "]" : name;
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

}  // namespace

namespace {
Scene model_scene(const std::string& path, const std::string& animation);
}

Scene load_model_file(const std::string& path, const std::string& animation) {
  try {
    return model_scene(path, animation);
  } catch (const gltf::GltfError& e) {
    throw SceneError{{e.what()}};
  }
}

namespace {
/// The index of the animation the quick look plays: `wanted`, else the first; -1 for none.
int chosen_animation(const gltf::Document& doc, const std::string& wanted) {
  std::vector<std::string> names;
  for (std::size_t a = 0; a < doc.model().animations.size(); ++a) {
    names.push_back(animation_name(doc, a));
    if (names.back() == wanted) return int(a);
  }
  if (wanted.empty()) return names.empty() ? -1 : 0;
  const std::string guess = closest_match(wanted, names);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + in_quotes(n);
  doc.fail("no animation " + in_quotes(wanted) +
           (names.empty()   ? " (the file has none)"
            : guess.empty() ? " (it has " + known + ")"
                            : " (did you mean " + in_quotes(guess) + "?)"));
}

Scene model_scene(const std::string& path, const std::string& wanted) {
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  const gltf::Document doc(absolute);
  const int animation = chosen_animation(doc, wanted);
  Bounds b = rest_bounds(doc);
  if (b.empty()) b.add(Vec3(-1)), b.add(Vec3(1));
  const Vec3 centre = 0.5 * (b.low + b.high);
  const double radius = std::max(1e-6, 0.5 * glm::length(b.high - b.low));
  const double fov = 35;
  // glTF faces +Z with +Y up: look from the front, a little right and above.
  const Vec3 direction = glm::normalize(Vec3(0.55, 0.45, 1.0));
  const Vec3 eye = centre + direction * (radius / std::sin(glm::radians(fov / 2)));
  const double length = animation >= 0 ? animation_length(doc, std::size_t(animation)) : 0.0;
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
  text += "  - {name: floor, shape: plane, material: floor, translate: " +
          vec(Vec3(centre.x, b.low.y, centre.z)) + ", scale: " + std::to_string(radius) + "}\n";
  text += "  - {name: " + quoted(std::filesystem::path(path).stem().string()) +
          ", import: " + quoted(absolute) +
          (animation >= 0 ? ", animation: " + quoted(animation_name(doc, std::size_t(animation)))
                          : std::string()) +
          "}\n";
  try {
    Scene scene = load_scene_text(text, path);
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

}  // namespace quatray
