#pragma once
// Watching the files a scene reads, for `serve`'s live editing: inotify on each file's
// folder (not the file), so that a save which writes a new file and renames it over the
// old one (what most editors do) is seen as well as a write in place. Changes that come
// in a burst (an editor's write, chmod and rename) are reported once, after a short quiet.

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace quatray::serve {

class FileWatcher {
 public:
  /// `on_change` is called from the watcher's thread, once per burst of changes.
  explicit FileWatcher(std::function<void()> on_change);
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  /// Watches exactly these files from now on (paths relative to the working folder or
  /// absolute). Safe to call from `on_change`.
  void watch(const std::vector<std::string>& files);

 private:
  void run();
  bool watched(const std::string& path);

  std::function<void()> on_change_;
  int inotify_ = -1;
  int wake_ = -1;  ///< an eventfd that ends run()
  std::mutex mutex_;
  std::set<std::string> files_;                       ///< absolute, normalised
  std::vector<std::pair<int, std::string>> folders_;  ///< inotify watch → folder
  std::thread thread_;
};

}  // namespace quatray::serve
