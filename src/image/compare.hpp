#pragma once
// Comparing two images the way OpenImageIO's idiff does, for golden-image tests.
// A pixel "fails" when any channel differs by more than `fail`; the images fail
// when more than `fail_percent` % of the pixels fail or any value differs by more
// than `hard_fail`. Warnings likewise with `warn` and `warn_percent`. Values are
// compared as stored, normalised to [0, 1] for 8-bit files (one 8-bit step is 1/255).

#include <limits>
#include <string>
#include <vector>

namespace quatray {

/// The project's defaults; tests/golden/README.md says how they were measured.
struct CompareThresholds {
  double fail = 0.004;         ///< just over one 8-bit step
  double fail_percent = 0.02;  ///< of the pixels
  double hard_fail = 0.25;     ///< any single value
  double warn = 0.004;
  double warn_percent = 0.0;
};

enum class Verdict { Same, Warn, Differ, Unreadable };

struct Comparison {
  Verdict verdict = Verdict::Unreadable;
  std::string problem;  ///< for Unreadable: why
  int width = 0, height = 0, channels = 0;
  std::vector<double> mean_error;  ///< per channel
  std::vector<double> max_error;   ///< per channel
  double psnr = std::numeric_limits<double>::infinity();
  double worst = 0;  ///< the largest difference of any value
  int worst_x = 0, worst_y = 0, worst_channel = 0;
  long long failing_pixels = 0, warning_pixels = 0;
  double failing_percent = 0, warning_percent = 0;
};

/// Compares two image files (any format OpenImageIO reads). Sizes and channel counts
/// must match, else the verdict is Unreadable with the reason.
Comparison compare_image_files(const std::string& a, const std::string& b,
                               const CompareThresholds& thresholds);

/// Writes |a − b| scaled so that the largest difference is white (at most ×`max_gain`),
/// as an RGB image. Throws ImageWriteError.
void write_difference_image(const std::string& a, const std::string& b, const std::string& out,
                            double max_gain = 256);

/// The comparison's figures as lines of text (no trailing newline on the last).
std::string describe(const Comparison& c, const CompareThresholds& thresholds);

}  // namespace quatray
