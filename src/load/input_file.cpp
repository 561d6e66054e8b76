#include "load/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace quatray {

namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

bool is_below(const std::filesystem::path& path, const std::filesystem::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

std::string read_input_file(const std::string& path, std::uint64_t limit) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat on the open file, not
  // stat on the name, so that what is checked is what is read.
  Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) throw InputFileError(std::strerror(errno));
  struct stat st;
  if (::fstat(file.fd, &st) != 0) throw InputFileError(std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw InputFileError("it is " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > limit)
    throw InputFileError("it is " + std::to_string(st.st_size) + " bytes, more than the " +
                         std::to_string(limit) + " quatray reads");
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(file.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputFileError(std::strerror(errno));
    if (n == 0) break;  // shrank while read: what is there
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

ReadAccess::ReadAccess(const std::string& scene_folder, const std::vector<std::string>& allowed)
    : unrestricted_(false) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto add = [&](const std::string& folder) {
    const fs::path root = fs::canonical(folder.empty() ? "." : folder, ec);
    if (!ec && std::find(roots_.begin(), roots_.end(), root) == roots_.end())
      roots_.push_back(root);  // once each: the scene's folder is often the current one
  };
  add(scene_folder);
  for (const std::string& folder : allowed) add(folder);
}

std::string ReadAccess::refusal(const std::filesystem::path& path) const {
  if (unrestricted_) return "";
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (!ec)
    for (const fs::path& root : roots_)
      if (is_below(real, root)) return "";
  std::string where = roots_.empty() ? "none" : roots_[0].string();
  for (std::size_t i = 1; i < roots_.size(); ++i) where += ", " + roots_[i].string();
  return "it is outside the folders a scene may read (" + where +
         "); --allow-path DIR or QUATRAY_ALLOW_PATHS=DIR:DIR allows more";
}

std::vector<std::string> allowed_folders(const std::vector<std::string>& from_options) {
  std::vector<std::string> folders = from_options;
  if (const char* env = std::getenv("QUATRAY_ALLOW_PATHS")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t colon = std::min(list.find(':', start), list.size());
      if (colon > start) folders.push_back(list.substr(start, colon - start));
      start = colon + 1;
    }
  }
  return folders;
}

}  // namespace quatray
