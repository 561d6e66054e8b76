#pragma once
// PNG files, read through libpng's simplified API and written with zlib in parallel
// pieces: the format quatray writes most (stills, frames, goldens), kept in the
// program so that writing one needs no OpenImageIO.

#include <optional>
#include <string>
#include <vector>

#include "image/image_types.hpp"

namespace quatray {

/// True for a name ending in .png (any case).
bool is_png_name(const std::string& path);

/// A PNG file of 8-bit sRGB values, `channels` (3 or 4, unassociated alpha) per pixel.
/// Throws ImageWriteError.
std::vector<unsigned char> encode_png(int width, int height, int channels,
                                      const std::vector<unsigned char>& values);

/// An 8-bit PNG's size; nothing when it cannot be read, or when it has 16-bit samples
/// (which libpng's simplified API would treat as linear: OpenImageIO reads those).
std::optional<ImageSize> png_size(const std::string& path, std::string* problem);

/// Decodes an 8-bit PNG as RGB; alpha, if any, is applied (as over black), which is what
/// OpenImageIO's reader gave. Nothing for 16-bit samples (as png_size); throws
/// ImageReadError for a file libpng cannot read.
std::optional<Rgb8Image> read_png_rgb8(const std::string& path);

}  // namespace quatray
