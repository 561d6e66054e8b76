#pragma once
// A scene node's skin (spec: Skins) bound to its shape's geometry: the weights from
// the bind pose (the scene at t = 0) or from a glTF mesh's JOINTS_n/WEIGHTS_n, and the
// node's parts posed at any moment. Used by
// the renderer's prototypes and by the mesh export alike.
//
// Frames: the posed vertices are in the skinned node's own frame at the moment posed
// (its world transform at that moment inverted), so the node's instance transform,
// whatever it is, puts them where the joints say in the world; at t = 0 they are the
// shape's own vertices.
//
// Depends on scene/ (posing) and geometry/skinning.hpp.

#include <vector>

#include "geometry/skinning.hpp"
#include "scene/pose.hpp"

namespace quatray {

class SkinnedShape {
 public:
  /// Binds node `node`'s skin to `geometry` (the node's shape), posed as `bind` (the
  /// scene at t = 0): a scene skin's chain weights come from that pose; a glTF skin has
  /// its weights in `geometry` and its bind pose in its inverse bind matrices. Throws
  /// SceneError at the skin when two consecutive joints of a chain share an origin at
  /// t = 0 (a bone of no length has no direction to project on).
  SkinnedShape(const Scene& scene, int node, const ShapeGeometry& geometry,
               const std::vector<PosedNode>& bind);

  int node() const { return node_; }
  /// Sets the joints' transforms at one moment (`posed`: every node at that moment).
  void set_pose(const std::vector<PosedNode>& posed);
  /// Part `part`'s vertices at the pose set last, in the node's frame (normals may be
  /// null; the part's count of each). Parts that are not triangles are left alone.
  void deform(std::size_t part, glm::vec3* positions, glm::vec3* normals) const;

 private:
  void bind_chain(const Scene& scene, const ShapeGeometry& geometry,
                  const std::vector<PosedNode>& bind);
  void bind_gltf(const Scene& scene, const ShapeGeometry& geometry);

  const Skin& skin_;
  int node_;
  std::vector<Mat4> bind_from_world_;  ///< per joint: J(0)⁻¹, or its inverse bind matrix
  std::vector<Mat4> world_from_bind_;  ///< per joint, at the pose set last: J(t) · J(0)⁻¹
  std::vector<SkinBinding> parts_;
  SkinPose pose_;
};

}  // namespace quatray
