#pragma once
// The types the image stage's modules share (writers, readers, the comparer and the
// OpenImageIO module), so that each includes this and none includes another's header
// for a type: the includes within src/image/ run one way.

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatray {

/// A file could not be written; the message carries OpenImageIO's or the system's words.
struct ImageWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A frame file is missing, unreadable, or not the size of the animation.
struct ImageReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ImageSize {
  int width = 0, height = 0;
};
/// Decoded 8-bit RGB values and what the file had.
struct Rgb8Image {
  ImageSize size;
  int channels = 0;  ///< in the file (fewer than 3: `rgb` is empty)
  std::vector<unsigned char> rgb;
};

/// Every channel of an image file as floats, as OpenImageIO reads it (8-bit values as
/// v / 255, a PNG's alpha associated), in rows from the top; (x, y) is where its data
/// window starts.
struct FloatImage {
  int x = 0, y = 0, width = 0, height = 0, channels = 0;
  std::vector<float> values;  ///< width · height · channels
};

/// How 8-bit files store values: sRGB-encoded (renders) or as they are (diagrams such
/// as difference images).
enum class Encoding { Srgb, Raw };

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

}  // namespace quatray
