// libquatray_oiio.so: everything quatray does with OpenImageIO, behind the small table
// of functions in oiio_module.hpp, so that only the commands that need it load it.
#include "image/oiio_module.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>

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

bool read(OIIO::ImageBuf& buf, const std::string& path, std::string& problem) {
  buf.reset(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    problem = "cannot read " + path + ": " + buf.geterror();
    return false;
  }
  return true;
}

std::string mismatch(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
  auto size = [](const OIIO::ImageSpec& s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height) + " with " +
           std::to_string(s.nchannels) + " channels";
  };
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels)
    return "the images differ in size or channels: " + std::string(a.name()) + " is " + size(sa) +
           ", " + std::string(b.name()) + " is " + size(sb);
  return "";
}

Comparison compare(const std::string& path_a, const std::string& path_b,
                   const CompareThresholds& t) {
  Comparison c;
  OIIO::ImageBuf a, b;
  if (!read(a, path_a, c.problem) || !read(b, path_b, c.problem)) return c;
  c.problem = mismatch(a, b);
  if (!c.problem.empty()) return c;
  const OIIO::ImageSpec& spec = a.spec();
  c.width = spec.width, c.height = spec.height, c.channels = spec.nchannels;
  // (CompareResults::error is set whenever a value exceeds failthresh; sizes and
  // channels were checked above, so its figures are all we need.)
  const auto r =
      OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(t.fail), static_cast<float>(t.warn));
  const OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
  const auto stats = OIIO::ImageBufAlgo::computePixelStats(diff);
  c.mean_error.assign(stats.avg.begin(), stats.avg.end());
  c.max_error.assign(stats.max.begin(), stats.max.end());
  c.psnr = r.PSNR;
  c.worst = r.maxerror;
  c.worst_x = r.maxx, c.worst_y = r.maxy, c.worst_channel = r.maxc;
  c.failing_pixels = static_cast<long long>(r.nfail);
  c.warning_pixels = static_cast<long long>(r.nwarn);
  const double pixels = static_cast<double>(spec.width) * spec.height;
  c.failing_percent = 100.0 * c.failing_pixels / pixels;
  c.warning_percent = 100.0 * c.warning_pixels / pixels;
  if (c.worst > t.hard_fail || c.failing_percent > t.fail_percent)
    c.verdict = Verdict::Differ;
  else if (c.warning_percent > t.warn_percent)
    c.verdict = Verdict::Warn;
  else
    c.verdict = Verdict::Same;
  return c;
}

std::string difference(const std::string& path_a, const std::string& path_b, double max_gain,
                       Image* image) {
  OIIO::ImageBuf a, b;
  std::string problem;
  if (!read(a, path_a, problem) || !read(b, path_b, problem)) return problem;
  problem = mismatch(a, b);
  if (!problem.empty()) return problem;
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
  const auto stats = OIIO::ImageBufAlgo::computePixelStats(diff);
  float largest = 0;
  for (float m : stats.max) largest = std::max(largest, m);
  const float gain = largest > 0 ? std::min(static_cast<float>(max_gain), 1.0f / largest) : 1.0f;
  OIIO::ImageBuf scaled = OIIO::ImageBufAlgo::mul(diff, gain);
  const int channels = std::min(3, scaled.nchannels());
  OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(scaled, channels, {});
  *image =
      Image{rgb.spec().width, rgb.spec().height,
            std::vector<glm::vec4>(static_cast<std::size_t>(rgb.spec().width) * rgb.spec().height)};
  std::vector<float> values(image->pixels.size() * channels);
  rgb.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, values.data());
  for (std::size_t i = 0; i < image->pixels.size(); ++i) {
    glm::vec4 p(0, 0, 0, 1);
    for (int ch = 0; ch < channels; ++ch) p[ch] = values[i * channels + ch];
    if (channels == 1) p.g = p.b = p.r;
    image->pixels[i] = p;
  }
  return "";
}

std::string library_version() {
  const int v = OIIO::openimageio_version();  // 10000 major + 100 minor + patch
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
         std::to_string(v % 100);
}

const Api kApi{kAbiVersion, write_format, write, read_rgb8, compare, difference, library_version};

}  // namespace

}  // namespace quatray::oiio

extern "C" __attribute__((visibility("default"))) const quatray::oiio::Api* quatray_oiio_api() {
  return &quatray::oiio::kApi;
}
