#include "image/gif_writer.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "image/image_file.hpp"

namespace quatray {

namespace fs = std::filesystem;

GifWriter::GifWriter(std::string path, int width, int height, double fps, int frame_count)
    : path_(std::move(path)), width_(width), height_(height), frame_count_(frame_count) {
  // FramesPerSecond is a rational; GIF itself stores whole centiseconds per frame.
  fps_denominator_ = 1000;
  fps_numerator_ = static_cast<int>(std::lround(fps * fps_denominator_));
  const fs::path target(path_);
  std::error_code ec;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ec);
  temporary_ = (target.parent_path() /
                ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + ".gif"))
                   .string();
  out_ = OIIO::ImageOutput::create("gif");
  if (!out_) throw ImageWriteError("cannot write " + path_ + ": " + OIIO::geterror());
}

GifWriter::~GifWriter() {
  if (out_ && written_ > 0) out_->close();
  std::error_code ec;
  if (!temporary_.empty()) fs::remove(temporary_, ec);
}

OIIO::ImageSpec GifWriter::spec() const {
  OIIO::ImageSpec s(width_, height_, 3, OIIO::TypeDesc::UINT8);
  const int rational[2] = {fps_numerator_, fps_denominator_};
  s.attribute("FramesPerSecond", OIIO::TypeRational, rational);
  s.attribute("oiio:LoopCount", 0);  // loop forever
  return s;
}

void GifWriter::append(const std::vector<unsigned char>& rgb) {
  const OIIO::ImageSpec s = spec();
  bool ok;
  if (written_ == 0) {
    std::vector<OIIO::ImageSpec> specs(static_cast<std::size_t>(std::max(1, frame_count_)), s);
    ok = out_->open(temporary_, static_cast<int>(specs.size()), specs.data());
  } else {
    ok = out_->open(temporary_, s, OIIO::ImageOutput::AppendSubimage);
  }
  ok = ok && out_->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  if (!ok) throw ImageWriteError("cannot write " + path_ + ": " + out_->geterror());
  ++written_;
}

void GifWriter::close() {
  if (written_ == 0) throw ImageWriteError("cannot write " + path_ + ": no frames");
  const bool ok = out_->close();
  written_ = 0;
  if (!ok) throw ImageWriteError("cannot write " + path_ + ": " + out_->geterror());
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec) throw ImageWriteError("cannot write " + path_ + ": " + ec.message());
  temporary_.clear();
}

}  // namespace quatray
