// libquatray_oiio.so: everything quatray does with OpenImageIO, behind the small table
// of functions in oiio_module.hpp, so that only the commands that need it load it.
#include "image/oiio_module.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

namespace quatray::oiio {

namespace {

/// OpenImageIO stacks the messages of each layer (libpng's, then its own); the first
/// says what is wrong.
std::string first_line(const std::string& message) {
  return message.substr(0, message.find('\n'));
}

bool is_float_format(const std::string& format) {
  return format == "openexr" || format == "hdr" || format == "fits";
}

WriteFormat write_format(const std::string& path) {
  WriteFormat f;
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    f.problem = first_line(OIIO::geterror());
    return f;
  }
  f.floating = is_float_format(out->format_name());
  f.alpha = out->supports("alpha");
  return f;
}

/// OpenImageIO's writers do not all report a failed write (a PNG on a full disk was
/// seen truncated to 0 bytes with every call returning true), so JPEG is encoded in
/// memory for the caller to write with every step checked; other formats are read back
/// whole to prove them complete. (OpenImageIO 2.4's TIFF writer, for one, writes a
/// broken file through an IOProxy, so in memory only where that was checked to give the
/// same file.)
std::string write(const std::string& path, const std::string& file, int width, int height,
                  int channels, const unsigned char* bytes, const float* floats,
                  std::vector<unsigned char>* encoded) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return first_line(OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels,
                       floats ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", floats ? "Linear" : "sRGB");
  spec.attribute("Software", "quatray");
  if (!floats) spec.attribute("oiio:UnassociatedAlpha", 1);  // unassociated by the caller
  encoded->clear();
  OIIO::Filesystem::IOVecOutput memory(*encoded);
  const bool in_memory = std::string(out->format_name()) == "jpeg" && out->supports("ioproxy") &&
                         out->set_ioproxy(&memory);
  if (!out->open(file, spec)) return first_line(out->geterror());
  bool ok = floats ? out->write_image(OIIO::TypeDesc::FLOAT, floats)
                   : out->write_image(OIIO::TypeDesc::UINT8, bytes);
  ok = out->close() && ok;
  if (!ok) return first_line(out->geterror());
  if (in_memory) return "";
  auto check = OIIO::ImageInput::open(file);
  std::vector<float> back(std::size_t(width) * height * channels);
  if (!check || !check->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, back.data()))
    return "the file came out incomplete (is the disk full?)";
  return "";
}

std::string read_rgb8(const std::string& path, ImageSize* size, int* channels,
                      std::vector<unsigned char>* rgb) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return first_line(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  *size = ImageSize{spec.width, spec.height};
  *channels = spec.nchannels;
  if (!rgb || spec.nchannels < 3) return "";
  rgb->resize(static_cast<std::size_t>(spec.width) * spec.height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb->data()))
    return first_line(in->geterror());
  return "";
}

std::string read_float(const std::string& path, FloatImage* image) {
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    return "cannot read " + path + ": " + buf.geterror();
  const OIIO::ImageSpec& spec = buf.spec();
  image->x = spec.x, image->y = spec.y;
  image->width = spec.width, image->height = spec.height, image->channels = spec.nchannels;
  image->values.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image->values.data()))
    return "cannot read " + path + ": " + buf.geterror();
  return "";
}

std::string library_version() {
  const int v = OIIO::openimageio_version();  // 10000 major + 100 minor + patch
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

const Api kApi{kAbiVersion, write_format, write, read_rgb8, read_float, library_version};

}  // namespace

}  // namespace quatray::oiio

extern "C" __attribute__((visibility("default"))) const quatray::oiio::Api* quatray_oiio_api() {
  return &quatray::oiio::kApi;
}
