#pragma once
// The image output stage: rendered images to files, format by extension: PNG through
// libpng (image/png_file), the rest through OpenImageIO (image/oiio_module, loaded on
// demand). 8-bit formats get sRGB-encoded values; EXR keeps linear half floats.
// A file is written through OutputFile (image/output_file), so a failed or interrupted
// write never leaves a broken file at the target.

#include <optional>
#include <string>
#include <vector>

#include "image/image_types.hpp"
#include "render/image.hpp"
#include "render/srgb.hpp"  // srgb_from_linear, which files encode with

namespace quatray {

/// Why no image file can be written under this name (its format), or empty.
std::string image_format_problem(const std::string& path);

/// The size an image file's header gives; nothing when it cannot be opened.
std::optional<ImageSize> read_image_size(const std::string& path);

/// Decodes a whole image file as 8-bit RGB (its first three channels), checking that it
/// is width x height. Throws ImageReadError naming the file and what is wrong.
std::vector<unsigned char> read_rgb8(const std::string& path, int width, int height);

/// Writes `image` to `path`, creating parent folders. With `alpha`, the file gets an
/// alpha channel where the format has one (colour stored unassociated in PNG and TIFF,
/// premultiplied in EXR).
void write_image(const Image& image, const std::string& path, bool alpha,
                 Encoding encoding = Encoding::Srgb);

/// The bytes write_image puts in a .png file for `image` (what `serve` answers with).
std::vector<unsigned char> png_bytes(const Image& image, bool alpha,
                                     Encoding encoding = Encoding::Srgb);

/// 8-bit values, `channels` (3 or 4) per pixel; with 4 the colour is unassociated.
std::vector<unsigned char> encode_srgb8(const Image& image, int channels,
                                        Encoding encoding = Encoding::Srgb);

}  // namespace quatray
