#pragma once
// The top-level Embree scene: one instance per node with a shape, carrying that
// node's world transform. Per frame, only transforms change and the top level is
// re-committed; prototypes are never rebuilt.

#include <functional>
#include <vector>

#include "accel/prototypes.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// Where an instance is: its transform and what shading derives from it.
struct InstanceFrame {
  glm::mat4 world_from_local{1.0f};
  glm::mat4 local_from_world{1.0f};
  glm::mat3 normal_to_world{1.0f};  ///< inverse transpose of the linear part
};

/// What shading needs to know of one instance (indexed by Embree's instID).
struct InstanceInfo {
  int node = -1;
  int prototype = -1;
  int material = 0;
  InstanceFrame frame;   ///< at the frame's time (or the shutter's opening)
  bool stepped = false;  ///< has motion time steps: use frame_at(time)
};

/// The frame of a world_from_local matrix.
InstanceFrame frame_of(const Mat4& world_from_local);

class InstancedScene {
 public:
  /// Builds a prototype for every shape some node uses and an instance per such node.
  /// With `sequence`, the top level is built for frequent updates (Embree's dynamic,
  /// low-quality build), as an animation re-commits it every frame.
  /// Throws SceneError (naming the shape) when a shape's geometry cannot be built.
  InstancedScene(const Device& device, const Scene& scene, const std::vector<PosedNode>& posed,
                 bool sequence = false);
  ~InstancedScene();
  InstancedScene(const InstancedScene&) = delete;
  InstancedScene& operator=(const InstancedScene&) = delete;

  /// Moves the instances that can move (a node or an ancestor has motion) to their
  /// new poses and re-commits the top level; static instances are left alone.
  void update(const std::vector<PosedNode>& posed);
  std::size_t moving_count() const { return moving_.size(); }

  /// Motion blur: gives every moving instance time steps over the shutter interval
  /// [open, close] as quaternion decompositions, so Embree sweeps rotations along
  /// their true arcs (and lever arms through a constant shift, see motion.cpp).
  /// `posed_at(t)` poses the whole scene at time t. Rays then carry a time in [0, 1].
  void update_shutter(const std::function<std::vector<PosedNode>(double)>& posed_at, double open,
                      double close);
  /// The transform of a stepped instance at a ray's time in [0, 1], as Embree
  /// interpolates it.
  InstanceFrame frame_at(unsigned inst_id, float time) const;
  /// Time steps each moving instance has after the last update_shutter (1: none).
  unsigned time_steps() const { return time_steps_; }

  RTCScene scene() const { return top_; }
  const InstanceInfo& instance(unsigned inst_id) const { return instances_[inst_id]; }
  const Prototype& prototype(int index) const { return prototypes_[index]; }
  std::size_t instance_count() const { return instances_.size(); }
  double prototype_seconds() const { return prototype_seconds_; }
  double top_level_seconds() const { return top_level_seconds_; }

 private:
  void set_transform(unsigned inst_id, const Mat4& world_from_local);
  void commit_top_level();

  const Device& device_;
  RTCScene top_ = nullptr;
  std::vector<Prototype> prototypes_;
  std::vector<InstanceInfo> instances_;
  std::vector<unsigned> moving_;   ///< ids of instances whose transform depends on time
  std::vector<int> node_parents_;  ///< Scene::nodes' parents, for choosing motion pivots
  unsigned time_steps_ = 1;
  double prototype_seconds_ = 0;
  double top_level_seconds_ = 0;
};

}  // namespace quatray
