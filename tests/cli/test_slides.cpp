// Figures for slides: `render -o figure.pdf|.svg` (the picture, labels as vector text) and
// `--labels-only` (the label layer on a transparent page). Checked by drawing the pages
// back with Poppler's pdftocairo and librsvg's rsvg-convert (poppler-utils,
// librsvg2-bin: scripts/install-deps.sh --tests) and comparing with the PNG render.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "image/image_file.hpp"
#include "test_support.hpp"

namespace {

using quatray::test::TempDir;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quatray_cmd(const std::string& args) {
  return "\"" + std::string(QUATRAY_BINARY) + "\" " + args + " 2>/dev/null";
}

const char* kScene =
    "output: {width: 160, height: 90, samples: 4}\n"
    "camera: {position: [0, 1, 6]}\n"
    "background: [0.9, 0.9, 0.95]\n"
    "nodes: [{shape: box, rotate: {axis: [1, 1, 0], angle: 30}}]\n"
    "labels:\n"
    "  - {text: \"<b>q</b> = {2*3:.1f}\", at: [8, 6], size: 18, color: [0.1, 0.1, 0.6]}\n";

/// Mean absolute difference of two 8-bit RGB images of the same size, in [0, 1].
double mean_difference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  REQUIRE(a.size() == b.size());
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
  return sum / (255.0 * a.size());
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("A PDF or SVG figure holds the same picture as the PNG, its labels as text", "[slides]") {
  REQUIRE(run("command -v pdftocairo >/dev/null && command -v rsvg-convert >/dev/null") == 0);
  TempDir dir;
  const std::string scene = dir.write("fig.yaml", kScene);
  for (const std::string labels : {"--no-labels", ""}) {
    INFO("labels option: " << labels);
    REQUIRE(run(quatray_cmd("render " + scene + " " + labels + " -o " + dir.file("f.png"))) == 0);
    REQUIRE(run(quatray_cmd("render " + scene + " " + labels + " -o " + dir.file("f.pdf"))) == 0);
    REQUIRE(run(quatray_cmd("render " + scene + " " + labels + " -o " + dir.file("f.svg"))) == 0);
    REQUIRE(run("pdftocairo -png -r 72 -singlefile " + dir.file("f.pdf") + " " + dir.file("pdf")) ==
            0);
    REQUIRE(run("rsvg-convert " + dir.file("f.svg") + " -o " + dir.file("svg.png")) == 0);
    const auto png = quatray::read_rgb8(dir.file("f.png"), 160, 90);
    const auto pdf = quatray::read_rgb8(dir.file("pdf.png"), 160, 90);  // the same page size
    const auto svg = quatray::read_rgb8(dir.file("svg.png"), 160, 90);
    if (labels.empty()) {
      // Vector text is rasterised by another library: its edges differ a little.
      CHECK(mean_difference(png, pdf) < 0.01);
      CHECK(mean_difference(png, svg) < 0.01);
      CHECK(mean_difference(png, pdf) > 0);  // there is text, drawn by the viewer
    } else {
      CHECK(pdf == png);  // the picture is embedded losslessly, pixel for pixel
      CHECK(svg == png);
    }
  }
  // The text is glyphs, not pixels: the PDF embeds a font, the SVG draws glyph outlines.
  REQUIRE(run("pdffonts " + dir.file("f.pdf") + " | grep -q DejaVu") == 0);
  CHECK(text_of(dir.file("f.svg")).find("glyph") != std::string::npos);
}

TEST_CASE("The option --labels-only writes the label layer alone on a transparent page", "[slides]") {
  REQUIRE(run("command -v rsvg-convert >/dev/null") == 0);
  TempDir dir;
  const std::string scene = dir.write("fig.yaml", kScene);
  REQUIRE(run(quatray_cmd("render " + scene + " --labels-only " + dir.file("l.svg"))) == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));  // nothing rendered or written besides
  const std::string svg = text_of(dir.file("l.svg"));
  CHECK(svg.find("<image") == std::string::npos);
  CHECK(svg.find("width=\"160px\"") != std::string::npos);
  REQUIRE(run("rsvg-convert " + dir.file("l.svg") + " -o " + dir.file("l.png")) == 0);
  REQUIRE(run(quatray_cmd("render " + scene + " --labels-only " + dir.file("l.pdf"))) == 0);
  REQUIRE(run("pdfinfo " + dir.file("l.pdf") + " | grep -q 'Page size: *160 x 90 pts'") == 0);

  // Not a page format: a usage error, nothing written.
  CHECK(run(quatray_cmd("render " + scene + " --labels-only " + dir.file("bad.png"))) == 2);
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.png")));
}
