#include "image/output_file.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "image/image_types.hpp"

namespace quatray {

namespace fs = std::filesystem;

namespace {

std::string temporary_path_for(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.stem().string() + ".tmp-" +
                                  std::to_string(::getpid()) + target.extension().string()))
      .string();
}

}  // namespace

OutputFile::OutputFile(std::string target)
    : target_(std::move(target)), temporary_(temporary_path_for(target_)) {
  const fs::path folder = fs::path(target_).parent_path();
  std::error_code ec;
  if (!folder.empty()) {
    fs::create_directories(folder, ec);
    if (ec) throw ImageWriteError("cannot create folder " + folder.string() + ": " + ec.message());
  }
  // 0666 as fopen gives, the umask deciding: output is for sharing (a farm's users, a
  // web server), where giflib's own opening, for one, makes files only their owner reads.
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw ImageWriteError("cannot write " + target_ + ": " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temporary_.c_str());
}

void OutputFile::fail(const std::string& why) {
  throw ImageWriteError("cannot write " + target_ + ": " + why);
}

void OutputFile::write(const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(std::strerror(n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::commit() {
  if (::fsync(fd_) != 0 && errno != EINVAL) fail(std::strerror(errno));  // EINVAL: no fsync here
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) fail(std::strerror(errno));
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) fail(ec.message());
  committed_ = true;
}

void check_free_space(const std::string& path, std::uint64_t bytes) {
  // The nearest folder that exists: the rest is created on the same file system.
  fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  while (!fs::exists(folder, ec) && folder != folder.parent_path()) folder = folder.parent_path();
  struct statvfs fs_info {};
  if (::statvfs(folder.c_str(), &fs_info) != 0) return;  // unknown: the writes will tell
  const double free = static_cast<double>(fs_info.f_bavail) * static_cast<double>(fs_info.f_frsize);
  if (static_cast<double>(bytes) <= free) return;
  auto gib = [](double b) {
    char text[32];
    if (b < 1073741824.0)
      std::snprintf(text, sizeof text, "%.1f MiB", b / 1048576.0);
    else
      std::snprintf(text, sizeof text, "%.2f GiB", b / 1073741824.0);
    return std::string(text);
  };
  throw ImageWriteError("cannot write " + path + ": it takes at least " +
                        gib(static_cast<double>(bytes)) + " and " + folder.string() + " has " +
                        gib(free) + " free");
}

}  // namespace quatray
