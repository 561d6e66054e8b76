#include "load/gltf_skin.hpp"

#include <tiny_gltf.h>

#include <cmath>

namespace quatray::gltf {

namespace {

/// The accessor of attribute `name` (e.g. JOINTS_1), or -1.
int attribute(const tinygltf::Primitive& p, const std::string& name) {
  const auto found = p.attributes.find(name);
  return found == p.attributes.end() ? -1 : found->second;
}

/// The sum a vertex's stored weights must have, in the units they are stored in
/// (normalized integers: 255 or 65535), and how far off still counts as that sum.
struct WeightUnit {
  double scale = 1, tolerance = kWeightSumTolerance;
};

WeightUnit weight_unit(const tinygltf::Accessor& a) {
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return {255.0, 0.5};
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) return {65535.0, 0.5};
  return {};
}

}  // namespace

Influences read_influences(const Document& doc, int mesh, std::size_t prim,
                           std::size_t joint_count) {
  const tinygltf::Model& m = doc.model();
  const tinygltf::Primitive& p = m.meshes[mesh].primitives[prim];
  const std::string where =
      "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(prim) + "]";
  Influences out;
  int sets = 0;
  while (attribute(p, "JOINTS_" + std::to_string(sets)) >= 0 ||
         attribute(p, "WEIGHTS_" + std::to_string(sets)) >= 0)
    ++sets;
  if (sets == 0) return out;
  const int position = attribute(p, "POSITION");
  if (position < 0 || std::size_t(position) >= m.accessors.size())
    doc.fail(where + " has skin weights but no usable POSITION attribute");
  const std::size_t vertices = m.accessors[position].count;
  out.count = 4 * sets;
  out.joints.resize(vertices * std::size_t(out.count));
  out.weights.resize(vertices * std::size_t(out.count));
  std::vector<double> sums(vertices, 0.0);
  WeightUnit unit;
  for (int set = 0; set < sets; ++set) {
    const std::string j = "JOINTS_" + std::to_string(set), w = "WEIGHTS_" + std::to_string(set);
    const int ja = attribute(p, j), wa = attribute(p, w);
    if (ja < 0 || wa < 0)
      doc.fail(where + " has " + (ja < 0 ? w : j) + " but no " + (ja < 0 ? j : w) +
               " (each set of four influences needs both)");
    const std::vector<uint16_t> joints = doc.joint_indices(ja, where + " " + j);
    const std::vector<float> weights = doc.floats(wa, 4, where + " " + w, Document::Use::Weights);
    for (const auto& [name, size] : {std::pair{j, joints.size()}, std::pair{w, weights.size()}})
      if (size != 4 * vertices)
        doc.fail(where + " " + name + " has " + std::to_string(size / 4) + " elements for " +
                 std::to_string(vertices) + " positions");
    unit = weight_unit(m.accessors[wa]);
    for (std::size_t v = 0; v < vertices; ++v)
      for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t i = v * std::size_t(out.count) + std::size_t(set) * 4 + k;
        const float weight = weights[v * 4 + k];
        if (!(weight >= 0))
          doc.fail(where + " " + w + ": vertex " + std::to_string(v) + " has weight " +
                   std::to_string(weight) + " (skin weights must not be negative)");
        // An unused slot (weight 0) may name any joint, but glTF says all must be valid.
        if (joints[v * 4 + k] >= joint_count)
          doc.fail(where + " " + j + ": vertex " + std::to_string(v) + " names joint " +
                   std::to_string(joints[v * 4 + k]) + ", but its skin has " +
                   std::to_string(joint_count) + " joints");
        out.joints[i] = joints[v * 4 + k];
        out.weights[i] = weight;
        sums[v] += weight;
      }
  }
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!(sums[v] > 0))
      doc.fail(where + " WEIGHTS_0: vertex " + std::to_string(v) +
               " has all its weights zero (it would follow no joint)");
    // Integer weights sum exactly in their own units; the floats here are c / 255 etc.
    if (std::abs(sums[v] - 1.0) * unit.scale > unit.tolerance && out.unnormalised++ == 0)
      out.first_unnormalised = v, out.first_sum = sums[v];
    for (int k = 0; k < out.count; ++k)
      out.weights[v * std::size_t(out.count) + std::size_t(k)] /= float(sums[v]);
  }
  return out;
}

std::vector<glm::dmat4> inverse_bind_matrices(const Document& doc, int skin) {
  const tinygltf::Skin& s = doc.model().skins[skin];
  const std::string where = "skins[" + std::to_string(skin) + "]";
  std::vector<glm::dmat4> out(s.joints.size(), glm::dmat4(1.0));
  if (s.inverseBindMatrices < 0) return out;
  const std::vector<float> values =
      doc.floats(s.inverseBindMatrices, 16, where + " inverseBindMatrices");
  if (values.size() / 16 < s.joints.size())
    doc.fail(where + " has " + std::to_string(s.joints.size()) + " joints but " +
             std::to_string(values.size() / 16) + " inverseBindMatrices");
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out[i][c][r] = values[i * 16 + std::size_t(c) * 4 + r];
    const std::string which = where + " inverseBindMatrices[" + std::to_string(i) + "]";
    const glm::dvec4 last_row(out[i][0][3], out[i][1][3], out[i][2][3], out[i][3][3]);
    if (glm::length(last_row - glm::dvec4(0, 0, 0, 1)) > 1e-5)
      doc.fail(which + " is not affine (its last row must be 0, 0, 0, 1)");
    out[i][0][3] = out[i][1][3] = out[i][2][3] = 0, out[i][3][3] = 1;
    if (std::abs(glm::determinant(glm::dmat3(out[i]))) < 1e-12) doc.fail(which + " is singular");
  }
  return out;
}

}  // namespace quatray::gltf
