#include "image/compare.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "image/image_file.hpp"
#include "image/oiio_module.hpp"

namespace quatray {

namespace {
/// A FIFO or a device named as an image would have OpenImageIO wait or read forever
/// (`compare a.png /dev/zero` hung): only regular files are opened.
std::string not_a_regular_file(const std::string& a, const std::string& b) {
  for (const std::string& path : {a, b}) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return "cannot read " + path + ": " + std::strerror(errno);
    if (!S_ISREG(st.st_mode)) return "cannot read " + path + ": it is not a regular file";
  }
  return "";
}

/// Both files' pixels as floats, or why they cannot be compared.
std::string read_pair(const std::string& a, const std::string& b, FloatImage& fa, FloatImage& fb) {
  std::string problem = not_a_regular_file(a, b);
  if (problem.empty()) problem = oiio::api().read_float(a, &fa);
  if (problem.empty()) problem = oiio::api().read_float(b, &fb);
  if (!problem.empty()) return problem;
  auto size = [](const FloatImage& i) {
    return std::to_string(i.width) + "x" + std::to_string(i.height) + " with " +
           std::to_string(i.channels) + " channels";
  };
  if (fa.width != fb.width || fa.height != fb.height || fa.channels != fb.channels)
    return "the images differ in size or channels: " + a + " is " + size(fa) + ", " + b + " is " +
           size(fb);
  if (fa.x != fb.x || fa.y != fb.y)
    return "the images' data windows start at different pixels: " + a + " at (" +
           std::to_string(fa.x) + ", " + std::to_string(fa.y) + "), " + b + " at (" +
           std::to_string(fb.x) + ", " + std::to_string(fb.y) + ")";
  return "";
}

/// What OpenImageIO's ImageBufAlgo::compare reports (idiff's figures, which the goldens'
/// thresholds were measured with), computed the same way: the first largest difference
/// in row order, a pixel counted once when any channel is over a threshold, errors summed
/// in doubles 4096 pixels at a time, PSNR against the largest value seen (at least 1).
/// Values that are not finite match their own kind and otherwise count as an infinite
/// difference.
struct Figures {
  double worst = 0;
  int worst_x = 0, worst_y = 0, worst_channel = 0;
  long long failing = 0, warning = 0;
  double psnr = 0;
};

Figures idiff_figures(const FloatImage& a, const FloatImage& b, float fail, float warn) {
  Figures r;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  const int channels = a.channels;
  double total_sq = 0;
  float largest = 1.0f;
  constexpr std::size_t kBatch = 4096;
  for (std::size_t first = 0; first < pixels; first += kBatch) {
    double batch_sq = 0;
    for (std::size_t p = first; p < std::min(pixels, first + kBatch); ++p) {
      bool warned = false, failed = false;
      for (int c = 0; c < channels; ++c) {
        const float av = a.values[p * channels + c], bv = b.values[p * channels + c];
        const int x = a.x + static_cast<int>(p % a.width), y = a.y + static_cast<int>(p / a.width);
        if (!std::isfinite(av) || !std::isfinite(bv)) {
          if (std::isnan(av) == std::isnan(bv) && std::isinf(av) == std::isinf(bv)) continue;
          if (std::isfinite(r.worst)) {
            r.worst = std::numeric_limits<double>::infinity();
            r.worst_x = x, r.worst_y = y, r.worst_channel = c;
            continue;
          }
        }
        largest = std::max(largest, std::max(av, bv));
        const double f = std::fabs(av - bv);
        batch_sq += f * f;
        // !(f <= t) rather than f > t: a NaN difference counts.
        if (!(f <= r.worst)) r.worst = f, r.worst_x = x, r.worst_y = y, r.worst_channel = c;
        if (!warned && !(f <= warn)) ++r.warning, warned = true;
        if (!failed && !(f <= fail)) ++r.failing, failed = true;
      }
    }
    total_sq += batch_sq;
  }
  const double values = static_cast<double>(pixels) * channels;
  r.psnr = 20.0 * std::log10(largest / std::sqrt(total_sq / values));
  return r;
}

/// |a − b| value by value, as floats.
std::vector<float> absolute_difference(const FloatImage& a, const FloatImage& b) {
  std::vector<float> d(a.values.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = std::fabs(a.values[i] - b.values[i]);
  return d;
}

/// Per channel, the mean and the largest of the finite values (OpenImageIO's
/// computePixelStats: the mean rounded to float).
void channel_stats(const std::vector<float>& values, int channels, std::vector<double>& mean,
                   std::vector<double>& max) {
  std::vector<double> sum(channels, 0.0);
  std::vector<long long> count(channels, 0);
  std::vector<float> top(channels, -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int c = static_cast<int>(i % channels);
    if (!std::isfinite(values[i])) continue;
    sum[c] += values[i], ++count[c], top[c] = std::max(top[c], values[i]);
  }
  mean.assign(channels, 0.0), max.assign(channels, 0.0);
  for (int c = 0; c < channels; ++c)
    if (count[c] > 0) {
      mean[c] = static_cast<float>(sum[c] / static_cast<double>(count[c]));
      max[c] = top[c];
    }
}

}  // namespace

Comparison compare_image_files(const std::string& a, const std::string& b,
                               const CompareThresholds& t) {
  Comparison c;
  FloatImage fa, fb;
  c.problem = read_pair(a, b, fa, fb);
  if (!c.problem.empty()) return c;
  c.width = fa.width, c.height = fa.height, c.channels = fa.channels;
  const Figures f = idiff_figures(fa, fb, static_cast<float>(t.fail), static_cast<float>(t.warn));
  channel_stats(absolute_difference(fa, fb), fa.channels, c.mean_error, c.max_error);
  c.psnr = f.psnr;
  c.worst = f.worst;
  c.worst_x = f.worst_x, c.worst_y = f.worst_y, c.worst_channel = f.worst_channel;
  c.failing_pixels = f.failing, c.warning_pixels = f.warning;
  const double pixels = static_cast<double>(fa.width) * fa.height;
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

void write_difference_image(const std::string& a, const std::string& b, const std::string& out,
                            double max_gain) {
  FloatImage fa, fb;
  const std::string problem = read_pair(a, b, fa, fb);
  if (!problem.empty()) throw ImageWriteError(problem);
  const std::vector<float> diff = absolute_difference(fa, fb);
  std::vector<double> mean, max;
  channel_stats(diff, fa.channels, mean, max);
  float largest = 0;
  for (double m : max) largest = std::max(largest, static_cast<float>(m));
  const float gain = largest > 0 ? std::min(static_cast<float>(max_gain), 1.0f / largest) : 1.0f;
  const int shown = std::min(3, fa.channels);
  Image image{fa.width, fa.height,
              std::vector<glm::vec4>(static_cast<std::size_t>(fa.width) * fa.height)};
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    glm::vec4 p(0, 0, 0, 1);
    for (int ch = 0; ch < shown; ++ch) p[ch] = diff[i * fa.channels + ch] * gain;
    if (shown == 1) p.g = p.b = p.r;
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
