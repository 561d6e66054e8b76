#include "scene/gltf_document.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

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

std::string first_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

int components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

/// Where an accessor's elements are: checked against its buffer view and buffer.
struct Span {
  const unsigned char* first;
  std::size_t stride;
  std::size_t count;
};

}  // namespace

bool is_gltf_path(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

Document::Document(std::string path) : path_(std::move(path)), model_(new tinygltf::Model) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  std::string error, warning;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec))
    fail("cannot read the file: " + std::string(ec ? ec.message() : "not a regular file"));
  const bool ok = lowercase_extension(path_) == ".glb"
                      ? loader.LoadBinaryFromFile(model_.get(), &error, &warning, path_)
                      : loader.LoadASCIIFromFile(model_.get(), &error, &warning, path_);
  if (!ok) fail(error.empty() ? "not a glTF 2.0 file" : first_line(error));
}

Document::~Document() = default;
Document::Document(Document&&) noexcept = default;

void Document::fail(const std::string& what) const {
  throw GltfError(path_, what);
}

namespace {

Span locate(const Document& doc, int index, const std::string& what) {
  const tinygltf::Model& m = doc.model();
  const std::string name = "accessors[" + std::to_string(index) + "]";
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    doc.fail(what + " refers to " + name + ", but the file has " +
             std::to_string(m.accessors.size()) + " accessors");
  const tinygltf::Accessor& a = m.accessors[index];
  if (a.sparse.isSparse) doc.fail(name + " (" + what + ") is sparse, which quatray does not read");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
    doc.fail(name + " (" + what + ") refers to bufferViews[" + std::to_string(a.bufferView) +
             "], but the file has " + std::to_string(m.bufferViews.size()) + " buffer views");
  const tinygltf::BufferView& view = m.bufferViews[a.bufferView];
  const std::string view_name = "bufferViews[" + std::to_string(a.bufferView) + "]";
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    doc.fail(view_name + " refers to buffers[" + std::to_string(view.buffer) +
             "], but the file has " + std::to_string(m.buffers.size()) + " buffers");
  const std::vector<unsigned char>& data = m.buffers[view.buffer].data;
  if (view.byteOffset + view.byteLength > data.size())
    doc.fail(view_name + " spans bytes " + std::to_string(view.byteOffset) + " to " +
             std::to_string(view.byteOffset + view.byteLength) + " of buffers[" +
             std::to_string(view.buffer) + "], which has " + std::to_string(data.size()) +
             " (truncated?)");
  const std::size_t element =
      std::size_t(component_bytes(a.componentType)) * std::size_t(components_of(a.type));
  if (element == 0) doc.fail(name + " (" + what + ") has an unknown component type or type");
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  if (a.count > 0 && a.byteOffset + (a.count - 1) * stride + element > view.byteLength)
    doc.fail(name + " (" + what + ") needs " +
             std::to_string(a.byteOffset + (a.count - 1) * stride + element) + " bytes of " +
             view_name + ", which has " + std::to_string(view.byteLength));
  return {data.data() + view.byteOffset + a.byteOffset, stride, a.count};
}

}  // namespace

std::vector<float> Document::floats(int accessor, int components, const std::string& what) const {
  const Span span = locate(*this, accessor, what);
  const tinygltf::Accessor& a = model_->accessors[accessor];
  const std::string name = "accessors[" + std::to_string(accessor) + "]";
  if (components_of(a.type) != components)
    fail(name + " (" + what + ") must be of " + std::to_string(components) +
         " components per element, but is " + type_name(a.type));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    fail(name + " (" + what + ") must hold floats (componentType 5126), got componentType " +
         std::to_string(a.componentType));
  std::vector<float> out(span.count * std::size_t(components));
  for (std::size_t i = 0; i < span.count; ++i)
    std::memcpy(&out[i * components], span.first + i * span.stride, sizeof(float) * components);
  for (float v : out)
    if (!std::isfinite(v)) fail(name + " (" + what + ") holds a value that is not finite");
  return out;
}

std::vector<uint32_t> Document::indices(int accessor, const std::string& what) const {
  const Span span = locate(*this, accessor, what);
  const tinygltf::Accessor& a = model_->accessors[accessor];
  const std::string name = "accessors[" + std::to_string(accessor) + "]";
  if (a.type != TINYGLTF_TYPE_SCALAR)
    fail(name + " (" + what + ") must be SCALAR, but is " + type_name(a.type));
  std::vector<uint32_t> out(span.count);
  for (std::size_t i = 0; i < span.count; ++i) {
    const unsigned char* p = span.first + i * span.stride;
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        out[i] = p[0];
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        out[i] = v;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        std::memcpy(&out[i], p, 4);
        break;
      default:
        fail(name + " (" + what + ") must hold unsigned integers, got componentType " +
             std::to_string(a.componentType));
    }
  }
  return out;
}

std::vector<int> Document::root_nodes() const {
  const tinygltf::Model& m = *model_;
  if (!m.scenes.empty()) {
    const int s =
        m.defaultScene >= 0 && std::size_t(m.defaultScene) < m.scenes.size() ? m.defaultScene : 0;
    for (int n : m.scenes[s].nodes)
      if (n < 0 || std::size_t(n) >= m.nodes.size())
        fail("scenes[" + std::to_string(s) + "] refers to nodes[" + std::to_string(n) +
             "], but the file has " + std::to_string(m.nodes.size()) + " nodes");
    return m.scenes[s].nodes;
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
  std::vector<bool> on_path(model_->nodes.size(), false);
  std::function<void(int, const Mat4&, int)> walk = [&](int n, const Mat4& parent, int depth) {
    const std::string name = "nodes[" + std::to_string(n) + "]";
    if (n < 0 || std::size_t(n) >= model_->nodes.size())
      fail("a node refers to " + name + ", but the file has " +
           std::to_string(model_->nodes.size()) + " nodes");
    if (on_path[n]) fail(name + " is its own ancestor");
    if (depth > 64) fail(name + " is nested deeper than 64 levels");
    on_path[n] = true;
    Trs trs;
    node_trs(n, trs.translation, trs.rotation, trs.scale);
    const Mat4 world = parent * matrix_from_trs(trs);
    visit(n, world);
    for (int child : model_->nodes[n].children) walk(child, world, depth + 1);
    on_path[n] = false;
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
