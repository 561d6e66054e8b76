#include "geometry/world_mesh.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/skinned_shape.hpp"
#include "geometry/stop.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

/// A prototype's parts as one mesh, each part's vertices after the previous part's.
/// Normals are dropped: the export writes positions and faces only.
TriangleMesh joined(ShapeGeometry geometry) {
  TriangleMesh out;
  for (ShapePart& part : geometry.parts) {
    TriangleMesh& m = part.mesh;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    if (out.positions.empty()) {
      out.positions = std::move(m.positions);
      out.triangles = std::move(m.triangles);
      continue;
    }
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    for (const glm::uvec3& t : m.triangles) out.triangles.push_back(t + base);
  }
  return out;
}

}  // namespace

ShapeGeometry WorldMesh::posed_skin(const Scene& scene, int node,
                                    const std::vector<PosedNode>& bind) const {
  ShapeGeometry geometry = build_scene_shape(scene, scene.nodes[node].shape, SphereAs::Mesh);
  SkinnedShape skin(scene, node, geometry, bind);
  skin.set_pose(posed_);
  for (std::size_t p = 0; p < geometry.parts.size(); ++p)
    skin.deform(p, geometry.parts[p].mesh.positions.data(), nullptr);
  return geometry;
}

namespace {

bool finite(const Mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

glm::vec3 WorldInstance::position(std::size_t v) const {
  return glm::vec3(transform_point(world_from_local, Vec3(mesh->positions[v])));
}

glm::uvec3 WorldInstance::triangle(std::size_t f) const {
  const glm::uvec3 t = mesh->triangles[f];
  return mirrored ? glm::uvec3(t.x, t.z, t.y) : t;
}

WorldMesh::WorldMesh(const Scene& scene, double time)
    : scene_(scene), time_(time), posed_(pose(scene, time)), mesh_of_node_(scene.nodes.size(), -1) {
  std::vector<int> mesh_of_shape(scene.shapes.size(), -1);
  std::vector<PosedNode> bind;  // the scene at t = 0, where skins get their weights
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    if (node.shape < 0) continue;
    int& mesh = node.skin >= 0 ? mesh_of_node_[i] : mesh_of_shape[node.shape];
    if (node.skin >= 0) {  // a mesh of its own, posed as rendering poses it at `time`
      if (bind.empty()) bind = pose(scene, 0.0);
      mesh = static_cast<int>(meshes_.size());
      meshes_.push_back(joined(posed_skin(scene, static_cast<int>(i), bind)));
    } else if (mesh < 0) {
      mesh = static_cast<int>(meshes_.size());
      meshes_.push_back(joined(build_scene_shape(scene, node.shape, SphereAs::Mesh)));
    }
    mesh_of_node_[i] = mesh;
    const std::uint64_t copies =
        node.instance_set < 0 ? 1 : scene.instance_sets[node.instance_set].size();
    instance_count_ += copies;
    vertex_count_ += copies * meshes_[mesh].positions.size();
    triangle_count_ += copies * meshes_[mesh].triangles.size();
  }
}

void WorldMesh::for_each_instance(const std::function<void(const WorldInstance&)>& visit) const {
  WorldInstance instance;
  auto place = [&](const Node& node, int copy, const Mat4& world_from_local) {
    throw_if_stopped();
    if (!finite(world_from_local)) {
      char at[64];
      std::snprintf(at, sizeof at, " at t = %g s", time_);
      throw scene_error_at(scene_, node.loc,
                           "node " + in_quotes(node.name) +
                               (copy < 0 ? "" : " (copy " + std::to_string(copy) + ")") +
                               " has a transform that is not finite" + at);
    }
    instance.name = copy < 0 ? node.name : node.name + "[" + std::to_string(copy) + "]";
    instance.world_from_local = world_from_local;
    instance.mirrored = glm::determinant(Mat3(world_from_local)) < 0;
    visit(instance);
  };
  for (std::size_t i = 0; i < scene_.nodes.size(); ++i) {
    const Node& node = scene_.nodes[i];
    if (node.shape < 0) continue;
    instance.mesh = &meshes_[mesh_of_node_[i]];
    const Mat4& world_from_node = posed_[i].world_from_local;
    if (node.instance_set < 0) {
      place(node, -1, world_from_node);
      continue;
    }
    const InstanceSet& set = scene_.instance_sets[node.instance_set];
    for (std::size_t k = 0; k < set.size(); ++k)
      place(node, static_cast<int>(k), world_from_node * node_from_copy(set, k, time_));
  }
}

}  // namespace quatray
