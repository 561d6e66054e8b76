#include "image/gif_writer.hpp"

#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "image/image_types.hpp"
#include "image/palette.hpp"

namespace quatray {

namespace {

constexpr int kTransparent = 255;  // palettes hold at most 255 colours, so this is free

/// The smallest box around the pixels that differ between two frames (empty: none).
struct Rect {
  int x0, y0, x1, y1;  ///< [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

Rect changed_box(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                 int width, int height) {
  Rect r{width, height, 0, 0};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * width + x);
      if (a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2]) continue;
      r.x0 = std::min(r.x0, x), r.y0 = std::min(r.y0, y);
      r.x1 = std::max(r.x1, x + 1), r.y1 = std::max(r.y1, y + 1);
    }
  return r;
}

/// Centiseconds frame k is shown: whole centiseconds that add up to k / fps, so the
/// animation keeps its pace (12 fps: 8, 9, 8, 8, 9, ...).
int delay_of(int k, double fps) {
  const auto at = [fps](int i) { return std::lround(i * 100.0 / fps); };
  return static_cast<int>(std::max(1L, at(k + 1) - at(k)));
}

}  // namespace

GifWriter::GifWriter(std::string path, int width, int height, double fps)
    : path_(std::move(path)), file_(path_), width_(width), height_(height), fps_(fps) {
  begin();
}

GifWriter::~GifWriter() {
  int error = 0;
  if (gif_) EGifCloseFile(gif_, &error);
}

void GifWriter::fail(int giflib_error) {
  const char* why = GifErrorString(giflib_error);
  throw ImageWriteError("cannot write " + path_ + ": " + (why ? why : "GIF error"));
}

void GifWriter::begin() {
  int error = 0;
  // giflib closes the descriptor it is given; OutputFile keeps its own for fsync.
  const int fd = ::dup(file_.descriptor());
  if (fd < 0) throw ImageWriteError("cannot write " + path_ + ": " + std::strerror(errno));
  gif_ = EGifOpenFileHandle(fd, &error);
  if (!gif_) {
    ::close(fd);
    fail(error);
  }
  EGifSetGifVersion(gif_, true);  // GIF89a: transparency, delays, looping
  if (EGifPutScreenDesc(gif_, width_, height_, 8, 0, nullptr) == GIF_ERROR) fail(gif_->Error);
  // Loop forever: the NETSCAPE2.0 application extension, loop count 0.
  const unsigned char loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif_) == GIF_ERROR)
    fail(gif_->Error);
}

void GifWriter::append(const std::vector<unsigned char>& rgb) {
  Rect box{0, 0, width_, height_};
  if (written_ > 0) box = changed_box(previous_, rgb, width_, height_);
  if (box.empty()) box = {0, 0, 1, 1};  // nothing moved: one transparent pixel
  // Pixels of the box that did not change stay transparent (showing the frame
  // before); the frame's own palette comes from those that did.
  std::vector<bool> kept;
  std::vector<unsigned char> fresh;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      const unsigned char* p = &rgb[3 * (std::size_t(y) * width_ + x)];
      const bool same = written_ > 0 && std::equal(p, p + 3, &previous_[p - rgb.data()]);
      kept.push_back(same);
      if (!same) fresh.insert(fresh.end(), p, p + 3);
    }
  const PalettedImage paletted = quantize(fresh, kTransparent);
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  if (!map) fail(E_GIF_ERR_NOT_ENOUGH_MEM);
  for (std::size_t c = 0; c < paletted.palette.size(); ++c)
    map->Colors[c] = {paletted.palette[c][0], paletted.palette[c][1], paletted.palette[c][2]};

  GraphicsControlBlock control{DISPOSE_DO_NOT, false, delay_of(written_, fps_), kTransparent};
  GifByteType extension[4];
  EGifGCBToExtension(&control, extension);
  const int w = box.x1 - box.x0;
  bool ok = EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension) != GIF_ERROR &&
            EGifPutImageDesc(gif_, box.x0, box.y0, w, box.y1 - box.y0, false, map) != GIF_ERROR;
  GifFreeMapObject(map);
  std::vector<GifPixelType> row(static_cast<std::size_t>(w));
  std::size_t k = 0, next_fresh = 0;
  for (int y = 0; ok && y < box.y1 - box.y0; ++y) {
    for (int x = 0; x < w; ++x, ++k)
      row[x] = kept[k] ? GifPixelType(kTransparent) : paletted.indices[next_fresh++];
    ok = EGifPutLine(gif_, row.data(), w) != GIF_ERROR;
  }
  if (!ok) fail(gif_->Error);
  previous_ = rgb;
  ++written_;
}

void GifWriter::close() {
  if (written_ == 0) throw ImageWriteError("cannot write " + path_ + ": no frames");
  int error = 0;
  const bool ok = EGifCloseFile(gif_, &error) != GIF_ERROR;
  gif_ = nullptr;
  if (!ok) fail(error);
  file_.commit();
}

}  // namespace quatray
