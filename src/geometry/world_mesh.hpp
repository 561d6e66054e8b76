#pragma once
// The scene at one moment as triangles in world space, for `quatray export`: every
// instance (a node with a shape, or each copy of a node's scatter or instances) in the
// order `explain` lists them, each with its prototype's triangles. A prototype is built
// once per shape, as rendering builds it, except that spheres are tessellated
// (build_scene_shape with SphereAs::Mesh), and that a skinned node has a mesh of its
// own, deformed to the moment (geometry/skinned_shape.hpp). Nothing is stored per
// instance: a world position is worked out when it is asked for, so a million copies
// of a big mesh cost the prototypes and the nodes' poses, not a mesh each.
//
// Depends on scene/ (posing) and geometry/ (building); knows nothing of file formats.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/shape_geometry.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// One instance placed in the world.
struct WorldInstance {
  std::string name;                    ///< the node's; copy k of a scatter is "<node>[k]"
  const TriangleMesh* mesh = nullptr;  ///< the prototype, its parts joined in order
  Mat4 world_from_local{1.0};
  bool mirrored = false;  ///< det < 0: the transform turns faces inside out

  /// Vertex v of the prototype in world space (worked out in double, kept as float).
  glm::vec3 position(std::size_t v) const;
  /// Triangle f's vertex indices into the prototype, counter-clockwise seen from outside
  /// in the world: a mirrored instance has each triangle's last two vertices swapped.
  glm::uvec3 triangle(std::size_t f) const;
};

class WorldMesh {
 public:
  /// Builds the prototype of every shape a node uses and poses the scene at `time`
  /// seconds. Throws SceneError (at the shape) when a shape's geometry cannot be built.
  WorldMesh(const Scene& scene, double time);

  std::uint64_t instance_count() const { return instance_count_; }
  std::uint64_t vertex_count() const { return vertex_count_; }
  std::uint64_t triangle_count() const { return triangle_count_; }

  /// Calls `visit` for each instance, in explain order: nodes in scene order, where a
  /// node with a scatter or instances gives its copies k = 0..n-1 (the node itself is
  /// not drawn then, as in rendering) and a node without a shape gives nothing. Throws
  /// SceneError at the node when a transform is not finite, and Interrupted
  /// (geometry/stop.hpp) on a stop request.
  void for_each_instance(const std::function<void(const WorldInstance&)>& visit) const;

 private:
  const Scene& scene_;
  double time_;
  std::vector<PosedNode> posed_;
  /// Node `node`'s shape deformed by its skin at time_, in the node's frame.
  ShapeGeometry posed_skin(const Scene& scene, int node, const std::vector<PosedNode>& bind) const;

  /// Per node, an index into meshes_ (a skinned node has its own); -1: no shape.
  std::vector<int> mesh_of_node_;
  std::vector<TriangleMesh> meshes_;  ///< positions and triangles only (no normals)
  std::uint64_t instance_count_ = 0, vertex_count_ = 0, triangle_count_ = 0;
};

}  // namespace quatray
