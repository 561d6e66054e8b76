#include "load/gltf_document.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "load/gltf_json_integers.hpp"
#include "math/rotation.hpp"
#include "math/transform.hpp"

namespace quatray::gltf {

namespace {

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// Images are not needed for shading here; skipping them keeps loading fast and
/// free of image decoders.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

/// The first line of tinygltf's message, short and printable: it can quote a whole
/// data URI (megabytes) or bytes of a file that is not glTF.
std::string first_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  text = text.substr(0, text.find('\n'));
  constexpr std::size_t kLongest = 160;
  const bool cut = text.size() > kLongest;
  if (cut) {
    text.resize(kLongest);
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xc0) == 0x80)
      text.pop_back();  // not inside a UTF-8 character: drop its start too
    if (!text.empty() && static_cast<unsigned char>(text.back()) >= 0xc0) text.pop_back();
  }
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return cut ? text + "..." : text;
}

/// The JSON of a .glb: its first chunk, when the header says there is one (else the
/// parser reports the broken container).
std::pair<const unsigned char*, std::size_t> glb_json(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) return {nullptr, 0};
  uint32_t length;
  std::memcpy(&length, bytes.data() + 12, 4);
  return {bytes.data() + 20, std::min<std::size_t>(length, bytes.size() - 20)};
}

/// Buffer files are read through this, so that a uri naming a directory or a device
/// (`"uri": "."`) is a located error rather than tinygltf sizing a vector by a
/// directory's seek offset.
struct Reading {
  const ReadAccess& access;
  std::string refused, why;  ///< the path a read was refused for, and why
};

bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                       void* user) {
  Reading& reading = *static_cast<Reading*>(user);
  std::string why = reading.access.refusal(path);
  if (why.empty()) {
    try {
      const std::string bytes = read_input_file(path);
      out->assign(bytes.begin(), bytes.end());
      return true;
    } catch (const InputFileError& e) {
      why = e.what();
    }
  }
  reading.refused = path, reading.why = why;
  if (err) *err += why;
  return false;
}

/// A file that requires an extension quatray does not read would be drawn wrong (or its
/// compressed data read as garbage); KHR_mesh_quantization is read (Document::floats).
void check_required_extensions(const Document& doc) {
  for (const std::string& e : doc.model().extensionsRequired) {
    if (e == "KHR_mesh_quantization") continue;
    const char* what = e == "KHR_draco_mesh_compression" ? " (Draco-compressed meshes)"
                       : e == "EXT_meshopt_compression"  ? " (meshoptimizer-compressed buffers)"
                                                         : "";
    doc.fail("the file requires the extension " + e + what + ", which quatray does not read");
  }
}

/// glTF 2.0 nodes form disjoint strict trees. A node reached along two paths would be
/// copied once per path: 40 nodes each listing the next twice make 2^40 copies.
void check_trees(const Document& doc) {
  const tinygltf::Model& m = doc.model();
  const auto node = [](std::size_t n) { return "nodes[" + std::to_string(n) + "]"; };
  const auto exists = [&](int n, const std::string& who) {
    if (n < 0 || std::size_t(n) >= m.nodes.size())
      doc.fail(who + " refers to " + node(std::size_t(n)) + ", but the file has " +
               std::to_string(m.nodes.size()) + " nodes");
  };
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t p = 0; p < m.nodes.size(); ++p)
    for (int c : m.nodes[p].children) {
      exists(c, node(p) + ".children");
      if (parent[c] == int(p)) doc.fail(node(p) + " lists " + node(c) + " twice as a child");
      if (parent[c] >= 0)
        doc.fail(node(c) + " has two parents, " + node(parent[c]) + " and " + node(p) +
                 " (glTF nodes form trees: one parent at most)");
      parent[c] = int(p);
    }
  for (std::size_t s = 0; s < m.scenes.size(); ++s) {
    const std::string scene = "scenes[" + std::to_string(s) + "]";
    std::vector<bool> listed(m.nodes.size(), false);
    for (int n : m.scenes[s].nodes) {
      exists(n, scene);
      if (listed[n]) doc.fail(scene + " lists " + node(n) + " twice among its roots");
      if (parent[n] >= 0)
        doc.fail(scene + " lists " + node(n) + " as a root, but it is a child of " +
                 node(parent[n]));
      listed[n] = true;
    }
  }
}

}  // namespace

bool is_gltf_path(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

Document::Document(std::string path, const ReadAccess& access)
    : path_(std::move(path)), model_(new tinygltf::Model) {
  std::vector<unsigned char> bytes;
  try {
    const std::string text = read_input_file(path_);
    bytes.assign(text.begin(), text.end());
  } catch (const InputFileError& e) {
    fail(std::string("cannot read the file: ") + e.what());
  }
  std::string error, warning;
  const bool binary = lowercase_extension(path_) == ".glb";
  const auto [json, json_size] =
      binary ? glb_json(bytes) : std::make_pair(bytes.data(), bytes.size());
  if (const std::string problem = oversized_json(json, json_size); !problem.empty()) fail(problem);

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  Reading reading{access, {}, {}};
  loader.SetFsCallbacks({tinygltf::FileExists, tinygltf::ExpandFilePath, read_regular_file,
                         tinygltf::WriteWholeFile, &reading});
  // Buffer URIs are relative to the file's folder, as tinygltf's LoadASCIIFromFile has it.
  const std::string folder = std::filesystem::path(path_).parent_path().string();
  const bool ok = binary ? loader.LoadBinaryFromMemory(model_.get(), &error, &warning, bytes.data(),
                                                       unsigned(bytes.size()), folder)
                         : loader.LoadASCIIFromString(model_.get(), &error, &warning,
                                                      reinterpret_cast<const char*>(bytes.data()),
                                                      unsigned(bytes.size()), folder);
  // Buffers are parsed first and in order, so the ones read are those before the
  // refused one. (Images refused only warn: they are not drawn.)
  if (!ok && !reading.refused.empty() && error.find(reading.refused) != std::string::npos)
    fail("buffers[" + std::to_string(model_->buffers.size()) + "]: its uri names " +
         reading.refused + ": " + reading.why);
  if (!ok && error.find("File not found") != std::string::npos)
    fail("buffers[" + std::to_string(model_->buffers.size()) + "]: " + first_line(error) +
         " (a uri is relative to the glTF file's folder, and must stay within the folders the "
         "scene may read)");
  if (!ok) fail(error.empty() ? "not a glTF 2.0 file" : first_line(error));
  check_required_extensions(*this);
  check_trees(*this);
}

Document::~Document() = default;
Document::Document(Document&&) noexcept = default;

void Document::fail(const std::string& what) const {
  throw GltfError(path_, what);
}

std::string Document::animation_name(std::size_t a) const {
  const std::string& name = model_->animations[a].name;
  return name.empty() ? "animations[" + std::to_string(a) + "]" : name;
}

std::vector<int> Document::root_nodes() const {
  const tinygltf::Model& m = *model_;
  if (!m.scenes.empty()) {
    const int s =
        m.defaultScene >= 0 && std::size_t(m.defaultScene) < m.scenes.size() ? m.defaultScene : 0;
    return m.scenes[s].nodes;  // checked when the file was read
  }
  std::vector<bool> is_child(m.nodes.size(), false);
  for (const auto& node : m.nodes)
    for (int c : node.children)
      if (c >= 0 && std::size_t(c) < m.nodes.size()) is_child[c] = true;
  std::vector<int> roots;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(int(i));
  return roots;
}

void Document::for_each_node_at_rest(
    const std::function<void(int, const glm::dmat4&)>& visit) const {
  // check_trees made every index valid and the nodes trees: no node is its own ancestor.
  std::function<void(int, const Mat4&, int)> walk = [&](int n, const Mat4& parent, int depth) {
    if (depth > 64) fail("nodes[" + std::to_string(n) + "] is nested deeper than 64 levels");
    Trs trs;
    node_trs(n, trs.translation, trs.rotation, trs.scale);
    const Mat4 world = parent * matrix_from_trs(trs);
    visit(n, world);
    for (int child : model_->nodes[n].children) walk(child, world, depth + 1);
  };
  for (int root : root_nodes()) walk(root, Mat4(1.0), 0);
}

void Document::node_trs(int index, glm::dvec3& translation, glm::dquat& rotation,
                        glm::dvec3& scale) const {
  const tinygltf::Node& n = model_->nodes[index];
  const std::string name = "nodes[" + std::to_string(index) + "]";
  translation = glm::dvec3(0.0), rotation = glm::dquat(1, 0, 0, 0), scale = glm::dvec3(1.0);
  if (n.matrix.size() == 16) {
    Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[std::size_t(c) * 4 + r];  // column-major
    const Mat3 linear(m);
    if (std::abs(glm::determinant(linear)) < 1e-12) fail(name + " has a singular matrix");
    const RotationScaleSplit split = split_rotation_scale(linear);
    translation = Vec3(m[3]);
    rotation = split.rotation;
    scale = Vec3(split.upper[0][0], split.upper[1][1], split.upper[2][2]);
    return;
  }
  if (!n.matrix.empty())
    fail(name + " has a matrix of " + std::to_string(n.matrix.size()) +
         " numbers (a glTF matrix has 16)");
  if (n.translation.size() == 3)
    translation = {n.translation[0], n.translation[1], n.translation[2]};
  if (n.scale.size() == 3) scale = {n.scale[0], n.scale[1], n.scale[2]};
  if (n.rotation.size() == 4) {
    // glTF stores [x, y, z, w], scalar last; quatray's quaternions are w first.
    rotation = quat_wxyz(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    for (double c : n.rotation)
      if (!std::isfinite(c)) fail(name + " has a rotation quaternion that is not finite");
    if (is_zero(rotation)) fail(name + " has a zero rotation quaternion");
    rotation = unit_quaternion(rotation);
  }
}

}  // namespace quatray::gltf
