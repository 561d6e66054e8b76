// Reading a glTF file's accessors with every index, offset and size checked against
// their buffer views and buffers, converting glTF's component types (normalized
// integers by the spec's formulas) to the floats and integers the importer wants.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "load/gltf_document.hpp"

namespace quatray::gltf {

namespace {

/// glTF's accessor types with their components per element; the matrices quatray reads
/// no accessor of are named as unknown.
struct AccessorType {
  int type;
  const char* name;
  int components;
};
constexpr AccessorType kAccessorTypes[] = {
    {TINYGLTF_TYPE_SCALAR, "SCALAR", 1}, {TINYGLTF_TYPE_VEC2, "VEC2", 2},
    {TINYGLTF_TYPE_VEC3, "VEC3", 3},     {TINYGLTF_TYPE_VEC4, "VEC4", 4},
    {TINYGLTF_TYPE_MAT2, nullptr, 4},    {TINYGLTF_TYPE_MAT3, nullptr, 9},
    {TINYGLTF_TYPE_MAT4, "MAT4", 16}};

const char* type_name(int type) {
  for (const AccessorType& t : kAccessorTypes)
    if (t.type == type && t.name) return t.name;
  return "an unknown type";
}

int components_of(int type) {
  for (const AccessorType& t : kAccessorTypes)
    if (t.type == type) return t.components;
  return 0;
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
  const tinygltf::Accessor& accessor;
  std::string label;  ///< "accessors[i] (WHAT)", as messages name it
  const unsigned char* first;
  std::size_t stride;
  std::size_t count;
};

Span locate(const Document& doc, int index, const std::string& what) {
  const tinygltf::Model& m = doc.model();
  const std::string name = "accessors[" + std::to_string(index) + "]";
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    doc.fail(what + " refers to " + name + ", but the file has " +
             std::to_string(m.accessors.size()) + " accessors");
  const tinygltf::Accessor& a = m.accessors[index];
  const std::string label = name + " (" + what + ")";
  if (a.sparse.isSparse) doc.fail(label + " is sparse, which quatray does not read");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
    doc.fail(label + " refers to bufferViews[" + std::to_string(a.bufferView) +
             "], but the file has " + std::to_string(m.bufferViews.size()) + " buffer views");
  const tinygltf::BufferView& view = m.bufferViews[a.bufferView];
  const std::string view_name = "bufferViews[" + std::to_string(a.bufferView) + "]";
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    doc.fail(view_name + " refers to buffers[" + std::to_string(view.buffer) +
             "], but the file has " + std::to_string(m.buffers.size()) + " buffers");
  const std::vector<unsigned char>& data = m.buffers[view.buffer].data;
  if (view.byteLength > data.size() || view.byteOffset > data.size() - view.byteLength)
    doc.fail(view_name + " spans bytes " + std::to_string(view.byteOffset) + " to " +
             std::to_string(view.byteOffset + view.byteLength) + " of buffers[" +
             std::to_string(view.buffer) + "], which has " + std::to_string(data.size()) +
             " (truncated?)");
  const std::size_t element =
      std::size_t(component_bytes(a.componentType)) * std::size_t(components_of(a.type));
  if (element == 0) doc.fail(label + " has an unknown component type or type");
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  // In 64 bits a count of 2^62 wraps around: each step is checked.
  std::size_t needed = 0;
  const bool huge = a.count > 0 && (__builtin_mul_overflow(a.count - 1, stride, &needed) ||
                                    __builtin_add_overflow(needed, element, &needed) ||
                                    __builtin_add_overflow(needed, a.byteOffset, &needed));
  if (huge || needed > view.byteLength)
    doc.fail(label + " has count " + std::to_string(a.count) + ", which needs " +
             (huge ? "more than 2^64" : std::to_string(needed)) + " bytes of " + view_name +
             ", which has " + std::to_string(view.byteLength));
  return {a, label, data.data() + view.byteOffset + a.byteOffset, stride, a.count};
}

bool readable_as(Document::Use use, int type, bool normalized, bool quantized) {
  const bool is_signed =
      type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_SHORT;
  const bool small = is_signed || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                     type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  switch (use) {
    case Document::Use::Floats:
      return false;
    case Document::Use::RotationKeys:
      return small && normalized;
    case Document::Use::Positions:
      return small && quantized;
    case Document::Use::Normals:
      return is_signed && normalized && quantized;
    case Document::Use::Weights:
      return small && !is_signed && normalized;
  }
  return false;
}

const char* accepted(Document::Use use) {
  switch (use) {
    case Document::Use::RotationKeys:
      return "floats or normalized bytes or shorts";
    case Document::Use::Positions:
      return "floats, or bytes or shorts with KHR_mesh_quantization";
    case Document::Use::Normals:
      return "floats, or normalized signed bytes or shorts with KHR_mesh_quantization";
    case Document::Use::Weights:
      return "floats or normalized unsigned bytes or shorts";
    default:
      return "floats (componentType 5126)";
  }
}

/// One component as a float, normalized integers by glTF 2.0's formulas.
float component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t c;
      std::memcpy(&c, p, 1);
      return normalized ? std::max(c / 127.0f, -1.0f) : float(c);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t c;
      std::memcpy(&c, p, 2);
      return normalized ? std::max(c / 32767.0f, -1.0f) : float(c);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t c;
      std::memcpy(&c, p, 2);
      return normalized ? c / 65535.0f : float(c);
    }
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
  }
}

}  // namespace

std::vector<float> Document::floats(int accessor, int components, const std::string& what,
                                    Use use) const {
  const Span span = locate(*this, accessor, what);
  const tinygltf::Accessor& a = span.accessor;
  if (components_of(a.type) != components)
    fail(span.label + " must be of " + std::to_string(components) +
         " components per element, but is " + type_name(a.type));
  const auto& used = model_->extensionsUsed;
  const bool quantized = std::find(used.begin(), used.end(), "KHR_mesh_quantization") != used.end();
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
      !readable_as(use, a.componentType, a.normalized, quantized))
    fail(span.label + " must hold " + accepted(use) + ", got componentType " +
         std::to_string(a.componentType) + (a.normalized ? " normalized" : ""));
  const std::size_t bytes = std::size_t(component_bytes(a.componentType));
  std::vector<float> out(span.count * std::size_t(components));
  for (std::size_t i = 0; i < span.count; ++i)
    for (int k = 0; k < components; ++k)
      out[i * components + k] =
          component(span.first + i * span.stride + k * bytes, a.componentType, a.normalized);
  for (float v : out)
    if (!std::isfinite(v)) fail(span.label + " holds a value that is not finite");
  return out;
}

std::vector<uint32_t> Document::indices(int accessor, const std::string& what) const {
  const Span span = locate(*this, accessor, what);
  const tinygltf::Accessor& a = span.accessor;
  if (a.type != TINYGLTF_TYPE_SCALAR)
    fail(span.label + " must be SCALAR, but is " + type_name(a.type));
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
        fail(span.label + " must hold unsigned integers, got componentType " +
             std::to_string(a.componentType));
    }
  }
  return out;
}

std::vector<uint16_t> Document::joint_indices(int accessor, const std::string& what) const {
  const Span span = locate(*this, accessor, what);
  const tinygltf::Accessor& a = span.accessor;
  if (a.type != TINYGLTF_TYPE_VEC4) fail(span.label + " must be VEC4, but is " + type_name(a.type));
  const bool bytes = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  if ((!bytes && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) || a.normalized)
    fail(span.label + " must hold unsigned bytes or shorts (not normalized), got " +
         "componentType " + std::to_string(a.componentType) + (a.normalized ? " normalized" : ""));
  std::vector<uint16_t> out(span.count * 4);
  for (std::size_t i = 0; i < span.count; ++i)
    for (std::size_t k = 0; k < 4; ++k) {
      const unsigned char* p = span.first + i * span.stride + k * (bytes ? 1 : 2);
      if (bytes)
        out[i * 4 + k] = p[0];
      else
        std::memcpy(&out[i * 4 + k], p, 2);
    }
  return out;
}

}  // namespace quatray::gltf
