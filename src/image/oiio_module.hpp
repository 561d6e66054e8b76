#pragma once
// OpenImageIO, loaded only when a command needs it. Linked into the program, it made
// every run pay 0.2-0.27 s and 120 MiB before main() (measured: an empty program
// linked with it alone), for its 230 libraries (OpenCV, GDAL, ffmpeg, ...) and their
// symbol lookups. PNG, the format of renders, frames and goldens, goes through libpng
// in the program itself (image/png_file); other formats come from this module
// (libquatray_oiio.so, built beside the quatray program), which only reads and writes:
// comparing images is image/compare's.

#include <string>
#include <vector>

#include "image/image_types.hpp"

namespace quatray::oiio {

constexpr int kAbiVersion = 4;

/// What OpenImageIO's writer for a file name can do; `problem` says why there is none.
struct WriteFormat {
  std::string problem;
  bool floating = false;  ///< linear half floats (EXR, HDR, FITS), else 8-bit sRGB
  bool alpha = false;
};

/// The module's functions. Errors come back as text (empty: none), never as exceptions,
/// so nothing is thrown across the library boundary.
struct Api {
  int abi_version;
  WriteFormat (*write_format)(const std::string& path);
  /// The format `path` names, from 8-bit `bytes` or linear `floats` (width · height ·
  /// channels values): either encoded into `encoded`, for the caller to write to `file`
  /// (formats checked to encode in memory), or written to `file` and read back whole
  /// (`encoded` left empty).
  std::string (*write)(const std::string& path, const std::string& file, int width, int height,
                       int channels, const unsigned char* bytes, const float* floats,
                       std::vector<unsigned char>* encoded);
  /// The file's size and channel count, and with `rgb` its first three channels as 8-bit.
  std::string (*read_rgb8)(const std::string& path, ImageSize* size, int* channels,
                           std::vector<unsigned char>* rgb);
  /// The file's first image, every channel as floats (what comparisons read, PNG too:
  /// the goldens' thresholds were measured on OpenImageIO's values, alpha associated).
  /// The message starts "cannot read PATH: ".
  std::string (*read_float)(const std::string& path, FloatImage* image);
  /// OpenImageIO's version as the library reports it, e.g. "2.4.7".
  std::string (*library_version)();
};

/// The module's functions, loading it on first use. Throws ImageWriteError saying where it
/// looked when it cannot be loaded. Looks in $QUATRAY_OIIO_MODULE, beside the program,
/// in ../lib/quatray from the program, then where the build put it.
const Api& api();

/// Where the module was loaded from (canonical), loading it if need be; empty when it is
/// linked into the program (the sanitizer builds). Throws as api().
std::string module_path();

}  // namespace quatray::oiio

extern "C" const quatray::oiio::Api* quatray_oiio_api();
