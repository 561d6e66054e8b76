#pragma once
// MP4 (H.264) videos through the ffmpeg program, frame by frame: raw 8-bit RGB goes
// down a pipe to ffmpeg's standard input, so no frame file format or file name
// pattern has to be translated into ffmpeg's terms. We run the program rather than
// link libavcodec: the command line is ffmpeg's stable interface, and a machine
// without ffmpeg loses only the MP4. ffmpeg fills an OutputFile's temporary file,
// renamed into place when ffmpeg has finished it successfully.

#include <string>
#include <vector>

#include "image/output_file.hpp"

namespace quatray {

class VideoWriter {
 public:
  /// True when an `ffmpeg` program is on PATH.
  static bool available();

  /// Starts ffmpeg; throws ImageWriteError when it cannot be started.
  VideoWriter(std::string path, int width, int height, double fps);
  /// Without close(): stops ffmpeg (and file_ removes the temporary file).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame of 8-bit sRGB RGB values (width · height · 3 bytes).
  void append(const std::vector<unsigned char>& rgb);
  /// Waits for ffmpeg to finish the file and moves it into place; throws ImageWriteError
  /// when ffmpeg failed (its own messages are on stderr).
  void close();

 private:
  int wait_for_ffmpeg();

  std::string path_;
  OutputFile file_;
  int width_, height_;
  int pipe_ = -1;  ///< ffmpeg's standard input
  int pid_ = -1;
};

}  // namespace quatray
