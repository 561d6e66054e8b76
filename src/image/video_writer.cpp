#include "image/video_writer.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "image/image_types.hpp"

extern char** environ;

namespace quatray {

namespace {

std::string decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::vector<std::string> ffmpeg_arguments(int width, int height, double fps,
                                          const std::string& output) {
  return {"ffmpeg", "-hide_banner", "-nostats", "-loglevel", "error", "-y",
          // the input: raw frames on standard input
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size",
          std::to_string(width) + "x" + std::to_string(height), "-framerate", decimal(fps), "-i",
          "pipe:0",
          // H.264 in 4:2:0, which every player takes; that needs even sides
          "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-crf", "18", "-pix_fmt",
          "yuv420p", "-movflags", "+faststart", "-f", "mp4", output};
}

}  // namespace

bool VideoWriter::available() {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':'))
    if (!folder.empty() && ::access((folder + "/ffmpeg").c_str(), X_OK) == 0) return true;
  return false;
}

VideoWriter::VideoWriter(std::string path, int width, int height, double fps)
    : path_(std::move(path)), file_(path_), width_(width), height_(height) {
  // A broken pipe (ffmpeg gave up) must be an error we report, not a signal that ends us.
  std::signal(SIGPIPE, SIG_IGN);
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0)
    throw ImageWriteError("cannot start ffmpeg for " + path_ + ": " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[0], STDIN_FILENO);
  std::vector<std::string> arguments = ffmpeg_arguments(width, height, fps, file_.temporary());
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int status = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(ends[0]);
  if (status != 0) {
    ::close(ends[1]);
    throw ImageWriteError("cannot make " + path_ + ": ffmpeg " +
                          (status == ENOENT
                               ? std::string("is not installed (apt-get install ffmpeg)")
                               : std::string("did not start: ") + std::strerror(status)));
  }
  pid_ = pid;
  pipe_ = ends[1];
}

VideoWriter::~VideoWriter() {
  if (pipe_ >= 0) ::close(pipe_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    wait_for_ffmpeg();
  }
}

int VideoWriter::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

void VideoWriter::append(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw ImageWriteError("cannot write " + path_ + ": a frame of the wrong size");
  std::size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = ::write(pipe_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw ImageWriteError("cannot write " + path_ + ": ffmpeg stopped reading frames (" +
                            std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
}

void VideoWriter::close() {
  ::close(pipe_);
  pipe_ = -1;
  const int status = wait_for_ffmpeg();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ImageWriteError("cannot write " + path_ + ": ffmpeg failed (" +
                          (WIFEXITED(status)
                               ? "exit status " + std::to_string(WEXITSTATUS(status))
                               : "killed by signal " + std::to_string(WTERMSIG(status))) +
                          ")");
  file_.commit();
}

}  // namespace quatray
