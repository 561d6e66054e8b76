#include "cli/served_scene.hpp"

#include <sys/stat.h>

#include <utility>

#include "app/kept_scene.hpp"
#include "cli/render_setup.hpp"

namespace quatray {

namespace {

/// What tells a file's versions apart: a save in place changes the size or the
/// modification time (nanoseconds), a save by rename the inode.
struct FileStamp {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  off_t size = 0;
  long long modified_ns = 0;
  bool operator==(const FileStamp& o) const {
    return exists == o.exists && device == o.device && inode == o.inode && size == o.size &&
           modified_ns == o.modified_ns;
  }
};

FileStamp stamp_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {true, st.st_dev, st.st_ino, st.st_size,
          static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

/// What a load depends on besides the files: the parameter values and the language
/// (the folders allowed and the fps are serve's own, the same for every request).
std::string load_key(const Options& o) {
  std::string key = o.lang + '\n';
  for (const std::string& set : o.sets) key += set + '\n';
  return key;
}

}  // namespace

struct ServedScene::Kept {
  std::string key;
  /// The scene file and every file it read, with their stamps.
  std::vector<std::pair<std::string, FileStamp>> files;
  std::unique_ptr<KeptScene> scene;

  bool current(const std::string& wanted) const {
    if (key != wanted) return false;
    for (const auto& [file, stamp] : files)
      if (!(stamp_of(file) == stamp)) return false;
    return true;
  }
};

ServedScene::ServedScene(const Options& served) : device_(embree_config(served)) {}

ServedScene::~ServedScene() = default;

std::unique_ptr<ServedScene::Kept> ServedScene::load(const Options& o) {
  auto kept = std::make_unique<Kept>();
  kept->key = load_key(o);
  // Stamped before it is read: a save during the load makes the next request load again.
  const FileStamp scene_stamp = stamp_of(o.scene);
  auto scene = std::make_shared<const Scene>(load_scene_for_images(o.scene, o));
  kept->files.push_back({o.scene, scene_stamp});
  for (const std::string& file : scene->input_files)
    if (file != o.scene) kept->files.push_back({file, stamp_of(file)});
  kept->scene = std::make_unique<KeptScene>(device_, std::move(scene), &prototypes_);
  // Built now, not at the first use: a scene whose geometry cannot be built fails here.
  kept->scene->posed_at(time_for(kept->scene->scene(), o), fps_for(kept->scene->scene(), o));
  return kept;
}

void ServedScene::with_scene(const Options& o, const Use& use, bool wait) {
  std::unique_lock<std::mutex> lock(using_, std::defer_lock);
  if (!wait && !lock.try_lock()) {
    const std::unique_ptr<Kept> own = load(o);  // posed at time_for(scene, o)
    use(own->scene->scene(), own->scene->instances());
    return;
  }
  if (!lock.owns_lock()) lock.lock();
  if (forgotten_.exchange(false) || !kept_ || !kept_->current(load_key(o))) {
    // The scene replaced lives until its successor is built, so that the successor finds
    // its prototypes in the cache; then what neither uses is dropped.
    std::shared_ptr<Kept> old = std::move(kept_);
    set_latest(nullptr);
    try {
      kept_ = load(o);
      set_latest(kept_);
    } catch (...) {
      old.reset();
      prototypes_.drop_unused();
      throw;
    }
    old.reset();
    prototypes_.drop_unused();
  }
  KeptScene& kept = *kept_->scene;
  kept.posed_at(time_for(kept.scene(), o), fps_for(kept.scene(), o));
  use(kept.scene(), kept.instances());
}

void ServedScene::set_latest(const std::shared_ptr<const Kept>& kept) {
  std::lock_guard<std::mutex> lock(latest_mutex_);
  latest_ = kept;
}

std::shared_ptr<const Scene> ServedScene::kept_scene(const Options& o) {
  std::shared_ptr<const Kept> kept;
  {
    std::lock_guard<std::mutex> lock(latest_mutex_);
    kept = latest_;
  }
  if (!kept || forgotten_ || !kept->current(load_key(o))) return nullptr;
  // The scene shares the Kept's life: a render replacing it meanwhile frees neither.
  return std::shared_ptr<const Scene>(kept, &kept->scene->scene());
}

void ServedScene::forget() {
  forgotten_ = true;
}

}  // namespace quatray
