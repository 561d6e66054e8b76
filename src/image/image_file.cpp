#include "image/image_file.hpp"

#include <fcntl.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "image/oiio_module.hpp"
#include "image/png_file.hpp"

namespace quatray {

namespace fs = std::filesystem;

namespace {

/// One pixel's 8-bit values; with 4 channels the colour is unassociated (the colour of
/// the covered part, as PNG and TIFF readers expect).
void encode_pixel(const glm::vec4& p, int channels, Encoding encoding, unsigned char* out) {
  auto encode = [encoding](float v) {
    return encoding == Encoding::Srgb ? srgb_from_linear(v) : std::min(1.0f, std::max(0.0f, v));
  };
  const float inv_alpha = p.a > 0.0f ? 1.0f / p.a : 0.0f;
  for (int c = 0; c < 3; ++c) {
    const float v = channels == 4 ? p[c] * inv_alpha : p[c];
    out[c] = static_cast<unsigned char>(std::lround(255.0f * encode(v)));
  }
  if (channels == 4)
    out[3] = static_cast<unsigned char>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, p.a))));
}

std::vector<float> linear_float(const Image& image, int channels) {
  std::vector<float> values(image.pixels.size() * channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < channels; ++c) values[i * channels + c] = image.pixels[i][c];
  return values;
}

}  // namespace

std::vector<unsigned char> encode_srgb8(const Image& image, int channels, Encoding encoding) {
  std::vector<unsigned char> bytes(image.pixels.size() * channels);
  // In parallel: with a pow() per value, this was a tenth of a still's time after tracing.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, image.pixels.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        encode_pixel(image.pixels[i], channels, encoding, &bytes[i * channels]);
                    });
  return bytes;
}

namespace {

/// Writes bytes to `file` checking every step, fsync included: with delayed
/// allocation a full disk may only show at fsync or close.
void write_bytes(const std::string& file, const std::vector<unsigned char>& bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw ImageWriteError(std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw ImageWriteError(std::strerror(error));
    }
    done += std::size_t(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file system without fsync
    const int error = errno;
    ::close(fd);
    throw ImageWriteError(std::strerror(error));
  }
  if (::close(fd) != 0) throw ImageWriteError(std::strerror(errno));
}

/// PNG in the program (encoded in memory, so a full disk shows as a failed write);
/// any other format through the OpenImageIO module.
void write_pixels(const Image& image, const std::string& path, const std::string& file, bool alpha,
                  Encoding encoding) {
  if (is_png_name(path)) return write_bytes(file, png_bytes(image, alpha, encoding));
  const oiio::Api& codecs = oiio::api();
  const oiio::WriteFormat format = codecs.write_format(path);
  if (!format.problem.empty()) throw ImageWriteError(format.problem);
  const int channels = alpha && format.alpha ? 4 : 3;
  std::string problem;
  std::vector<unsigned char> encoded;
  if (format.floating) {
    const auto values = linear_float(image, channels);
    problem = codecs.write(path, file, image.width, image.height, channels, nullptr, values.data(),
                           &encoded);
  } else {
    const auto bytes = encode_srgb8(image, channels, encoding);
    problem = codecs.write(path, file, image.width, image.height, channels, bytes.data(), nullptr,
                           &encoded);
  }
  if (!problem.empty()) throw ImageWriteError(problem);
  if (!encoded.empty()) write_bytes(file, encoded);
}

/// The whole file as 8-bit RGB: PNG through libpng, the rest (16-bit PNG included)
/// through the OpenImageIO module. Throws ImageReadError.
Rgb8Image decode_rgb8(const std::string& path) {
  if (is_png_name(path))
    if (auto decoded = read_png_rgb8(path)) return std::move(*decoded);
  Rgb8Image decoded;
  const std::string problem =
      oiio::api().read_rgb8(path, &decoded.size, &decoded.channels, &decoded.rgb);
  if (!problem.empty()) throw ImageReadError("cannot read " + path + ": " + problem);
  return decoded;
}

}  // namespace

std::string temporary_path_for(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.stem().string() + ".tmp-" +
                                  std::to_string(::getpid()) + target.extension().string()))
      .string();
}

std::optional<ImageSize> read_image_size(const std::string& path) {
  std::string problem;
  if (is_png_name(path))
    if (auto size = png_size(path, &problem)) return size;
  if (!problem.empty()) return std::nullopt;
  ImageSize size;
  int channels = 0;
  if (!oiio::api().read_rgb8(path, &size, &channels, nullptr).empty()) return std::nullopt;
  return size;
}

std::vector<unsigned char> read_rgb8(const std::string& path, int width, int height) {
  Rgb8Image decoded = decode_rgb8(path);
  const ImageSize size = decoded.size;
  if (size.width != width || size.height != height)
    throw ImageReadError(path + " is " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + ", the animation " + std::to_string(width) +
                         "x" + std::to_string(height));
  if (decoded.channels < 3)
    throw ImageReadError(path + " has " + std::to_string(decoded.channels) +
                         " channel(s), not RGB");
  return std::move(decoded.rgb);
}

std::string image_format_problem(const std::string& path) {
  return is_png_name(path) ? "" : oiio::api().write_format(path).problem;
}

std::vector<unsigned char> png_bytes(const Image& image, bool alpha, Encoding encoding) {
  const int channels = alpha ? 4 : 3;
  return encode_png(image.width, image.height, channels, encode_srgb8(image, channels, encoding));
}

void write_image(const Image& image, const std::string& path, bool alpha, Encoding encoding) {
  const fs::path target(path);
  std::error_code ec;
  if (!target.parent_path().empty()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw ImageWriteError("cannot create folder " + target.parent_path().string() + ": " +
                            ec.message());
  }
  const std::string tmp = temporary_path_for(path);
  try {
    write_pixels(image, path, tmp, alpha, encoding);
  } catch (const ImageWriteError& e) {
    fs::remove(tmp, ec);
    throw ImageWriteError("cannot write " + path + ": " + e.what());
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(tmp, ec);
    throw ImageWriteError("cannot write " + path + ": " + reason);
  }
}

}  // namespace quatray
