#pragma once
// Comparing two images the way OpenImageIO's idiff does, for golden-image tests.
// A pixel "fails" when any channel differs by more than `fail`; the images fail
// when more than `fail_percent` % of the pixels fail or any value differs by more
// than `hard_fail`. Warnings likewise with `warn` and `warn_percent`. Values are
// compared as stored, normalised to [0, 1] for 8-bit files (one 8-bit step is 1/255).

#include <string>

#include "image/image_types.hpp"

namespace quatray {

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
