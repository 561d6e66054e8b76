#pragma once
// Animated GIFs, frame by frame, looping forever, through giflib (Debian's libgif):
// OpenImageIO 2.4's own GIF writer was measured to write corrupt LZW data now and
// then (a 48-frame lecture animation had a frame that giflib and gifsicle reject).
// Each frame gets its own palette (median cut); pixels that did not change since the
// previous frame are left transparent, and only the box around the changed ones is
// stored, which keeps animations of a moving part on a still background small.
// Written through OutputFile, renamed into place when closed.

#include <string>
#include <vector>

#include "image/output_file.hpp"

struct GifFileType;

namespace quatray {

class GifWriter {
 public:
  /// Throws ImageWriteError if the file cannot be opened.
  GifWriter(std::string path, int width, int height, double fps);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends one frame of 8-bit sRGB RGB values (width · height · 3 bytes).
  void append(const std::vector<unsigned char>& rgb);
  /// Finishes the file and moves it into place; throws ImageWriteError on failure.
  void close();

 private:
  void begin();
  [[noreturn]] void fail(int giflib_error);

  std::string path_;
  OutputFile file_;
  int width_, height_;
  double fps_;
  int written_ = 0;
  GifFileType* gif_ = nullptr;
  std::vector<unsigned char> previous_;  ///< the last frame appended
};

}  // namespace quatray
