#include "image/compare.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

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
}  // namespace

Comparison compare_image_files(const std::string& a, const std::string& b,
                               const CompareThresholds& t) {
  Comparison refused;
  refused.problem = not_a_regular_file(a, b);
  if (!refused.problem.empty()) return refused;
  return oiio::api().compare(a, b, t);
}

void write_difference_image(const std::string& a, const std::string& b, const std::string& out,
                            double max_gain) {
  Image image;
  std::string problem = not_a_regular_file(a, b);
  if (problem.empty()) problem = oiio::api().difference(a, b, max_gain, &image);
  if (!problem.empty()) throw ImageWriteError(problem);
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
