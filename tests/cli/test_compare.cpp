// quatray compare and quatray check: thresholds, exit statuses, and that a real
// change to a render fails while a different thread count does not.
#include <OpenImageIO/imageio.h>

#include <regex>

#include "cli_support.hpp"
#include "image/compare.hpp"
#include "image/image_file.hpp"

using namespace quatray;
using test::quatray_cli;
using test::Run;
using test::slurp;
using test::TempDir;
namespace fs = std::filesystem;

namespace {

/// A 100x100 grey image; `changed` pixels get `delta` added to red (8-bit steps of 1/255).
std::string grey_image(const TempDir& dir, const std::string& name, int changed = 0,
                       int steps = 0) {
  Image img{100, 100, std::vector<glm::vec4>(10000, glm::vec4(0.5f, 0.5f, 0.5f, 1))};
  std::vector<unsigned char> bytes(10000 * 3, 128);
  for (int i = 0; i < changed; ++i) bytes[i * 3] = static_cast<unsigned char>(128 + steps);
  const std::string path = dir.file(name);
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(100, 100, 3, OIIO::TypeDesc::UINT8);
  REQUIRE(out->open(path, spec));
  REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
  out->close();
  return path;
}

std::string read_text(const std::string& path) {
  return slurp(path);
}

}  // namespace

TEST_CASE("compare: identical images and one 8-bit step pass; figures are printed", "[compare]") {
  TempDir dir;
  const std::string a = grey_image(dir, "a.png"), b = grey_image(dir, "b.png", 500, 1);
  Run r = quatray_cli("compare " + a + " " + a, dir);
  CHECK(r.status == 0);
  CHECK(r.out.rfind("PASS", 0) == 0);
  r = quatray_cli("compare " + a + " " + b, dir);  // one step is 0.0039 < 0.004
  CHECK(r.status == 0);
  CHECK(r.out.find("channel R: mean error 0.000196, max error 0.003922") != std::string::npos);
  CHECK(r.out.find("PSNR") != std::string::npos);
  CHECK(r.out.find("worst 0.003922 at pixel (0, 0) channel R") != std::string::npos);
}

TEST_CASE("compare: --fail, --fail-percent, --hard-fail and --warn decide the exit status",
          "[compare]") {
  TempDir dir;
  const std::string a = grey_image(dir, "a.png");
  const std::string few = grey_image(dir, "few.png", 2, 5);     // 2 pixels (0.02 %) off by 0.0196
  const std::string many = grey_image(dir, "many.png", 30, 2);  // 30 pixels (0.3 %) off by 0.0078
  const std::string far = grey_image(dir, "far.png", 1, 100);   // 1 pixel off by 0.39
  CHECK(quatray_cli("compare " + a + " " + few, dir).status == 0);  // not more than 0.02 %
  CHECK(quatray_cli("compare " + a + " " + many, dir).status == 1);
  CHECK(quatray_cli("compare " + a + " " + many + " --fail-percent 0.5", dir).status == 0);
  CHECK(quatray_cli("compare " + a + " " + many + " --fail 0.01", dir).status == 0);
  CHECK(quatray_cli("compare " + a + " " + far, dir).status == 1);  // over the hard limit 0.25
  CHECK(quatray_cli("compare " + a + " " + far + " --hard-fail 0.5", dir).status == 0);
  const Run warned = quatray_cli("compare " + a + " " + few + " --warn 0.01", dir);
  CHECK(warned.status == 0);
  CHECK(warned.out.rfind("WARNING", 0) == 0);
  CHECK(warned.err.find("warning: 2 pixels differ by more than 0.01") != std::string::npos);
}

TEST_CASE("compare: unreadable files and mismatched sizes exit 2 with a message", "[compare]") {
  TempDir dir;
  const std::string a = grey_image(dir, "a.png");
  Image small{10, 10, std::vector<glm::vec4>(100, glm::vec4(0.5f))};
  write_image(small, dir.file("small.png"), false);
  Run r = quatray_cli("compare " + a + " " + dir.file("small.png"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("differ in size or channels") != std::string::npos);
  r = quatray_cli("compare " + a + " " + dir.file("missing.png"), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("cannot read") != std::string::npos);
  dir.write("junk.png", "not an image");
  CHECK(quatray_cli("compare " + a + " " + dir.file("junk.png"), dir).status == 2);
}

TEST_CASE("compare --diff writes a scaled difference image", "[compare]") {
  TempDir dir;
  const std::string a = grey_image(dir, "a.png"), b = grey_image(dir, "b.png", 10, 2);
  REQUIRE(quatray_cli("compare " + a + " " + b + " --diff " + dir.file("d/diff.png"), dir).status ==
          1);
  auto in = OIIO::ImageInput::open(dir.file("d/diff.png"));
  REQUIRE(in);
  std::vector<unsigned char> px(100 * 100 * 3);
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  CHECK(int(px[0]) == 255);  // the largest difference (2 steps) scaled to white
  CHECK(int(px[1]) == 0);    // green did not change
  CHECK(int(px[10 * 3]) == 0);
}

namespace {
/// The showcase scene with one text replacement, saved as showcase.yaml in dir.
std::string showcase_with(const TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = read_text(std::string(QUATRAY_SOURCE_DIR) + "/scenes/showcase.yaml");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return dir.write("showcase.yaml", text);
}
const std::string kGolden = std::string(QUATRAY_SOURCE_DIR) + "/tests/golden";
}  // namespace

TEST_CASE("The golden check fails a real change and passes another thread count",
          "[compare][golden]") {
  TempDir dir;
  // One object turned by 2°: the globe's first rotation 30° → 32°.
  const std::string turned = showcase_with(dir, "rotate: [{axis: [1, 0, 0], angle: 30}",
                                           "rotate: [{axis: [1, 0, 0], angle: 32}");
  Run r =
      quatray_cli("check " + turned + " --golden " + kGolden + " --out " + dir.file("turned"), dir);
  CHECK(r.status == 1);
  CHECK(r.out.rfind("FAIL  showcase", 0) == 0);
  CHECK(fs::exists(dir.file("turned/showcase.new.png")));
  CHECK(fs::exists(dir.file("turned/showcase.diff.png")));
  CHECK(fs::exists(dir.file("turned/showcase.golden.png")));
  const std::string report = read_text(dir.file("turned/report.html"));
  CHECK(report.find("<img src=\"showcase.diff.png\">") != std::string::npos);
  // One material changed: the arrow's colour.
  const std::string recoloured =
      showcase_with(dir, "arrow: {color: [0.95, 0.95, 0.95]", "arrow: {color: [0.95, 0.85, 0.95]");
  r = quatray_cli(
      "check " + recoloured + " --golden " + kGolden + " --out " + dir.file("recoloured"), dir);
  CHECK(r.status == 1);
  // The unchanged scene on one thread passes, leaving nothing behind.
  const std::string same = showcase_with(dir, "format: 1", "format: 1");
  r = quatray_cli(
      "check " + same + " --threads 1 --golden " + kGolden + " --out " + dir.file("same"), dir);
  CHECK(r.status == 0);
  CHECK(r.out.rfind("PASS  showcase", 0) == 0);
  CHECK_FALSE(fs::exists(dir.file("same/showcase.new.png")));
  CHECK_FALSE(fs::exists(dir.file("same/report.html")));
}

TEST_CASE("check --update creates and rewrites goldens and says which", "[compare][golden]") {
  TempDir dir;
  const std::string scene = dir.write(
      "ball.yaml", "output: {width: 64, height: 32}\ncamera: {}\nnodes: [{shape: sphere}]\n");
  Run r =
      quatray_cli("check " + scene + " --golden " + dir.file("g") + " --out " + dir.file("o"), dir);
  CHECK(r.status == 1);
  CHECK(r.out.find("no golden image") != std::string::npos);
  r = quatray_cli(
      "check " + scene + " --update --golden " + dir.file("g") + " --out " + dir.file("o"), dir);
  CHECK(r.status == 0);
  CHECK(r.out.rfind("CREATED ball", 0) == 0);
  r = quatray_cli(
      "check " + scene + " --update --golden " + dir.file("g") + " --out " + dir.file("o"), dir);
  CHECK(r.out.rfind("SAME  ball", 0) == 0);
  dir.write("ball.yaml", "output: {width: 64, height: 32}\ncamera: {}\nnodes: [{shape: box}]\n");
  r = quatray_cli(
      "check " + scene + " --update --golden " + dir.file("g") + " --out " + dir.file("o"), dir);
  CHECK(r.out.rfind("UPDATED ball", 0) == 0);
  CHECK(
      quatray_cli("check " + scene + " --golden " + dir.file("g") + " --out " + dir.file("o"), dir)
          .status == 0);
}
