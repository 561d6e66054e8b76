#include "image/image_file.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <vector>

#include "image/oiio_module.hpp"
#include "image/output_file.hpp"
#include "image/png_file.hpp"

namespace quatray {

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

/// The file's bytes for PNG (encoded in the program) and the formats the OpenImageIO
/// module encodes in memory, so that a full disk shows as a failed write; empty when
/// the module has written `file` itself. Throws ImageWriteError saying why.
std::vector<unsigned char> encode_file(const Image& image, const std::string& path,
                                       const std::string& file, bool alpha, Encoding encoding) {
  if (is_png_name(path)) return png_bytes(image, alpha, encoding);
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
  return encoded;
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
  OutputFile file(path);
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_file(image, path, file.temporary(), alpha, encoding);
  } catch (const ImageWriteError& e) {
    throw ImageWriteError("cannot write " + path + ": " + e.what());
  }
  file.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  file.commit();
}

}  // namespace quatray
