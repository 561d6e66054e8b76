#pragma once
// The scene `serve` keeps between requests: loaded once for a set of parameter values
// and a language, its Embree prototypes and top level built once, and re-posed for each
// moment asked for (app/kept_scene.hpp), so that dragging the time slider costs a pose
// and a render, not a load and a build. Loading with other values,
// or after any file the scene read changed on disk (its inode, size or modification
// time differs), replaces it. One scene is kept, so memory is that of one scene; a
// reload with other values takes the prototypes whose geometry did not change from the
// scene it replaces (accel/prototype_cache.hpp), so that dragging a parameter slider
// costs a load and a top-level build, not a BVH for every shape.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "accel/device.hpp"
#include "accel/prototype_cache.hpp"
#include "cli/options.hpp"
#include "render/renderer.hpp"

namespace quatray {

class ServedScene {
 public:
  /// `served`: serve's own options (the Embree configuration they ask for).
  explicit ServedScene(const Options& served);
  ~ServedScene();
  ServedScene(const ServedScene&) = delete;
  ServedScene& operator=(const ServedScene&) = delete;

  /// The scene and its instances posed at a moment (with the camera's shutter, as
  /// render_moment poses them): their time() and the nodes then, posed().
  using Use = std::function<void(const Scene&, const InstancedScene&)>;

  /// Calls `use` with the scene `o` asks for (o.scene loaded with o.sets and o.lang, as
  /// load_scene_for_images loads it) posed at time_for(scene, o). Throws what loading
  /// and posing throw. When `wait` is false and another request is using the kept scene,
  /// a scene of this call's own is loaded instead of waiting (a click need not wait for
  /// a full-quality render).
  void with_scene(const Options& o, const Use& use, bool wait = true);

  /// The kept scene if it is the one `o` asks for and its files are unchanged, else null;
  /// never waits for a render using it (what /explain.json reads when it can).
  std::shared_ptr<const Scene> kept_scene(const Options& o);

  /// Forgets the kept scene (a file it reads changed).
  void forget();

 private:
  struct Kept;
  std::unique_ptr<Kept> load(const Options& o);

  Device device_;
  PrototypeCache prototypes_;
  std::mutex using_;  ///< held while a request uses the kept scene
  std::atomic<bool> forgotten_{false};
  std::shared_ptr<Kept> kept_;
  /// kept_ as well, for kept_scene(), under a lock of its own: using_ is held for a render.
  std::mutex latest_mutex_;
  std::shared_ptr<const Kept> latest_;
  void set_latest(const std::shared_ptr<const Kept>& kept);
};

}  // namespace quatray
