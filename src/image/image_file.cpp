#include "image/image_file.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

namespace quatray {

namespace fs = std::filesystem;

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

/// OpenImageIO's writers do not all report a failed write (a PNG on a full disk was
/// seen truncated to 0 bytes with every call returning true), so where the format
/// allows, the file is encoded in memory and written by write_bytes; otherwise it is
/// read back whole to prove it complete.
void write_pixels(OIIO::ImageOutput& out, const Image& image, const std::string& file, bool alpha,
                  Encoding encoding) {
  const bool floating = is_float_format(out.format_name());
  const int channels = alpha && out.supports("alpha") ? 4 : 3;
  OIIO::ImageSpec spec(image.width, image.height, channels,
                       floating ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", floating ? "Linear" : "sRGB");
  spec.attribute("Software", "quatray");
  if (!floating) spec.attribute("oiio:UnassociatedAlpha", 1);  // we unassociate ourselves
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  // In memory only where that was checked to give the same file: OpenImageIO 2.4's TIFF
  // writer, for one, writes a broken file through an IOProxy.
  const std::string format = out.format_name();
  const bool in_memory =
      (format == "png" || format == "jpeg") && out.supports("ioproxy") && out.set_ioproxy(&memory);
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
  if (in_memory) return write_bytes(file, encoded);
  auto check = OIIO::ImageInput::open(file);
  std::vector<float> back(std::size_t(image.width) * image.height * channels);
  if (!check || !check->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, back.data()))
    throw ImageWriteError("the file came out incomplete (is the disk full?)");
}

}  // namespace

std::string temporary_path_for(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.stem().string() + ".tmp-" +
                                  std::to_string(::getpid()) + target.extension().string()))
      .string();
}

/// OpenImageIO stacks the messages of each layer (libpng's, then its own); the first
/// says what is wrong.
std::string first_line(const std::string& message) {
  return message.substr(0, message.find('\n'));
}

std::optional<ImageSize> read_image_size(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // clears the message, which the caller has no use for
    return std::nullopt;
  }
  return ImageSize{in->spec().width, in->spec().height};
}

std::vector<unsigned char> read_rgb8(const std::string& path, int width, int height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw ImageReadError("cannot read " + path + ": " + first_line(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height)
    throw ImageReadError(path + " is " + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + ", the animation " + std::to_string(width) +
                         "x" + std::to_string(height));
  if (spec.nchannels < 3)
    throw ImageReadError(path + " has " + std::to_string(spec.nchannels) + " channel(s), not RGB");
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data()))
    throw ImageReadError("cannot read " + path + ": " + first_line(in->geterror()));
  return rgb;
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
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageWriteError("cannot write " + path + ": " + OIIO::geterror());
  const std::string tmp = temporary_path_for(path);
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
