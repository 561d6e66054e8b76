// Image files: sRGB in 8-bit formats, linear in EXR, alpha, and atomic writes.
#include <OpenImageIO/imageio.h>
#include <png.h>
#include <tbb/global_control.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "image/image_file.hpp"
#include "image/png_file.hpp"
#include "test_support.hpp"

using namespace quatray;

namespace {
Image gradient(int w, int h, float alpha) {
  Image img{w, h, std::vector<glm::vec4>(static_cast<std::size_t>(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = glm::vec4(x / float(w - 1) * alpha, 0.5f * alpha, 0.0f, alpha);
  return img;
}

std::vector<float> read_back(const std::string& path, OIIO::ImageSpec& spec) {
  auto in = OIIO::ImageInput::open(path);
  REQUIRE(in);
  spec = in->spec();
  std::vector<float> values(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, values.data()));
  return values;
}

/// The file's IDAT data inflated by zlib to the end, its checksum checked: libpng stops
/// once it has every row and never looks at the stream's adler32.
std::vector<unsigned char> inflated_idat(const std::vector<unsigned char>& file, std::size_t size) {
  std::vector<unsigned char> stream;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::size_t length = (std::size_t{file[at]} << 24) | (std::size_t{file[at + 1]} << 16) |
                               (std::size_t{file[at + 2]} << 8) | file[at + 3];
    if (std::equal(file.begin() + at + 4, file.begin() + at + 8, "IDAT"))
      stream.insert(stream.end(), file.begin() + at + 8, file.begin() + at + 8 + length);
    at += 12 + length;
  }
  std::vector<unsigned char> out(size + 1);  // one more: the stream must not hold more
  uLongf out_size = out.size();
  REQUIRE(uncompress(out.data(), &out_size, stream.data(), stream.size()) == Z_OK);
  out.resize(out_size);
  return out;
}
}  // namespace

TEST_CASE("sRGB transfer function", "[image]") {
  CHECK(srgb_from_linear(0) == 0);
  CHECK(srgb_from_linear(1) == Approx(1));
  CHECK(srgb_from_linear(0.0031308f) == Approx(0.04045f).margin(1e-5));
  CHECK(srgb_from_linear(0.5f) == Approx(0.735357f).margin(1e-5));
  CHECK(srgb_from_linear(2.0f) == 1);  // clamped
}

TEST_CASE("PNG: 8-bit sRGB, three channels without alpha", "[image]") {
  test::TempDir dir;
  const std::string path = dir.file("deep/folder/a.png");
  write_image(gradient(16, 4, 1), path, false);
  OIIO::ImageSpec spec;
  const auto v = read_back(path, spec);
  CHECK(spec.nchannels == 3);
  CHECK(spec.format == OIIO::TypeDesc::UINT8);
  CHECK(v[1] == Approx(std::round(255 * srgb_from_linear(0.5f)) / 255).margin(1e-6));
  CHECK(v[(15) * 3] == Approx(1.0f));
}

namespace {
/// A PNG decoded by libpng, 8 bits a channel as stored (no alpha applied).
std::vector<unsigned char> decoded_by_libpng(const std::vector<unsigned char>& file, int channels,
                                             int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_memory(&image, file.data(), file.size()));
  width = static_cast<int>(image.width), height = static_cast<int>(image.height);
  image.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  std::vector<unsigned char> values(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, values.data(), 0, nullptr));
  return values;
}
}  // namespace

TEST_CASE("PNG encoding: libpng reads back every value, whatever the size and thread count",
          "[image][png]") {
  std::mt19937 random(7);
  // Heights around the 32-row pieces the encoder deflates in parallel, random values
  // (which do not compress) and smooth ones (which do).
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{
           {1, 1}, {7, 3}, {100, 31}, {100, 32}, {100, 65}, {3001, 70}})
    for (int channels : {3, 4})
      for (bool noise : {true, false}) {
        std::vector<unsigned char> values(static_cast<std::size_t>(width) * height * channels);
        for (std::size_t i = 0; i < values.size(); ++i)
          values[i] = static_cast<unsigned char>(noise ? random() : i / 97);
        const std::vector<unsigned char> file = encode_png(width, height, channels, values);
        int w = 0, h = 0;
        INFO(width << "x" << height << ", " << channels << " channels, noise " << noise);
        CHECK(decoded_by_libpng(file, channels, w, h) == values);
        std::vector<unsigned char> scanlines;  // a filter byte (0, none) before each row
        for (int y = 0; y < height; ++y) {
          scanlines.push_back(0);
          scanlines.insert(scanlines.end(), values.begin() + std::size_t{1} * y * width * channels,
                           values.begin() + std::size_t{1} * (y + 1) * width * channels);
        }
        CHECK(inflated_idat(file, scanlines.size()) == scanlines);
        CHECK(w == width);
        CHECK(h == height);
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        CHECK(encode_png(width, height, channels, values) == file);  // the same bytes
      }
}

TEST_CASE("PNG with alpha stores the unassociated colour", "[image][alpha]") {
  test::TempDir dir;
  const std::string path = dir.file("a.png");
  write_image(gradient(16, 4, 0.5f), path, true);
  // OpenImageIO associates alpha on reading unless asked not to.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  REQUIRE(in);
  CHECK(in->spec().nchannels == 4);
  std::vector<unsigned char> bytes(16 * 4 * 4);
  REQUIRE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, bytes.data()));
  CHECK(int(bytes[3]) == 128);                                        // alpha 0.5
  CHECK(int(bytes[1]) == std::lround(255 * srgb_from_linear(0.5f)));  // 0.25 / 0.5
  CHECK(int(bytes[15 * 4]) == 255);                                   // 0.5 / 0.5
}

TEST_CASE("EXR keeps linear values as half floats", "[image]") {
  test::TempDir dir;
  const std::string path = dir.file("a.exr");
  Image img = gradient(8, 2, 1);
  img.at(0, 0) = glm::vec4(3.5f, 0.25f, 0.001f, 1);
  write_image(img, path, false);
  OIIO::ImageSpec spec;
  const auto v = read_back(path, spec);
  CHECK(spec.format == OIIO::TypeDesc::HALF);
  CHECK(v[0] == 3.5f);
  CHECK(v[1] == 0.25f);
  CHECK(v[2] == Approx(0.001f).epsilon(1e-3));
}

TEST_CASE("JPEG and TIFF by extension", "[image]") {
  test::TempDir dir;
  for (const char* name : {"a.jpg", "a.tif"}) {
    write_image(gradient(8, 8, 1), dir.file(name), true);
    OIIO::ImageSpec spec;
    read_back(dir.file(name), spec);
    CHECK(spec.width == 8);
  }
}

TEST_CASE("Failed writes leave no file behind and say why", "[image][atomic]") {
  test::TempDir dir;
  CHECK_THROWS_AS(write_image(gradient(4, 4, 1), dir.file("a.unknownformat"), false),
                  ImageWriteError);
  std::filesystem::create_directories(dir.file("ro"));
  std::filesystem::permissions(
      dir.file("ro"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (::access(dir.file("ro").c_str(), W_OK) != 0) {  // root may write anywhere
    CHECK_THROWS_AS(write_image(gradient(4, 4, 1), dir.file("ro/a.png"), false), ImageWriteError);
  }
  std::filesystem::permissions(dir.file("ro"), std::filesystem::perms::owner_all);
  // A file where a folder should be.
  dir.write("blocker", "x");
  try {
    write_image(gradient(4, 4, 1), dir.file("blocker/a.png"), false);
    FAIL("expected an error");
  } catch (const ImageWriteError& e) {
    CHECK(std::string(e.what()).find("blocker") != std::string::npos);
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.file("")))
    files += entry.is_regular_file();
  CHECK(files == 1);  // only "blocker": no temporary or partial image anywhere
}

TEST_CASE("A successful write replaces the old file and leaves no temporary", "[image][atomic]") {
  test::TempDir dir;
  const std::string path = dir.file("a.png");
  write_image(gradient(4, 4, 1), path, false);
  write_image(gradient(8, 8, 1), path, false);
  OIIO::ImageSpec spec;
  read_back(path, spec);
  CHECK(spec.width == 8);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("")))
    files += 1, (void)entry;
  CHECK(files == 1);
}

TEST_CASE("Raw encoding stores values as they are (difference images)", "[image]") {
  test::TempDir dir;
  Image img{2, 1, {glm::vec4(0.5f, 0.25f, 0.0f, 1.0f), glm::vec4(1.0f)}};
  write_image(img, dir.file("raw.png"), false, Encoding::Raw);
  write_image(img, dir.file("srgb.png"), false);
  auto raw = OIIO::ImageInput::open(dir.file("raw.png"));
  auto srgb = OIIO::ImageInput::open(dir.file("srgb.png"));
  REQUIRE(raw);
  REQUIRE(srgb);
  unsigned char a[6], b[6];
  REQUIRE(raw->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, a));
  REQUIRE(srgb->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, b));
  CHECK(int(a[0]) == 128);  // 0.5 · 255, no curve
  CHECK(int(a[1]) == 64);
  CHECK(int(b[0]) == std::lround(255 * srgb_from_linear(0.5f)));
}
