// Triangles of glTF meshes, through the checked accessors of load/gltf_document.
#include <tiny_gltf.h>

#include "geometry/shape_geometry.hpp"
#include "load/gltf_document.hpp"
#include "load/gltf_skin.hpp"
#include "math/transform.hpp"

namespace quatray {

namespace {

/// The triangles of one primitive (TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN); other
/// modes (points, lines) have no surface to trace and give nothing.
std::vector<glm::uvec3> triangles_of(const tinygltf::Primitive& p, std::vector<uint32_t> idx) {
  std::vector<glm::uvec3> out;
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
      out.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < idx.size(); ++i)
      out.push_back(i % 2 ? glm::uvec3(idx[i + 1], idx[i], idx[i + 2])
                          : glm::uvec3(idx[i], idx[i + 1], idx[i + 2]));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) out.emplace_back(idx[0], idx[i], idx[i + 1]);
  }
  return out;
}

ShapePart primitive_part(const gltf::Document& doc, int mesh, std::size_t prim,
                         const Mat4& transform, bool skinned) {
  const tinygltf::Model& m = doc.model();
  const tinygltf::Primitive& p = m.meshes[mesh].primitives[prim];
  const std::string where =
      "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(prim) + "]";
  const auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end()) doc.fail(where + " has no POSITION attribute");
  const std::vector<float> xyz =
      doc.floats(position->second, 3, where + " POSITION", gltf::Document::Use::Positions);
  const std::size_t vertices = xyz.size() / 3;
  std::vector<uint32_t> idx;
  if (p.indices >= 0) {
    idx = doc.indices(p.indices, where + " indices");
    for (uint32_t i : idx)
      if (i >= vertices)
        doc.fail(where + " indices: index " + std::to_string(i) + " is out of range (the " +
                 "primitive has " + std::to_string(vertices) + " vertices)");
  } else {
    for (uint32_t i = 0; i < vertices; ++i) idx.push_back(i);
  }
  ShapePart part;
  part.mesh.triangles = triangles_of(p, idx);
  const Mat3 normal_matrix = glm::transpose(glm::inverse(Mat3(transform)));
  for (std::size_t v = 0; v < vertices; ++v)
    part.mesh.positions.emplace_back(
        transform_point(transform, Vec3(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2])));
  const auto normal = p.attributes.find("NORMAL");
  if (normal != p.attributes.end()) {
    const std::vector<float> n =
        doc.floats(normal->second, 3, where + " NORMAL", gltf::Document::Use::Normals);
    if (n.size() != xyz.size())
      doc.fail(where + " has " + std::to_string(n.size() / 3) + " normals for " +
               std::to_string(vertices) + " positions");
    for (std::size_t v = 0; v < vertices; ++v) {
      const glm::vec3 world(normal_matrix * Vec3(n[3 * v], n[3 * v + 1], n[3 * v + 2]));
      const float length = glm::length(world);
      if (!(length > 0)) {  // a zero normal: shade the primitive with its face normals
        part.mesh.normals.clear();
        break;
      }
      part.mesh.normals.push_back(world / length);
    }
  }
  if (p.material >= 0) {
    if (std::size_t(p.material) >= m.materials.size())
      doc.fail(where + " refers to materials[" + std::to_string(p.material) +
               "], but the file has " + std::to_string(m.materials.size()) + " materials");
    const std::vector<double>& c = m.materials[p.material].pbrMetallicRoughness.baseColorFactor;
    if (c.size() >= 3) part.fixed_color = Color(c[0], c[1], c[2]);  // linear, as ours
  }
  if (skinned) {  // the importer checked the joints against its skin's
    gltf::Influences influences = gltf::read_influences(doc, mesh, prim, 1u << 16);
    part.influences = influences.count;
    part.joints = std::move(influences.joints);
    part.weights = std::move(influences.weights);
  }
  return part;
}

void add_mesh(const gltf::Document& doc, int mesh, const Mat4& transform, ShapeGeometry& out,
              bool skinned = false) {
  if (mesh < 0 || std::size_t(mesh) >= doc.model().meshes.size())
    doc.fail("meshes[" + std::to_string(mesh) + "] does not exist (the file has " +
             std::to_string(doc.model().meshes.size()) + " meshes)");
  for (std::size_t p = 0; p < doc.model().meshes[mesh].primitives.size(); ++p) {
    ShapePart part = primitive_part(doc, mesh, p, transform, skinned);
    if (!part.mesh.triangles.empty()) out.parts.push_back(std::move(part));
  }
}

}  // namespace

ShapeGeometry load_gltf(const std::string& path, int mesh, bool skinned) {
  try {
    const gltf::Document doc(path);
    ShapeGeometry geometry;
    if (mesh >= 0) {
      add_mesh(doc, mesh, Mat4(1.0), geometry, skinned);
    } else {
      // The whole file as one shape: every mesh of its scene where its node puts it.
      doc.for_each_node_at_rest([&](int n, const Mat4& world) {
        const int mesh = doc.model().nodes[n].mesh;
        if (mesh >= 0) add_mesh(doc, mesh, world, geometry);
      });
    }
    if (geometry.parts.empty())
      doc.fail("the file has no triangles to draw (only points or lines)");
    return geometry;
  } catch (const gltf::GltfError& e) {
    throw GeometryError(e.file, e.problem);
  }
}

}  // namespace quatray
