#pragma once
// The files a scene reads besides itself: meshes, instance CSVs, glTF files and their
// buffers. A scene is untrusted input (render farms and the explorer load scenes other
// people wrote), so, as POV-Ray's I/O restrictions do, it reads only below its own folder
// and the folders the user allowed (--allow-path DIR, QUATRAY_ALLOW_PATHS), with symbolic
// links followed before the check; and every file quatray opens for reading is a regular
// file of bounded size, so that a FIFO, a device or /dev/zero is refused, not read forever.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatray {

/// A file that cannot be read as input; the message says why ("No such file or
/// directory", "it is a FIFO, not a regular file"), for the caller to name the file.
struct InputFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The largest file quatray reads whole: far above any scene or model a lecture uses,
/// far below what would exhaust memory.
constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t(2) << 30;

/// Reads the regular file `path` whole. Throws InputFileError when it does not exist, is
/// a folder, a FIFO or a device, is larger than `limit`, or fails to read.
std::string read_input_file(const std::string& path, std::uint64_t limit = kMaxInputFileBytes);

/// Where a scene may read: its own folder and the folders the user allowed.
class ReadAccess {
 public:
  /// Everything: for files the user named on the command line.
  ReadAccess() = default;
  /// Below `scene_folder` and each of `allowed` (folders that do not exist are ignored).
  ReadAccess(const std::string& scene_folder, const std::vector<std::string>& allowed);

  /// Empty when the scene may read `path`; otherwise why not, for a message.
  std::string refusal(const std::filesystem::path& path) const;

 private:
  bool unrestricted_ = true;
  std::vector<std::filesystem::path> roots_;  ///< canonical
};

/// The folders the user allowed: `from_options` (each --allow-path), then the entries of
/// the environment's QUATRAY_ALLOW_PATHS, separated by ':'.
std::vector<std::string> allowed_folders(const std::vector<std::string>& from_options);

}  // namespace quatray
