#include "geometry/skinned_shape.hpp"

#include "scene/diagnostics.hpp"

namespace quatray {

SkinnedShape::SkinnedShape(const Scene& scene, int node, const ShapeGeometry& geometry,
                           const std::vector<PosedNode>& bind)
    : skin_(scene.skins[scene.nodes[node].skin]), node_(node) {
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
  world_from_bind_.assign(origins.size(), Mat4(1.0));
  for (const ShapePart& part : geometry.parts)
    parts_.push_back(
        part.kind == ShapePart::Kind::Triangles
            ? bind_to_chain(part.mesh, bind[node].world_from_local, origins, skin_.blend)
            : SkinBinding{});
  set_pose(bind);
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
