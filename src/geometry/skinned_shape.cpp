#include "geometry/skinned_shape.hpp"

#include "scene/diagnostics.hpp"

namespace quatray {

SkinnedShape::SkinnedShape(const Scene& scene, int node, const ShapeGeometry& geometry,
                           const std::vector<PosedNode>& bind)
    : skin_(scene.skins[scene.nodes[node].skin]), node_(node) {
  if (skin_.from_gltf()) {
    bind_gltf(scene, geometry);
  } else {
    bind_chain(scene, geometry, bind);
  }
  world_from_bind_.assign(skin_.joints.size(), Mat4(1.0));
  set_pose(bind);
}

void SkinnedShape::bind_gltf(const Scene& scene, const ShapeGeometry& geometry) {
  // The mesh's own coordinates are its bind space: J(t) · inverse bind takes them to
  // the posed world (glTF ignores the skinned node's own transform).
  bind_from_world_ = skin_.inverse_bind;
  for (const ShapePart& part : geometry.parts) {
    SkinBinding b;
    if (part.kind == ShapePart::Kind::Triangles) {
      if (part.influences == 0 ||
          part.weights.size() != part.mesh.positions.size() * std::size_t(part.influences))
        throw scene_error_at(scene, skin_.loc,
                             "the mesh of node " + in_quotes(scene.nodes[node_].name) +
                                 " has no skin weights for its vertices");
      b.influences = part.influences;
      b.joints = part.joints;
      b.weights = part.weights;
      b.rest_positions = part.mesh.positions;
      b.rest_normals = part.mesh.normals;
    }
    parts_.push_back(std::move(b));
  }
}

void SkinnedShape::bind_chain(const Scene& scene, const ShapeGeometry& geometry,
                              const std::vector<PosedNode>& bind) {
  const int node = node_;
  std::vector<Vec3> origins;
  for (int j : skin_.joints) {
    const Mat4& world_from_joint = bind[j].world_from_local;
    origins.push_back(Vec3(world_from_joint[3]));
    bind_from_world_.push_back(glm::inverse(world_from_joint));
    if (origins.size() > 1 && glm::distance(origins.back(), origins[origins.size() - 2]) < 1e-9) {
      const Node& a = scene.nodes[skin_.joints[origins.size() - 2]];
      const Node& b = scene.nodes[j];
      throw scene_error_at(scene, skin_.loc,
                           "joints " + in_quotes(a.name) + " and " + in_quotes(b.name) +
                               " in the skin of node " + in_quotes(scene.nodes[node].name) +
                               " are at the same place at t = 0: a bone needs a length");
    }
  }
  for (const ShapePart& part : geometry.parts)
    parts_.push_back(
        part.kind == ShapePart::Kind::Triangles
            ? bind_to_chain(part.mesh, bind[node].world_from_local, origins, skin_.blend)
            : SkinBinding{});
}

void SkinnedShape::set_pose(const std::vector<PosedNode>& posed) {
  for (std::size_t i = 0; i < skin_.joints.size(); ++i)
    world_from_bind_[i] = posed[skin_.joints[i]].world_from_local * bind_from_world_[i];
  set_skin_pose(pose_, skin_.method, world_from_bind_, posed[node_].world_from_local);
}

void SkinnedShape::deform(std::size_t part, glm::vec3* positions, glm::vec3* normals) const {
  if (parts_[part].size() == 0) return;
  skin_vertices(parts_[part], pose_, positions, normals);
}

}  // namespace quatray
