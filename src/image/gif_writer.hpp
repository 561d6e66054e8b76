#pragma once
// Animated GIFs through OpenImageIO's GIF writer, frame by frame, looping forever.
// Written under a temporary name and renamed when closed.

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>
#include <vector>

namespace quatray {

class GifWriter {
 public:
  /// Throws ImageWriteError if the file cannot be opened.
  GifWriter(std::string path, int width, int height, double fps, int frame_count);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends one frame of 8-bit sRGB RGB values (width · height · 3 bytes).
  void append(const std::vector<unsigned char>& rgb);
  /// Finishes the file and moves it into place; throws ImageWriteError on failure.
  void close();

 private:
  OIIO::ImageSpec spec() const;

  std::string path_, temporary_;
  int width_, height_, frame_count_, written_ = 0;
  int fps_numerator_, fps_denominator_;
  std::unique_ptr<OIIO::ImageOutput> out_;
};

}  // namespace quatray
