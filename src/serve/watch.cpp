#include "serve/watch.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace quatray::serve {

namespace fs = std::filesystem;

namespace {

constexpr uint32_t kFolderEvents =
    IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_MODIFY | IN_ATTRIB;
/// How long a burst of events must stay quiet before it is reported.
constexpr int kQuietMilliseconds = 60;

std::string normal_path(const std::string& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal().string();
}

}  // namespace

FileWatcher::FileWatcher(std::function<void()> on_change) : on_change_(std::move(on_change)) {
  inotify_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  wake_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (inotify_ < 0 || wake_ < 0) throw std::runtime_error("cannot watch files (inotify)");
  thread_ = std::thread([this] { run(); });
}

FileWatcher::~FileWatcher() {
  const uint64_t one = 1;
  (void)!::write(wake_, &one, sizeof one);
  thread_.join();
  ::close(inotify_);
  ::close(wake_);
}

void FileWatcher::watch(const std::vector<std::string>& files) {
  std::lock_guard<std::mutex> lock(mutex_);
  files_.clear();
  std::set<std::string> folders;
  for (const std::string& file : files) {
    const std::string path = normal_path(file);
    files_.insert(path);
    folders.insert(fs::path(path).parent_path().string());
  }
  for (const auto& [wd, folder] : folders_)
    if (!folders.count(folder)) ::inotify_rm_watch(inotify_, wd);
  folders_.clear();
  // Adding a folder watched already returns its descriptor again.
  for (const std::string& folder : folders) {
    const int wd = ::inotify_add_watch(inotify_, folder.c_str(), kFolderEvents);
    if (wd >= 0) folders_.emplace_back(wd, folder);
  }
}

bool FileWatcher::watched(const std::string& path) {
  return files_.count(fs::path(path).lexically_normal().string()) > 0;
}

void FileWatcher::run() {
  alignas(inotify_event) char buffer[16384];
  bool pending = false;
  for (;;) {
    pollfd fds[2] = {{inotify_, POLLIN, 0}, {wake_, POLLIN, 0}};
    const int ready = ::poll(fds, 2, pending ? kQuietMilliseconds : -1);
    if (ready < 0) continue;  // EINTR: a signal for the main thread
    if (fds[1].revents) return;
    if (ready == 0) {  // quiet after a burst
      pending = false;
      on_change_();
      continue;
    }
    for (;;) {
      const ssize_t n = ::read(inotify_, buffer, sizeof buffer);
      if (n <= 0) break;
      std::lock_guard<std::mutex> lock(mutex_);
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        if (event->len == 0) continue;
        for (const auto& [wd, folder] : folders_)
          if (wd == event->wd && watched(folder + "/" + event->name)) pending = true;
      }
    }
  }
}

}  // namespace quatray::serve
