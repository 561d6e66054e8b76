// Triangle meshes from OBJ files, through tinyobjloader (Debian's libtinyobjloader-dev),
// and the reading and errors every mesh file format shares.
#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <unordered_map>

#include "geometry/shape_geometry.hpp"
#include "load/input_file.hpp"

namespace quatray {

namespace {
std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

/// tinyobjloader reads "nan" and "inf" as 0 without a word, and face indices past
/// 2^31 wrap (4294967299 becomes 3): every number of the vertex lines must be a finite
/// number and every face index an integer it can hold, first (named by line).
void check_obj_numbers(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.size() < 2) continue;
    const bool face = line[0] == 'f' && (line[1] == ' ' || line[1] == '\t');
    const bool vertex = line[0] == 'v' && (line[1] == ' ' || line[1] == 'n' || line[1] == 't');
    if (!vertex && !face) continue;
    std::istringstream words(line);
    std::string word;
    words >> word;  // v, vn, vt or f
    while (words >> word) {
      if (face) {
        std::istringstream indices(word);
        std::string index;
        while (std::getline(indices, index, '/')) {
          char* end = nullptr;
          errno = 0;
          const long long value = std::strtoll(index.c_str(), &end, 10);
          if (!index.empty() && (end != index.c_str() + index.size() || errno == ERANGE ||
                                 value > INT32_MAX || value < -INT32_MAX))
            bad_mesh(path, "line " + std::to_string(number) + ": face index \"" +
                               index.substr(0, 20) + "\" is out of range");
        }
        continue;
      }
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size() || !std::isfinite(value))
        bad_mesh(path, "line " + std::to_string(number) + ": \"" + word.substr(0, 20) +
                           "\" is not a finite number");
    }
  }
}
}  // namespace

std::string read_mesh_file(const std::string& path) {
  try {
    return read_input_file(path);
  } catch (const InputFileError& e) {
    bad_mesh(path, e.what());
  }
}

void bad_mesh(const std::string& path, const std::string& why) {
  throw GeometryError("cannot read mesh " + path + ": " + why);
}

TriangleMesh load_obj(const std::string& path) {
  const std::string text = read_mesh_file(path);
  check_obj_numbers(path, text);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // From memory, with no material text: quatray uses no OBJ material, so `mtllib` names
  // no file that is read (it could name any file, /dev/zero included).
  if (!reader.ParseFromString(text, "", config)) bad_mesh(path, first_line(reader.Error()));
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const std::size_t vertex_count = attrib.vertices.size() / 3;
  const std::size_t normal_count = attrib.normals.size() / 3;

  TriangleMesh mesh;
  bool all_have_normals = normal_count > 0;
  for (const auto& shape : reader.GetShapes())
    for (const auto& index : shape.mesh.indices)
      all_have_normals = all_have_normals && index.normal_index >= 0;

  // One output vertex per distinct (position, normal) pair.
  std::unordered_map<uint64_t, uint32_t> vertex_of;
  auto vertex = [&](const tinyobj::index_t& index) -> uint32_t {
    if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertex_count)
      bad_mesh(path, "a face refers to vertex " + std::to_string(index.vertex_index + 1) + " of " +
                         std::to_string(vertex_count));
    const int n = all_have_normals ? index.normal_index : -1;
    if (n >= 0 && static_cast<std::size_t>(n) >= normal_count)
      bad_mesh(path, "a face refers to normal " + std::to_string(n + 1) + " of " +
                         std::to_string(normal_count));
    const uint64_t key =
        (static_cast<uint64_t>(index.vertex_index) << 32) | static_cast<uint32_t>(n + 1);
    auto [it, inserted] = vertex_of.emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (inserted) {
      const float* p = &attrib.vertices[3 * index.vertex_index];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        bad_mesh(path, "vertex " + std::to_string(index.vertex_index + 1) + " is not finite");
      mesh.positions.emplace_back(p[0], p[1], p[2]);
      if (n >= 0) {
        const float* q = &attrib.normals[3 * n];
        mesh.normals.push_back(glm::normalize(glm::vec3(q[0], q[1], q[2])));
      }
    }
    return it->second;
  };
  for (const auto& shape : reader.GetShapes()) {
    const auto& indices = shape.mesh.indices;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
      mesh.triangles.push_back(
          {vertex(indices[i]), vertex(indices[i + 1]), vertex(indices[i + 2])});
  }
  if (mesh.triangles.empty()) throw GeometryError("mesh " + path + " has no triangles");
  for (const auto& n : mesh.normals)
    if (!std::isfinite(n.x)) {
      mesh.normals.clear();  // a zero normal in the file: fall back to face normals
      break;
    }
  return mesh;
}

}  // namespace quatray
