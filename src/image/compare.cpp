#include "image/compare.hpp"

#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>

#include "image/image_file.hpp"

namespace quatray {

namespace {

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

}  // namespace

Comparison compare_image_files(const std::string& path_a, const std::string& path_b,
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

void write_difference_image(const std::string& path_a, const std::string& path_b,
                            const std::string& out, double max_gain) {
  OIIO::ImageBuf a, b;
  std::string problem;
  if (!read(a, path_a, problem) || !read(b, path_b, problem)) throw ImageWriteError(problem);
  problem = mismatch(a, b);
  if (!problem.empty()) throw ImageWriteError(problem);
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
  const auto stats = OIIO::ImageBufAlgo::computePixelStats(diff);
  float largest = 0;
  for (float m : stats.max) largest = std::max(largest, m);
  const float gain = largest > 0 ? std::min(static_cast<float>(max_gain), 1.0f / largest) : 1.0f;
  OIIO::ImageBuf scaled = OIIO::ImageBufAlgo::mul(diff, gain);
  const int channels = std::min(3, scaled.nchannels());
  OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(scaled, channels, {});
  Image image{
      rgb.spec().width, rgb.spec().height,
      std::vector<glm::vec4>(static_cast<std::size_t>(rgb.spec().width) * rgb.spec().height)};
  std::vector<float> values(image.pixels.size() * channels);
  rgb.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, values.data());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    glm::vec4 p(0, 0, 0, 1);
    for (int ch = 0; ch < channels; ++ch) p[ch] = values[i * channels + ch];
    if (channels == 1) p.g = p.b = p.r;
    image.pixels[i] = p;
  }
  write_image(image, out, false, Encoding::Raw);  // the scaled difference itself, no sRGB curve
}

std::string describe(const Comparison& c, const CompareThresholds& t) {
  static const char* names = "RGBA";
  char line[256];
  std::string text;
  for (int ch = 0; ch < c.channels; ++ch) {
    std::snprintf(line, sizeof line, "  channel %c: mean error %.6f, max error %.6f\n",
                  ch < 4 ? names[ch] : '?', c.mean_error[ch], c.max_error[ch]);
    text += line;
  }
  std::snprintf(line, sizeof line, "  PSNR %.2f dB; worst %.6f at pixel (%d, %d) channel %c\n",
                c.psnr, c.worst, c.worst_x, c.worst_y,
                c.worst_channel < 4 ? names[c.worst_channel] : '?');
  text += line;
  std::snprintf(line, sizeof line,
                "  %lld pixels (%.4f%%) over %g (fail above %g%% or any value over %g); %lld "
                "(%.4f%%) over %g (warn)",
                c.failing_pixels, c.failing_percent, t.fail, t.fail_percent, t.hard_fail,
                c.warning_pixels, c.warning_percent, t.warn);
  text += line;
  return text;
}

}  // namespace quatray
