#pragma once
// A loaded scene kept with its Embree prototypes and top level between images, for the
// front ends that make many images of one scene (`serve` between requests, the Python
// module between render() calls): built once, at the first moment asked for, then
// re-posed for each moment (what `animate` does between frames), so that another time
// costs a pose and a render, not a build. The image's size and samples need nothing
// rebuilt; another parameter value is another scene (a new load, a new KeptScene).
// Each image is what render_moment makes for the same moment, pixel for pixel.

#include <memory>
#include <vector>

#include "accel/instances.hpp"
#include "scene/pose.hpp"

namespace quatray {

class KeptScene {
 public:
  /// Keeps `scene` (loaded for images, as load_scene_for_images loads it); builds
  /// nothing until the first posed_at. With a `cache`, prototypes of geometry built
  /// before (by an earlier load of the scene with other parameter values) are taken from
  /// it. The device and the cache must outlive this object.
  KeptScene(const Device& device, std::shared_ptr<const Scene> scene,
            PrototypeCache* cache = nullptr);
  ~KeptScene();
  KeptScene(const KeptScene&) = delete;
  KeptScene& operator=(const KeptScene&) = delete;

  const Scene& scene() const { return *scene_; }
  /// The instances, posed by the last posed_at.
  const InstancedScene& instances() const { return *instances_; }

  /// Poses the instances at t as render_moment poses them (built at t the first time;
  /// with the camera's shutter, over [t, t + shutter / fps]) and returns the scene posed
  /// at t. Throws what building and posing throw (SceneError, Interrupted); a failure
  /// half-way leaves nothing half-posed: the next call builds afresh.
  const std::vector<PosedNode>& posed_at(double t, double fps);

  /// Times the prototypes and top level were built (1 after the first posed_at, unless
  /// a failure made a rebuild): what tests check to see the build was kept.
  int builds() const { return builds_; }

 private:
  const Device& device_;
  std::shared_ptr<const Scene> scene_;
  PrototypeCache* cache_ = nullptr;
  std::unique_ptr<InstancedScene> instances_;
  int builds_ = 0;
};

}  // namespace quatray
