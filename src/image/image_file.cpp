#include "image/image_file.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

namespace quatray {

namespace fs = std::filesystem;

float srgb_from_linear(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c >= 1.0f) return 1.0f;
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

namespace {

bool is_float_format(const std::string& format) {
  return format == "openexr" || format == "hdr" || format == "fits";
}

}  // namespace

std::vector<unsigned char> encode_srgb8(const Image& image, int channels, Encoding encoding) {
  auto encode = [encoding](float v) {
    return encoding == Encoding::Srgb ? srgb_from_linear(v) : std::min(1.0f, std::max(0.0f, v));
  };
  std::vector<unsigned char> bytes(image.pixels.size() * channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    // Unassociate: the colour of the covered part, as PNG and TIFF readers expect.
    const float inv_alpha = p.a > 0.0f ? 1.0f / p.a : 0.0f;
    for (int c = 0; c < 3; ++c) {
      const float v = channels == 4 ? p[c] * inv_alpha : p[c];
      bytes[i * channels + c] = static_cast<unsigned char>(std::lround(255.0f * encode(v)));
    }
    if (channels == 4)
      bytes[i * channels + 3] =
          static_cast<unsigned char>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, p.a))));
  }
  return bytes;
}

namespace {

std::vector<float> linear_float(const Image& image, int channels) {
  std::vector<float> values(image.pixels.size() * channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < channels; ++c) values[i * channels + c] = image.pixels[i][c];
  return values;
}

std::string temporary_name(const fs::path& target) {
  // Same folder (so rename is atomic), hidden, and with the target's extension.
  return (target.parent_path() / ("." + target.stem().string() + ".tmp-" +
                                  std::to_string(::getpid()) + target.extension().string()))
      .string();
}

void write_pixels(OIIO::ImageOutput& out, const Image& image, const std::string& file, bool alpha,
                  Encoding encoding) {
  const bool floating = is_float_format(out.format_name());
  const int channels = alpha && out.supports("alpha") ? 4 : 3;
  OIIO::ImageSpec spec(image.width, image.height, channels,
                       floating ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", floating ? "Linear" : "sRGB");
  spec.attribute("Software", "quatray");
  if (!floating) spec.attribute("oiio:UnassociatedAlpha", 1);  // we unassociate ourselves
  if (!out.open(file, spec)) throw ImageWriteError(out.geterror());
  bool ok;
  if (floating) {
    const auto values = linear_float(image, channels);
    ok = out.write_image(OIIO::TypeDesc::FLOAT, values.data());
  } else {
    const auto bytes = encode_srgb8(image, channels, encoding);
    ok = out.write_image(OIIO::TypeDesc::UINT8, bytes.data());
  }
  ok = out.close() && ok;
  if (!ok) throw ImageWriteError(out.geterror());
}

}  // namespace

void write_image(const Image& image, const std::string& path, bool alpha, Encoding encoding) {
  const fs::path target(path);
  std::error_code ec;
  if (!target.parent_path().empty()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw ImageWriteError("cannot create folder " + target.parent_path().string() + ": " +
                            ec.message());
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageWriteError("cannot write " + path + ": " + OIIO::geterror());
  const std::string tmp = temporary_name(target);
  try {
    write_pixels(*out, image, tmp, alpha, encoding);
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
