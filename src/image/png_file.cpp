#include "image/png_file.hpp"

#include <png.h>
#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace quatray {

namespace {

/// A png_image that frees libpng's reading state however the caller leaves.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

}  // namespace

bool is_png_name(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png";
}

namespace {

/// Rows deflated as one piece; pieces are deflated in parallel. A fixed number of rows,
/// not one piece per thread, so that the file's bytes do not depend on the thread count.
constexpr int kRowsPerPiece = 32;
/// As libpng's fast path (PNG_IMAGE_FLAG_FAST), which this replaced: level 3, no filters.
constexpr int kLevel = 3;
/// Deflate looks back at most this far: each piece starts primed with the 32 KiB of
/// scanlines before it, so the file is as small as one stream would make it.
constexpr std::size_t kWindow = 32768;

void put_u32(std::vector<unsigned char>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<unsigned char>(v >> shift));
}

void put_chunk(std::vector<unsigned char>& out, const char (&type)[5], const unsigned char* data,
               std::size_t size) {
  put_u32(out, static_cast<uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<uint32_t>(crc32(0, out.data() + start, static_cast<uInt>(size + 4))));
}

/// The image as PNG scanlines (a filter byte, 0 = none, before each row), bytes
/// [from, to) of them, made on demand so that the whole is never held twice.
std::vector<unsigned char> scanlines(const std::vector<unsigned char>& values, std::size_t row,
                                     std::size_t from, std::size_t to) {
  std::vector<unsigned char> out(to - from);
  for (std::size_t q = from; q < to;) {  // a line, or the part of one in range, at a time
    const std::size_t line = q / (row + 1), column = q % (row + 1);
    const std::size_t n = std::min(to - q, row + 1 - column);
    unsigned char* line_out = out.data() + (q - from);
    const unsigned char* line_in = values.data() + line * row;
    if (column == 0)
      line_out[0] = 0, std::copy_n(line_in, n - 1, line_out + 1);
    else
      std::copy_n(line_in + column - 1, n, line_out);
    q += n;
  }
  return out;
}

struct Piece {
  std::vector<unsigned char> deflated;
  uLong adler;  ///< of the piece's scanlines alone
  std::size_t length;
};

/// Raw deflate of scanline bytes [begin, end), primed with the bytes before them;
/// byte-aligned at the end (a sync flush) unless it is the last piece.
Piece deflate_piece(const std::vector<unsigned char>& values, std::size_t row, std::size_t begin,
                    std::size_t end, bool last) {
  const std::size_t primed = std::min(begin, kWindow);
  const std::vector<unsigned char> in = scanlines(values, row, begin - primed, end);
  z_stream z{};
  if (deflateInit2(&z, kLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw ImageWriteError("cannot start zlib");
  if (primed > 0) deflateSetDictionary(&z, in.data(), static_cast<uInt>(primed));
  Piece piece{std::vector<unsigned char>(deflateBound(&z, static_cast<uLong>(end - begin)) + 16),
              adler32(adler32(0, nullptr, 0), in.data() + primed, static_cast<uInt>(end - begin)),
              end - begin};
  z.next_in = const_cast<unsigned char*>(in.data() + primed);
  z.avail_in = static_cast<uInt>(end - begin);
  z.next_out = piece.deflated.data();
  z.avail_out = static_cast<uInt>(piece.deflated.size());
  const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  piece.deflated.resize(piece.deflated.size() - z.avail_out);
  piece.deflated.shrink_to_fit();  // all pieces are held at once
  deflateEnd(&z);
  if (status != (last ? Z_STREAM_END : Z_OK) || z.avail_in != 0)
    throw ImageWriteError("zlib could not compress the image");
  return piece;
}

}  // namespace

std::vector<unsigned char> encode_png(int width, int height, int channels,
                                      const std::vector<unsigned char>& values) {
  // One zlib stream made of pieces deflated in parallel (as pigz does): each piece
  // ends on a byte boundary, and the stream's checksum combines the pieces' own.
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  const std::size_t total = (row + 1) * static_cast<std::size_t>(height);
  const int count = (height + kRowsPerPiece - 1) / kRowsPerPiece;
  std::vector<Piece> pieces(static_cast<std::size_t>(count));
  tbb::parallel_for(0, count, [&](int i) {
    const std::size_t begin = (row + 1) * kRowsPerPiece * static_cast<std::size_t>(i);
    const std::size_t end = std::min(total, begin + (row + 1) * kRowsPerPiece);
    pieces[static_cast<std::size_t>(i)] = deflate_piece(values, row, begin, end, i == count - 1);
  });
  std::size_t size = 128;
  for (const Piece& p : pieces) size += p.deflated.size() + 12;
  std::vector<unsigned char> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  file.reserve(size);
  std::vector<unsigned char> header;
  put_u32(header, static_cast<uint32_t>(width));
  put_u32(header, static_cast<uint32_t>(height));
  header.insert(header.end(), {8, static_cast<unsigned char>(channels == 4 ? 6 : 2), 0, 0, 0});
  put_chunk(file, "IHDR", header.data(), header.size());
  const unsigned char perceptual = 0;  // the sRGB chunk libpng wrote for 8-bit values
  put_chunk(file, "sRGB", &perceptual, 1);
  const unsigned char zlib_header[2] = {0x78, 0x5e};  // deflate, 32 KiB window, level 2-5
  put_chunk(file, "IDAT", zlib_header, 2);
  uLong adler = adler32(0, nullptr, 0);
  for (Piece& p : pieces) {
    put_chunk(file, "IDAT", p.deflated.data(), p.deflated.size());
    adler = adler32_combine(adler, p.adler, static_cast<z_off_t>(p.length));
    std::vector<unsigned char>().swap(p.deflated);  // held once: in the file now
  }
  std::vector<unsigned char> checksum;
  put_u32(checksum, static_cast<uint32_t>(adler));
  put_chunk(file, "IDAT", checksum.data(), checksum.size());
  put_chunk(file, "IEND", nullptr, 0);
  return file;
}

std::optional<ImageSize> png_size(const std::string& path, std::string* problem) {
  PngImage png;
  if (!png_image_begin_read_from_file(&png.image, path.c_str())) {
    *problem = png.image.message;
    return std::nullopt;
  }
  if (png.image.format & PNG_FORMAT_FLAG_LINEAR) return std::nullopt;  // 16-bit samples
  return ImageSize{static_cast<int>(png.image.width), static_cast<int>(png.image.height)};
}

std::optional<Rgb8Image> read_png_rgb8(const std::string& path) {
  PngImage png;
  if (!png_image_begin_read_from_file(&png.image, path.c_str()))
    throw ImageReadError("cannot read " + path + ": " + png.image.message);
  if (png.image.format & PNG_FORMAT_FLAG_LINEAR) return std::nullopt;  // 16-bit samples
  Rgb8Image decoded{{static_cast<int>(png.image.width), static_cast<int>(png.image.height)}, 3, {}};
  png.image.format = PNG_FORMAT_RGBA;
  std::vector<unsigned char> rgba(PNG_IMAGE_SIZE(png.image));
  if (!png_image_finish_read(&png.image, nullptr, rgba.data(), 0, nullptr))
    throw ImageReadError("cannot read " + path + ": " + png.image.message);
  decoded.rgb.resize(rgba.size() / 4 * 3);
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i) {
    const unsigned alpha = rgba[4 * i + 3];
    for (int c = 0; c < 3; ++c)
      decoded.rgb[3 * i + c] = static_cast<unsigned char>((rgba[4 * i + c] * alpha + 127) / 255);
  }
  return decoded;
}

}  // namespace quatray
