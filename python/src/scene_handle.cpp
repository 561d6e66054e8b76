#include "scene_handle.hpp"

#include <chrono>
#include <mutex>

#include "app/kept_scene.hpp"
#include "geometry/stop.hpp"
#include "overlay/labels.hpp"

namespace quatray::python {

namespace {

/// The Embree device every scene renders with, made at the first render and freed with
/// the last scene that rendered (a device of its own per scene would hold a thread pool
/// each).
std::shared_ptr<Device> shared_device() {
  static std::mutex mutex;
  static std::weak_ptr<Device> device;
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<Device> d = device.lock();
  if (!d) device = d = std::make_shared<Device>();
  return d;
}

/// How often a render waiting for another thread's render of the same scene looks at
/// its stop flag.
constexpr auto kStopCheck = std::chrono::milliseconds(20);

}  // namespace

struct SceneHandle::State {
  std::shared_ptr<const Scene> scene;
  std::once_flag labels_checked;
  std::timed_mutex using_kept;  ///< held while a render poses and traces the instances
  std::shared_ptr<Device> device;
  std::unique_ptr<KeptScene> kept;  ///< declared after the device: freed before it
  std::atomic<int> builds{0};
};

SceneHandle::SceneHandle(Scene scene) : state_(std::make_shared<State>()) {
  state_->scene = std::make_shared<const Scene>(std::move(scene));
}

const Scene& SceneHandle::scene() const {
  return *state_->scene;
}

void SceneHandle::check_for_images() const {
  std::call_once(state_->labels_checked, [&] { check_labels(*state_->scene); });
}

void SceneHandle::with_instances(double t, const std::atomic<bool>& stop, const Use& use) const {
  const std::shared_ptr<State> state = state_;
  std::unique_lock<std::timed_mutex> lock(state->using_kept, std::defer_lock);
  while (!lock.try_lock_for(kStopCheck))
    if (stop) throw Interrupted();
  if (!state->kept) {
    state->device = shared_device();
    state->kept = std::make_unique<KeptScene>(*state->device, state->scene);
  }
  const std::vector<PosedNode> posed = state->kept->posed_at(t, state->scene->animation.fps);
  state->builds = state->kept->builds();
  use(state->kept->instances(), posed);
}

int SceneHandle::builds() const {
  return state_->builds;
}

}  // namespace quatray::python
