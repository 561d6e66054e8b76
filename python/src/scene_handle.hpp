#pragma once
// A loaded scene as Python holds it: immutable once loaded (a new --set value is a new
// load, so a new handle), with its Embree prototypes and top level kept between renders
// (app/kept_scene.hpp) on a device all handles share. Copies share one state, so that a
// render in progress keeps its scene whatever Python does with the object meanwhile.

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "accel/instances.hpp"
#include "scene/pose.hpp"

namespace quatray::python {

class SceneHandle {
 public:
  explicit SceneHandle(Scene scene);

  const Scene& scene() const;

  /// The labels' markup and fonts, checked before the first image, as the command line
  /// checks them before any (load_scene_for_images). Called off the GIL.
  void check_for_images() const;

  using Use = std::function<void(const InstancedScene&, const std::vector<PosedNode>&)>;
  /// Calls `use` with the kept instances posed at t (built at the first call) and the
  /// scene posed at t. One call at a time uses them: another thread's waits, and throws
  /// Interrupted if `stop` is raised while it waits. Called off the GIL.
  void with_instances(double t, const std::atomic<bool>& stop, const Use& use) const;

  /// Times the instances were built: 1 after any number of renders (0 before the first).
  int builds() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace quatray::python
