#pragma once
// Reading glTF 2.0 files (.gltf with external or embedded buffers, and .glb) through
// tinygltf (Debian's libtinygltf-dev), and reading their accessors with every index,
// offset and size checked, so that a bad file gives a message naming the element
// ("accessors[3]: ...") instead of reading out of bounds.
//
// Used by the scene loader (import: nodes, animations, materials, skins) and by the
// geometry stage (mesh triangles, skin weights). Accessors: gltf_accessors.cpp.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

#include "load/input_file.hpp"
#include "scene/located.hpp"

namespace quatray::gltf {

/// A problem with a glTF file; what() is "FILE: error: PROBLEM" (scene/located.hpp: a
/// glTF file has no lines to name).
struct GltfError : std::runtime_error {
  GltfError(std::string file_, std::string problem_)
      : std::runtime_error(located(file_, SourceLoc{}, "error", problem_)),
        file(std::move(file_)),
        problem(std::move(problem_)) {}
  std::string file, problem;
};

/// True for the extensions this module reads: .gltf and .glb (any case).
bool is_gltf_path(const std::string& path);

class Document {
 public:
  /// Parses the file and its buffers (images are not loaded). Throws GltfError, also
  /// for a buffer file `access` refuses (a scene's imports may read only where the scene
  /// may: load/input_file.hpp).
  explicit Document(std::string path, const ReadAccess& access = ReadAccess{});
  ~Document();
  Document(Document&&) noexcept;

  const tinygltf::Model& model() const { return *model_; }
  const std::string& path() const { return path_; }

  /// An error about this file: "FILE: error: WHAT".
  [[noreturn]] void fail(const std::string& what) const;
  /// animations[a]'s name, or "animations[a]" when it has none: how messages and the
  /// quick look name it.
  std::string animation_name(std::size_t a) const;

  /// What an accessor is read for, which decides the integer component types it may
  /// hold besides floats: glTF 2.0 allows normalized (unsigned) bytes and shorts for
  /// rotation keys, KHR_mesh_quantization (when the file uses it) any bytes and shorts
  /// for positions and normalized signed ones for normals; skin weights may be
  /// normalized unsigned bytes or shorts.
  enum class Use { Floats, RotationKeys, Positions, Normals, Weights };
  /// The values of an accessor of `components` (1, 2, 3, 4 or 16) per element as floats
  /// (normalized integers by glTF's formulas, e.g. max(c / 127, -1) for a byte), `what`
  /// naming its use in messages.
  std::vector<float> floats(int accessor, int components, const std::string& what,
                            Use use = Use::Floats) const;
  /// The values of an index accessor (unsigned byte, short or int scalars).
  std::vector<uint32_t> indices(int accessor, const std::string& what) const;
  /// The values of a JOINTS_n accessor: VEC4 of unsigned bytes or shorts.
  std::vector<uint16_t> joint_indices(int accessor, const std::string& what) const;

  /// The nodes of the scene the file shows (its default, else its first; a file without
  /// scenes shows every node no other node has as a child), roots first.
  std::vector<int> root_nodes() const;
  /// A node's local transform as translation, rotation (w, x, y, z) and scale; a
  /// matrix node is split into the three.
  void node_trs(int node, glm::dvec3& translation, glm::dquat& rotation, glm::dvec3& scale) const;
  /// Calls visit(node, world_from_node) for every node of root_nodes()' trees at rest,
  /// parents first. Nesting past 64 levels fails.
  void for_each_node_at_rest(const std::function<void(int, const glm::dmat4&)>& visit) const;

 private:
  std::string path_;
  std::unique_ptr<tinygltf::Model> model_;
};

}  // namespace quatray::gltf
