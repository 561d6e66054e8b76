// quatray assemble: the step after a render farm's shards, as its users meet it.
#include <gif_lib.h>

#include "cli_support.hpp"
#include "image/video_writer.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;
using quatray::test::slurp;
using quatray::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kSpinner = quatray::test::spinner_scene(2);

int gif_frame_count(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  REQUIRE(gif);
  REQUIRE(DGifSlurp(gif) == GIF_OK);
  const int count = gif->ImageCount;
  DGifCloseFile(gif, &error);
  return count;
}

/// Renders the spinner's 8 frames as three shards, the way three farm tasks would.
std::string render_shards(const TempDir& dir, const std::string& scene) {
  const std::string pattern = dir.file("farm/f_##.png");
  for (int i = 0; i < 3; ++i)
    REQUIRE(
        quatray_cli("animate " + scene + " --shard " + std::to_string(i) + "/3 -o " + pattern, dir)
            .status == 0);
  return pattern;
}

bool has_temporary(const std::string& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("assemble: the shards' frames make the same GIF as one whole run", "[cli][assemble]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const std::string pattern = render_shards(dir, scene);
  REQUIRE(quatray_cli("animate " + scene + " -o " + dir.file("whole/f_##.png") + " --gif " +
                          dir.file("whole/spin.gif"),
                      dir)
              .status == 0);
  const Run r = quatray_cli(
      "assemble " + scene + " -o " + pattern + " --gif " + dir.file("farm/spin.gif"), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("8 frames") != std::string::npos);
  CHECK(gif_frame_count(dir.file("farm/spin.gif")) == 8);
  CHECK(slurp(dir.file("farm/spin.gif")) == slurp(dir.file("whole/spin.gif")));
  CHECK((fs::status(dir.file("farm/spin.gif")).permissions() & fs::perms::others_read) !=
        fs::perms::none);
  CHECK_FALSE(fs::exists(dir.file("farm/spin.mp4")));  // only what was asked for
  CHECK_FALSE(has_temporary(dir.file("farm")));
}

TEST_CASE("assemble: by default a GIF and an MP4 named after the scene, beside the frames",
          "[cli][assemble][mp4]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const std::string pattern = render_shards(dir, scene);
  const Run r = quatray_cli("assemble " + scene + " -o " + pattern, dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(gif_frame_count(dir.file("farm/spin.gif")) == 8);
  if (!quatray::VideoWriter::available()) {
    WARN("ffmpeg is not installed here: the MP4 is not tested");
    CHECK(r.err.find("ffmpeg is not installed, so no MP4") != std::string::npos);
    return;
  }
  // ffprobe counts the frames it decodes: all 8, at 4 fps, at the frames' size.
  const std::string probe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,r_frame_rate,width,height,codec_name -of csv=p=0 " +
      dir.file("farm/spin.mp4") + " > " + dir.file("probe.txt");
  REQUIRE(std::system(probe.c_str()) == 0);
  CHECK(slurp(dir.file("probe.txt")) == "h264,24,16,4/1,8\n");
  CHECK_FALSE(has_temporary(dir.file("farm")));
}

TEST_CASE("assemble: a missing or broken frame is named with its shard, and nothing is made",
          "[cli][assemble][errors]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const std::string pattern = render_shards(dir, scene);
  fs::remove(dir.file("farm/f_04.png"));
  const std::string png = slurp(dir.file("farm/f_06.png"));
  dir.write("farm/f_06.png", png.substr(0, png.size() / 2));  // cut off mid-way
  const Run r = quatray_cli("assemble " + scene + " --shards 3 -o " + pattern, dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("2 of 8 frames are missing or unreadable, so nothing was assembled") !=
        std::string::npos);
  CHECK(r.err.find("frame 4 (shard 1/3): " + dir.file("farm/f_04.png") + " is missing") !=
        std::string::npos);
  CHECK(r.err.find("frame 6 (shard 0/3): cannot read " + dir.file("farm/f_06.png")) !=
        std::string::npos);
  CHECK(r.err.find("render shards 0/3 1/3 again with --skip-existing") != std::string::npos);
  CHECK(r.err.find("delete the unreadable ones") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.file("farm/spin.gif")));
  CHECK_FALSE(fs::exists(dir.file("farm/spin.mp4")));
  CHECK_FALSE(has_temporary(dir.file("farm")));
  // --check-only says the same and makes nothing even when all is well.
  CHECK(quatray_cli("assemble " + scene + " --check-only -o " + pattern, dir).status == 1);
  REQUIRE(quatray_cli("animate " + scene + " -o " + pattern, dir).status == 0);
  const Run ok = quatray_cli("assemble " + scene + " --check-only -o " + pattern, dir);
  CHECK(ok.status == 0);
  CHECK_FALSE(fs::exists(dir.file("farm/spin.gif")));
}

TEST_CASE("assemble: frames of another size are refused", "[cli][assemble][errors]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const std::string pattern = dir.file("f/f_##.png");
  REQUIRE(quatray_cli("animate " + scene + " --frames 0-3 --width 20 -o " + pattern, dir).status ==
          0);
  REQUIRE(quatray_cli("animate " + scene + " --frames 4-7 -o " + pattern, dir).status == 0);
  // Without --width the first frame sets the size; with it, every frame must match it.
  const Run mixed = quatray_cli("assemble " + scene + " -o " + pattern, dir);
  CHECK(mixed.status == 1);
  CHECK(mixed.err.find("frame 4: " + dir.file("f/f_04.png") + " is 24x16, the animation 20x16") !=
        std::string::npos);
  const Run asked = quatray_cli("assemble " + scene + " --width 24 -o " + pattern, dir);
  CHECK(asked.status == 1);
  CHECK(asked.err.find("4 of 8 frames") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.file("f/spin.gif")));
}

TEST_CASE("assemble: usage errors", "[cli][assemble][errors]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const Run gif_only = quatray_cli("assemble " + scene + " -o " + dir.file("a.gif"), dir);
  CHECK(gif_only.status == 2);
  CHECK(gif_only.err.find("assemble works on frame files") != std::string::npos);
  const Run both = quatray_cli("assemble " + scene + " --check-only --gif " + dir.file("a.gif") +
                                   " -o " + dir.file("f_#.png"),
                               dir);
  CHECK(both.status == 2);
  CHECK(both.err.find("--check-only makes nothing") != std::string::npos);
  const Run onto_scene =
      quatray_cli("assemble " + scene + " --gif " + scene + " -o " + dir.file("f_#.png"), dir);
  CHECK(onto_scene.status == 2);
  CHECK(onto_scene.err.find("refusing to overwrite it") != std::string::npos);
  CHECK(slurp(scene) == kSpinner);
  // One file asked for twice, spelt two ways: the MP4 would silently replace the GIF.
  const Run twice = quatray_cli("assemble " + scene + " --gif " + dir.file("clip") + " --mp4 " +
                                    dir.file("./clip") + " -o " + dir.file("f_#.png"),
                                dir);
  CHECK(twice.status == 2);
  CHECK(twice.err.find("--gif and --mp4 name the same file") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.file("clip")));
}
