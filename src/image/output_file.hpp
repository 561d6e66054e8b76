#pragma once
// The one way quatray writes a file: under a hidden temporary name beside its target,
// then renamed into place, so a failed or interrupted write never leaves a partial
// file at the target. Bytes come through write() (an image encoded in memory, a mesh
// export streamed in pieces: it can be gigabytes), or a library or program fills the
// temporary file by its name (OpenImageIO, giflib, ffmpeg, Cairo).

#include <cstdint>
#include <string>

namespace quatray {

class OutputFile {
 public:
  /// Creates the target's missing folders and opens the temporary file. Throws
  /// ImageWriteError ("cannot write TARGET: why").
  explicit OutputFile(std::string target);
  /// Removes the temporary file unless commit() has renamed it.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The temporary file, for a writer that opens it by name: same folder as the target
  /// (so the rename is atomic), the process id, the target's extension.
  const std::string& temporary() const { return temporary_; }
  /// The open temporary file, for a writer that takes a descriptor.
  int descriptor() const { return fd_; }

  /// Appends bytes; throws ImageWriteError (a full disk included).
  void write(const char* data, std::size_t size);
  /// Flushes to the disk (fsync: with delayed allocation a full disk may show only
  /// there) and renames the file into place. Throws ImageWriteError.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& why);
  std::string target_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Throws ImageWriteError when the file system `path` would go to has fewer than
/// `bytes` free for this user: refused before hours of writing, not after.
void check_free_space(const std::string& path, std::uint64_t bytes);

}  // namespace quatray
