#pragma once
// Writing small glTF files by hand for tests: binary data goes to a .bin file beside
// the .gltf, each array of numbers becoming a buffer view and an accessor, so that a
// test states nodes, meshes and animations as glTF JSON and knows every value.
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "loader_support.hpp"

namespace quatray::test {

class GltfBuilder {
 public:
  /// An accessor of floats ("SCALAR", "VEC3", "VEC4", "MAT4"); returns its index. min/max are
  /// written for VEC3 (glTF requires them for POSITION).
  int floats(const std::vector<float>& values, const std::string& type) {
    const int components = type == "SCALAR" ? 1
                           : type == "VEC2" ? 2
                           : type == "VEC3" ? 3
                           : type == "MAT4" ? 16
                                            : 4;
    std::string bounds;
    if (type == "VEC3" || type == "SCALAR") {
      std::vector<float> low(components, 1e30f), high(components, -1e30f);
      for (std::size_t i = 0; i < values.size(); ++i) {
        low[i % components] = std::min(low[i % components], values[i]);
        high[i % components] = std::max(high[i % components], values[i]);
      }
      bounds = ", \"min\": " + list(low) + ", \"max\": " + list(high);
    }
    return add(values.data(), values.size() * 4, 5126, values.size() / components, type, bounds);
  }
  /// An accessor of integers of glTF componentType `component` (5120 byte, 5121
  /// unsigned byte, 5122 short, 5123 unsigned short), normalized or not, tightly packed;
  /// min/max are written for VEC3 as the stored integers.
  int integers(const std::vector<int>& values, int component, const std::string& type,
               bool normalized) {
    const int components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    const std::size_t size = component < 5122 ? 1 : 2;
    std::vector<char> bytes(values.size() * size);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const int8_t b = int8_t(values[i]);
      const int16_t h = int16_t(values[i]);
      std::memcpy(&bytes[i * size], size == 1 ? static_cast<const void*>(&b) : &h, size);
    }
    std::string extra = normalized ? ", \"normalized\": true" : "";
    if (type == "VEC3") {
      std::vector<float> low(3, 1e30f), high(3, -1e30f);
      for (std::size_t i = 0; i < values.size(); ++i) {
        low[i % 3] = std::min(low[i % 3], float(values[i]));
        high[i % 3] = std::max(high[i % 3], float(values[i]));
      }
      extra += ", \"min\": " + list(low) + ", \"max\": " + list(high);
    }
    return add(bytes.data(), bytes.size(), component, values.size() / components, type, extra);
  }
  int indices(const std::vector<uint16_t>& values) {
    return add(values.data(), values.size() * 2, 5123, values.size(), "SCALAR", "");
  }

  /// Writes NAME.gltf and NAME.bin into folder; `body` holds the JSON members after
  /// "asset" (nodes, meshes, ...), without the buffers, views and accessors.
  std::string write(const std::string& folder, const std::string& name, const std::string& body,
                    std::size_t truncate_bin_to = std::string::npos) const {
    std::ofstream(folder + "/" + name + ".bin", std::ios::binary)
        .write(bin_.data(), std::streamsize(std::min(truncate_bin_to, bin_.size())));
    std::ostringstream json;
    json << "{\"asset\": {\"version\": \"2.0\"}, " << body;
    if (!bin_.empty())
      json << ", \"buffers\": [{\"uri\": \"" << name << ".bin\", \"byteLength\": " << bin_.size()
           << "}], \"bufferViews\": [" << join(views_) << "], \"accessors\": [" << join(accessors_)
           << "]";
    json << "}";
    const std::string path = folder + "/" + name + ".gltf";
    std::ofstream(path) << json.str();
    return path;
  }

 private:
  int add(const void* data, std::size_t bytes, int component, std::size_t count,
          const std::string& type, const std::string& bounds) {
    while (bin_.size() % 4) bin_.push_back(0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    views_.push_back("{\"buffer\": 0, \"byteOffset\": " + std::to_string(offset) +
                     ", \"byteLength\": " + std::to_string(bytes) + "}");
    accessors_.push_back("{\"bufferView\": " + std::to_string(views_.size() - 1) +
                         ", \"componentType\": " + std::to_string(component) + ", \"count\": " +
                         std::to_string(count) + ", \"type\": \"" + type + "\"" + bounds + "}");
    return int(accessors_.size() - 1);
  }
  static std::string list(const std::vector<float>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
  }
  static std::string join(const std::vector<std::string>& parts) {
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
    return s;
  }

  std::vector<char> bin_;
  std::vector<std::string> views_, accessors_;
};

/// A unit cube's triangles (8 corners, 12 triangles), as a mesh JSON fragment.
inline std::string cube_mesh(GltfBuilder& b, int material = -1) {
  std::vector<float> corners;
  for (int i = 0; i < 8; ++i)
    corners.insert(corners.end(),
                   {i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f});
  const int position = b.floats(corners, "VEC3");
  const int index = b.indices({0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5});
  return "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(position) +
         "}, \"indices\": " + std::to_string(index) +
         (material >= 0 ? ", \"material\": " + std::to_string(material) : std::string()) + "}]}";
}

/// A scene importing `file` under a node named "model".
inline Scene importing(const TempDir& dir, const std::string& file, const std::string& extra = "") {
  const std::string scene = dir.write(
      "scene.yaml", "camera: {}\nnodes:\n  - {name: model, import: " + file + extra + "}\n");
  try {
    return load_scene(scene);
  } catch (const SceneError& e) {
    for (const auto& line : e.messages) UNSCOPED_INFO(line);
    throw;
  }
}

}  // namespace quatray::test
