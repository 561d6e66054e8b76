// Labels through the command line: fonts that are missing, faces that are not
// installed, markup colours in every raster file the binary writes, and --lang.
#include <cmath>
#include <filesystem>

#include "cli_support.hpp"
#include "image/image_file.hpp"
#include "label_scenes.hpp"

using namespace quatray;
using namespace quatray::test::label_languages;

TEST_CASE("Without the fonts a label needs, rendering stops with a clear error",
          "[labels][errors]") {
  // fontconfig with no font folders at all: what a machine without fonts-dejavu-core sees.
  test::TempDir dir;
  dir.write("fonts.conf",
            "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"fonts.dtd\">\n"
            "<fontconfig><cachedir>" +
                dir.file("cache") + "</cachedir></fontconfig>\n");
  const std::string scene =
      dir.write("s.yaml", "camera: {}\nnodes: []\nlabels: [{text: hi, at: [1, 1]}]\n");
  const test::Run r = test::quatray_cli("render " + scene + " -o " + dir.file("o.png"), dir,
                                        "FONTCONFIG_FILE=" + dir.file("fonts.conf"));
  CHECK(r.status == 2);
  CHECK(r.err.find(":3:10: error: labels[0]") != std::string::npos);
  CHECK(r.err.find("apt-get install fonts-dejavu-core") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("o.png")));
}

TEST_CASE("A face the text asks for that is not installed is an error, not a faked face",
          "[labels][errors]") {
  // Only DejaVu Sans Book (what fonts-dejavu-core alone gives for Sans), with fontconfig's
  // own rules, among them the one that slants an upright face when italic is asked for.
  test::TempDir dir;
  const std::string fonts = dir.file("fonts");
  std::filesystem::create_directories(fonts);
  std::filesystem::create_symlink("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                  fonts + "/DejaVuSans.ttf");
  dir.write("fonts.conf",
            "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"fonts.dtd\">\n"
            "<fontconfig><dir>" +
                fonts + "</dir><cachedir>" + dir.file("cache") +
                "</cachedir><include>/etc/fonts/conf.d</include></fontconfig>\n");
  const std::string scene =
      dir.write("s.yaml",
                "camera: {}\nnodes: []\nlabels:\n  - {text: plain, at: [1, 1]}\n"
                "  - {text: \"a <i>slanted</i> word\", at: [1, 20]}\n");
  const test::Run r = test::quatray_cli("render " + scene + " -o " + dir.file("o.png"), dir,
                                        "FONTCONFIG_FILE=" + dir.file("fonts.conf"));
  CHECK(r.status == 2);
  CHECK(r.err.find(":5:12: error: labels[1] needs the face \"DejaVu Sans Oblique\"") !=
        std::string::npos);
  CHECK(r.err.find("labels[0]") == std::string::npos);
  CHECK(r.err.find("fonts-dejavu-extra") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("o.png")));
  // With every installed face, the same scene renders.
  const test::Run ok = test::quatray_cli("render " + scene + " -o " + dir.file("o.png"), dir);
  CHECK(ok.status == 0);
}

TEST_CASE("Coloured spans keep their colours in PNG, EXR and GIF files", "[labels][colors][cli]") {
  test::TempDir dir;
  const std::string scene = dir.write(
      "s.yaml",
      "animation: {duration: 1, fps: 2}\n"
      "output: {width: 240, height: 60, samples: 1}\n"
      "background: {top: [1, 1, 1], bottom: [1, 1, 1]}\ncamera: {}\nnodes: []\nlabels:\n"
      "  - {text: \"██<span foreground='#00ff00'>██</span><span foreground='#0000ff'>██</span>\","
      " at: [10, 10], size: 40, color: [1, 0, 0]}\n");
  for (const std::string name : {"o.png", "o.exr", "o.gif"}) {
    INFO(name);
    const std::string verb = name == "o.gif" ? "animate " : "render ";
    const test::Run r = test::quatray_cli(verb + scene + " -o " + dir.file(name), dir);
    REQUIRE(r.status == 0);
    const std::vector<unsigned char> rgb = read_rgb8(dir.file(name), 240, 60);
    // Along the text's middle row: red, then green, then blue, each fully covered for
    // many pixels (a GIF's palette keeps such pure colours within a step or two).
    int red = 0, green = 0, blue = 0, last = -1;
    bool in_order = true;
    for (int x = 0; x < 240; ++x) {
      const unsigned char* p = &rgb[(std::size_t(35) * 240 + x) * 3];
      const auto is = [&](int a, int b, int c) {
        return std::abs(p[0] - a) <= 2 && std::abs(p[1] - b) <= 2 && std::abs(p[2] - c) <= 2;
      };
      const int which = is(255, 0, 0) ? 0 : is(0, 255, 0) ? 1 : is(0, 0, 255) ? 2 : -1;
      if (which < 0) continue;
      in_order = in_order && which >= last;
      last = which;
      ++(which == 0 ? red : which == 1 ? green : blue);
    }
    CHECK(red > 20);
    CHECK(green > 20);
    CHECK(blue > 20);
    CHECK(in_order);
  }
}

TEST_CASE("The option --lang on the commands that draw or explain", "[labels][cli]") {
  test::TempDir dir;
  const std::string scene =
      dir.write("s.yaml", "output: {width: 160, height: 90, samples: 1}\n" + kScene + kLabels);
  const test::Run uk = test::quatray_cli("explain " + scene + " --lang uk", dir);
  CHECK(uk.status == 0);
  CHECK(uk.out.find("\nlabels[0] = \"Поворот 90°\"\n") != std::string::npos);
  const test::Run missing = test::quatray_cli("explain " + scene + " --lang de", dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("s.yaml:6:12: error: labels[0] has no text in the language \"de\"") !=
        std::string::npos);
  const test::Run bad = test::quatray_cli("render " + scene + " --lang Ukrainian", dir);
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--lang: not a language code") != std::string::npos);
  CHECK(test::quatray_cli("render " + scene + " --lang uk -o " + dir.file("uk.png"), dir).status ==
        0);
  CHECK(test::quatray_cli("render " + scene + " --lang en -o " + dir.file("en.png"), dir).status ==
        0);
  CHECK(test::slurp(dir.file("uk.png")) != test::slurp(dir.file("en.png")));
  for (const char* command : {"render", "animate", "explain", "check"}) {
    INFO(command);
    CHECK(test::quatray_cli(std::string(command) + " --help", dir).out.find("--lang") !=
          std::string::npos);
  }
}
