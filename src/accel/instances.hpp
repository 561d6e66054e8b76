#pragma once
// The top-level Embree scene: one instance per node with a shape (and one per copy
// of a node's scatter or instances), carrying its world transform. Per frame only
// the transforms of instances that can move change and the top level is
// re-committed; prototypes are never rebuilt.

#include <memory>
#include <optional>
#include <vector>

#include "accel/prototype_cache.hpp"
#include "accel/prototypes.hpp"
#include "geometry/skinned_shape.hpp"
#include "scene/diagnostics.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// World coordinates (positions, scales, a camera's reach) beyond this are scene
/// errors: Embree (whose Debian build asserts) takes no ray or bound beyond 1.8e18,
/// and an instance's ray in its own frame is the world ray divided by its scale.
constexpr double kMaxTraceCoordinate = 1e8;
/// An instance whose transform shrinks some direction below this is not drawn: so
/// that its own-frame rays stay below Embree's 1.8e18 for any world ray within
/// kMaxTraceCoordinate (and a zero scale, singular, never reaches Embree).
constexpr double kMinTraceScale = 1e-8;

/// What shading needs to know of one instance (indexed by Embree's instID). Kept
/// small: a million instances cost some 70 MB here.
struct InstanceInfo {
  int node = -1;
  int copy = -1;  ///< index in the node's instance set; -1: the node itself
  int prototype = -1;
  int material = 0;
  glm::mat4x3 world_from_local{1.0f};  ///< at the frame's time (or the shutter's opening)
  bool stepped = false;                ///< has motion time steps: use frame_at(time)
  bool hidden = false;                 ///< disabled: zero-size (singular) at this moment
};

/// Where building and posing the instances spent their time, in seconds (the bench's
/// stages). Posing and setting transforms are the last pose_at's (or the build's).
struct InstanceTimes {
  double prototypes = 0;  ///< building every prototype's geometry and BVH, deforming skins
  double create = 0;      ///< making the Embree instances and attaching them to the top level
  double pose = 0;        ///< posing the nodes (scene/pose.hpp)
  double transforms = 0;  ///< working out every moving instance's transform, given to Embree
  double commit = 0;      ///< building the top-level BVH
};

class InstancedScene {
 public:
  /// Builds a prototype for every shape some node uses and the instances, posed at
  /// `time` (as pose_at(time)). With `sequence`, the top level is built for frequent
  /// updates (Embree's dynamic, low-quality build), as an animation re-commits it every
  /// frame. Throws SceneError (naming the shape) when a shape's geometry cannot be built,
  /// or (naming the node) when a transform is out of range. The scene must outlive this
  /// object. With a `cache`, prototypes of geometry built before are taken from it (and
  /// new ones left in it); the cache need not outlive this object.
  InstancedScene(const Device& device, const Scene& scene, double time = 0.0, bool sequence = false,
                 PrototypeCache* cache = nullptr);
  ~InstancedScene();
  InstancedScene(const InstancedScene&) = delete;
  InstancedScene& operator=(const InstancedScene&) = delete;

  /// Poses the scene at `time`: every node (posed(), what the camera, labels and explain
  /// read), and the instances that can move (a node or an ancestor has motion, or a
  /// scatter spins), skinned meshes deformed, refitted and re-committed, then the top
  /// level. With `shutter` > 0 seconds, moving instances get time steps over
  /// [time, time + shutter] as quaternion decompositions, so Embree sweeps rotations
  /// along their true arcs (motion blur, motion.cpp), and skins vertex buffers at the
  /// same steps; rays then carry a time in [0, 1]. Posing again at the same moment and
  /// shutter does nothing. Throws SceneError for a transform out of range, and then
  /// must not be traced until posed again.
  const std::vector<PosedNode>& pose_at(double time, double shutter = 0);
  /// The nodes at the last pose_at's time, indexed like scene.nodes.
  const std::vector<PosedNode>& posed() const { return posed_; }
  double time() const { return time_; }

  RTCScene scene() const { return top_; }
  const InstanceInfo& instance(unsigned inst_id) const { return instances_[inst_id]; }
  const Prototype& prototype(int index) const { return *prototypes_[index]; }
  std::size_t instance_count() const { return instances_.size(); }
  /// Prototypes built: one per shape that some node uses, however many nodes use it.
  std::size_t prototype_count() const { return prototypes_.size(); }
  const InstanceTimes& times() const { return times_; }
  /// The world_from_local of a stepped instance at a ray's time in [0, 1], as Embree
  /// interpolates it.
  glm::mat4x3 frame_at(unsigned inst_id, float time) const;
  /// Time steps each moving instance has after the last pose_at (1: no shutter).
  unsigned time_steps() const { return time_steps_; }

 private:
  Mat4 world_from_local(const InstanceInfo& info, const std::vector<PosedNode>& posed,
                        double time) const;
  Quat world_rotation(const InstanceInfo& info, const std::vector<PosedNode>& posed,
                      double time) const;
  void add_instance(int node, int copy, int prototype, int material, bool moves);
  /// Moves the moving instances to posed_ at `time`, deforms the skins, commits.
  void update(double time);
  /// The same over the shutter [open, close] (motion.cpp).
  void update_shutter(double open, double close);
  void set_transform(unsigned inst_id, const Mat4& world_from_local, double time);
  /// Whether a transform can be drawn: false when it is (nearly) singular; throws
  /// SceneError when it is not finite or reaches beyond kMaxTraceCoordinate.
  bool traceable(const InstanceInfo& info, const Mat4& world_from_local, double time) const;
  void set_hidden(unsigned inst_id, bool hidden);
  void set_motion_steps(unsigned inst_id, const std::vector<std::vector<PosedNode>>& poses,
                        const std::vector<double>& times);
  void commit_top_level();
  /// The constructor's second half: instances, their transforms, the commit.
  void build_top_level(double time, bool sequence, const std::vector<int>& prototype_of_node);
  /// A skinned node's own prototype (no other node shares its deformed vertices).
  int add_skinned_prototype(int node, const std::vector<PosedNode>& bind);
  /// Deforms every skinned prototype to `poses`, one Embree time step per pose (evenly
  /// over the shutter), and re-commits it (before the top level).
  void deform_skins(const std::vector<std::vector<PosedNode>>& poses);

  const Device& device_;
  const Scene& scene_;
  RTCScene top_ = nullptr;
  /// Shared with a PrototypeCache (and so with other InstancedScenes) when one was given;
  /// a skinned node's own is never shared.
  std::vector<std::shared_ptr<Prototype>> prototypes_;
  std::vector<InstanceInfo> instances_;
  std::vector<unsigned> moving_;  ///< ids of instances whose transform depends on time
  std::vector<SkinnedShape> skins_;
  std::vector<int> skin_prototypes_;  ///< parallel to skins_
  std::vector<PosedNode> posed_;      ///< the nodes at time_
  double time_ = 0;
  /// The shutter the instances are posed over at time_; unset: not posed (a pose failed).
  std::optional<double> shutter_;
  unsigned time_steps_ = 1;
  InstanceTimes times_;
};

}  // namespace quatray
