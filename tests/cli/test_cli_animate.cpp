// quatray animate as a user and a render farm meet it.
#include <OpenImageIO/imageio.h>
#include <gif_lib.h>

#include "cli_support.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;
using quatray::test::slurp;
using quatray::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kSpinner = quatray::test::spinner_scene(1);

std::vector<std::string> files_in(const std::string& folder) {
  std::vector<std::string> names;
  if (!fs::exists(folder)) return names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The frames of a GIF as a viewer shows them: giflib decodes, and each frame is
/// drawn over the one before (its transparent pixels keep what was there).
std::vector<std::vector<unsigned char>> gif_frames(const std::string& path, int* delay_sum) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  REQUIRE(gif);
  REQUIRE(DGifSlurp(gif) == GIF_OK);  // a corrupt LZW stream fails here
  std::vector<unsigned char> canvas(std::size_t(gif->SWidth) * gif->SHeight * 3, 0);
  std::vector<std::vector<unsigned char>> frames;
  *delay_sum = 0;
  for (int f = 0; f < gif->ImageCount; ++f) {
    const SavedImage& image = gif->SavedImages[f];
    GraphicsControlBlock control{};
    DGifSavedExtensionToGCB(gif, f, &control);
    *delay_sum += control.DelayTime;
    const GifImageDesc& d = image.ImageDesc;
    const ColorMapObject* map = d.ColorMap ? d.ColorMap : gif->SColorMap;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const int index = image.RasterBits[y * d.Width + x];
        if (index == control.TransparentColor) continue;
        unsigned char* p = &canvas[3 * (std::size_t(y + d.Top) * gif->SWidth + x + d.Left)];
        p[0] = map->Colors[index].Red, p[1] = map->Colors[index].Green;
        p[2] = map->Colors[index].Blue;
      }
    frames.push_back(canvas);
  }
  DGifCloseFile(gif, &error);
  return frames;
}

std::vector<unsigned char> png_pixels(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  REQUIRE(in);
  std::vector<unsigned char> rgb(std::size_t(in->spec().width) * in->spec().height * 3);
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data()));
  return rgb;
}

}  // namespace

TEST_CASE("animate: every GIF frame decodes to its PNG frame, up to the palette",
          "[cli][animate][gif]") {
  // Large and colourful enough that LZW tables fill and reset within a frame, with a
  // still stretch at the end (frames that change nothing).
  TempDir dir;
  const std::string scene = dir.write(
      "scene.yaml",
      "animation: {duration: 1.5, fps: 12}\n"
      "output: {width: 200, height: 120, samples: 2}\n"
      "background: {top: [0.9, 0.5, 0.2], bottom: [0.1, 0.2, 0.8]}\n"
      "camera: {position: [0, 1, 6]}\n"
      "materials: {m: {color: [1, 1, 1], color2: [0.9, 0.1, 0.3], pattern: checker, scale: 3}}\n"
      "nodes:\n"
      "  - {name: s, shape: sphere, material: m, animate: {keys: [{time: 0, rotate: {euler: [0, "
      "0, 0]}}, {time: 1, rotate: {euler: [40, 90, 0]}}]}}\n");
  REQUIRE(
      quatray_cli(
          "animate " + scene + " -o " + dir.file("f/f_##.png") + " --gif " + dir.file("a.gif"), dir)
          .status == 0);
  int centiseconds = 0;
  const auto frames = gif_frames(dir.file("a.gif"), &centiseconds);
  REQUIRE(frames.size() == 18);
  CHECK(centiseconds == 150);  // 8 or 9 cs a frame, adding up to 18 / 12 s
  for (std::size_t f = 0; f < frames.size(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "f/f_%02zu.png", f);
    const auto png = png_pixels(dir.file(name));
    REQUIRE(png.size() == frames[f].size());
    double total = 0;
    int worst = 0;
    for (std::size_t i = 0; i < png.size(); ++i) {
      const int d = std::abs(int(png[i]) - int(frames[f][i]));
      total += d, worst = std::max(worst, d);
    }
    INFO("frame " << f << ": worst " << worst);
    CHECK(total / png.size() < 2.0);  // palette rounding only, in 8-bit steps
    CHECK(worst < 64);
  }
}

TEST_CASE("animate: frames 0 .. round(d·fps) − 1 at t = i / fps, and nothing else in the folder",
          "[cli][animate]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const Run r = quatray_cli("animate " + scene + " -o " + dir.file("seq/f_####.png"), dir);
  CHECK(r.status == 0);
  CHECK(files_in(dir.file("seq")) ==
        std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png", "f_0003.png"});
  CHECK(r.err.find("4 frames (4 rendered, 0 kept)") != std::string::npos);
  // Frame 2 is the moment 0.5 s: render --frame 2 and --time 0.5 give the same pixels.
  CHECK(quatray_cli("render " + scene + " --frame 2 -o " + dir.file("f2.png"), dir).status == 0);
  CHECK(quatray_cli("render " + scene + " --time 0.5 -o " + dir.file("t05.png"), dir).status == 0);
  CHECK(slurp(dir.file("f2.png")) == slurp(dir.file("seq/f_0002.png")));
  CHECK(slurp(dir.file("t05.png")) == slurp(dir.file("seq/f_0002.png")));
  CHECK(slurp(dir.file("seq/f_0001.png")) != slurp(dir.file("seq/f_0002.png")));
}

TEST_CASE("animate: --frames, printf patterns, --fps and --duration", "[cli][animate]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  CHECK(
      quatray_cli("animate " + scene + " --frames 2-4 -o " + dir.file("a/%03d.png"), dir).status ==
      0);
  CHECK(files_in(dir.file("a")) == std::vector<std::string>{"002.png", "003.png", "004.png"});
  CHECK(quatray_cli("animate " + scene + " --frames 7 -o " + dir.file("b/#.png"), dir).status == 0);
  CHECK(files_in(dir.file("b")) == std::vector<std::string>{"7.png"});
  CHECK(quatray_cli("animate " + scene + " --fps 2 --duration 1.5 -o " + dir.file("c/##.png"), dir)
            .status == 0);
  CHECK(files_in(dir.file("c")) == std::vector<std::string>{"00.png", "01.png", "02.png"});
}

TEST_CASE("animate: shards split the frames with no overlap and no gap, same pixels",
          "[cli][animate][shard]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  REQUIRE(quatray_cli("animate " + scene + " -o " + dir.file("whole/f_##.png"), dir).status == 0);
  for (int i = 0; i < 3; ++i) {
    const Run r = quatray_cli(
        "animate " + scene + " --shard " + std::to_string(i) + "/3 -o " + dir.file("farm/f_##.png"),
        dir);
    REQUIRE(r.status == 0);
  }
  REQUIRE(files_in(dir.file("farm")) == files_in(dir.file("whole")));
  for (const auto& name : files_in(dir.file("whole")))
    CHECK(slurp(dir.file("farm/" + name)) == slurp(dir.file("whole/" + name)));
}

TEST_CASE("animate: --skip-existing resumes an interrupted run without re-rendering",
          "[cli][animate]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  // An "interrupted" run that got through frames 0 and 1.
  REQUIRE(
      quatray_cli("animate " + scene + " --frames 0-1 -o " + dir.file("s/f_##.png"), dir).status ==
      0);
  const auto before = fs::last_write_time(dir.file("s/f_00.png"));
  const Run r =
      quatray_cli("animate " + scene + " --skip-existing -o " + dir.file("s/f_##.png"), dir);
  CHECK(r.status == 0);
  CHECK(r.err.find("4 frames (2 rendered, 2 kept)") != std::string::npos);
  CHECK(fs::last_write_time(dir.file("s/f_00.png")) == before);
  CHECK(files_in(dir.file("s")).size() == 4);
}

TEST_CASE("animate: GIF output loops all frames at the scene's fps", "[cli][animate][gif]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  REQUIRE(
      quatray_cli(
          "animate " + scene + " -o " + dir.file("g/f_##.png") + " --gif " + dir.file("g.gif"), dir)
          .status == 0);
  REQUIRE(quatray_cli("animate " + scene + " -o " + dir.file("only.gif"), dir).status == 0);
  for (const char* name : {"g.gif", "only.gif"}) {
    auto in = OIIO::ImageInput::open(dir.file(name));
    REQUIRE(in);
    CHECK(in->spec().width == 24);
    const OIIO::ParamValue* fps = in->spec().find_attribute("FramesPerSecond");
    REQUIRE(fps);
    CHECK(fps->get_float() == Approx(4.0));  // 25 centiseconds a frame
    CHECK(in->spec().get_int_attribute("oiio:LoopCount", -1) == 0);
    int frames = 0;
    while (in->seek_subimage(frames, 0)) ++frames;
    CHECK(frames == 4);
  }
  CHECK(files_in(dir.file("g")).size() == 4);
  CHECK_FALSE(fs::exists(dir.file("only")));
  // Frames kept by --skip-existing still go into the GIF.
  const Run r = quatray_cli("animate " + scene + " --skip-existing -o " + dir.file("g/f_##.png") +
                                " --gif " + dir.file("again.gif"),
                            dir);
  CHECK(r.status == 0);
  CHECK(r.err.find("0 rendered, 4 kept") != std::string::npos);
  CHECK(slurp(dir.file("again.gif")) == slurp(dir.file("g.gif")));
}

TEST_CASE("animate: bad requests are clear errors that write nothing", "[cli][animate][errors]") {
  TempDir dir;
  const std::string scene = dir.write("spin.yaml", kSpinner);
  const std::string still = dir.write("still.yaml", "camera: {}\nnodes: [{shape: sphere}]\n");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--shard 3/3", "--shard must be I/N with 0 <= I < N, got \"3/3\""},
      {"--shard x", "--shard must be I/N"},
      {"--frames 5-2", "--frames must be A-B or A"},
      {"-o " + dir.file("out/same.png"),
       "has no frame number (#### or %04d), so every frame would be the same file"},
      {"-o " + dir.file("out/x_##_%02d.png"), "has more than one frame number"},
      {"--shard 0/2 --gif " + dir.file("out/x.gif"), "a GIF needs every frame"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run r = quatray_cli("animate " + scene + " " + c.args, dir);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
  const Run none = quatray_cli("animate " + still + " -o " + dir.file("out/f_#.png"), dir);
  CHECK(none.status == 2);
  CHECK(none.err.find("give --duration or --frames") != std::string::npos);
  CHECK(quatray_cli("animate " + scene + " --fps 0", dir).status == 2);
  CHECK_FALSE(fs::exists(dir.file("out")));
  CHECK_FALSE(fs::exists("out/spin"));
}

namespace {

const char* kLongSpin =
    "animation: {duration: 10, fps: 6}\noutput: {width: 200, height: 150, samples: 16}\n"
    "camera: {position: [0, 1, 6]}\n"
    "nodes: [{shape: torus, animate: {spin: {axis: [1, 1, 0], speed: 30}}}]\n";

/// Starts `animate` on kLongSpin into dir/seq, sends `signal` once frame `after` exists,
/// and returns the exit status; checks that every frame left is complete.
int interrupt_animation(const TempDir& dir, const std::string& signal, int after) {
  const std::string scene = dir.write("long.yaml", kLongSpin);
  const std::string frames = dir.file("seq");
  char wait_for[32];
  std::snprintf(wait_for, sizeof wait_for, "/f_%04d.png", after);
  const std::string script = dir.write(
      "run.sh", "\"" + std::string(QUATRAY_BINARY) + "\" animate " + scene + " -o " + frames +
                    "/f_####.png 2>/dev/null &\npid=$!\nfor i in $(seq 1 2000); do [ -e " + frames +
                    wait_for + " ] && break; sleep 0.01; done\nkill -" + signal +
                    " $pid\nwait $pid\necho $? > " + dir.file("status") + "\n");
  REQUIRE(std::system(("bash " + script).c_str()) == 0);
  const auto kept = files_in(frames);
  CHECK(int(kept.size()) > after);
  CHECK(kept.size() < 60);
  for (const auto& name : kept) {
    INFO(name);
    CHECK(name.find(".tmp") == std::string::npos);       // no temporary left behind
    CHECK(OIIO::ImageInput::open(frames + "/" + name));  // every frame that exists is complete
  }
  return std::stoi(slurp(dir.file("status")));
}

}  // namespace

TEST_CASE("animate: SIGINT stops cleanly, keeps finished frames, and a rerun finishes the rest",
          "[cli][animate][signal]") {
  TempDir dir;
  CHECK(interrupt_animation(dir, "INT", 2) == 130);
  const std::size_t kept = files_in(dir.file("seq")).size();
  const Run rerun = quatray_cli(
      "animate " + dir.file("long.yaml") + " --skip-existing -o " + dir.file("seq/f_####.png"),
      dir);
  CHECK(rerun.status == 0);
  CHECK(rerun.err.find(std::to_string(kept) + " kept") != std::string::npos);
  CHECK(files_in(dir.file("seq")).size() == 60);
}

TEST_CASE("animate: SIGTERM stops like SIGINT, with exit status 143", "[cli][animate][signal]") {
  TempDir dir;
  CHECK(interrupt_animation(dir, "TERM", 1) == 143);
}

TEST_CASE("animate: a full disk stops with a clear error and leaves no truncated frame",
          "[cli][animate][faults]") {
  // A 256 KiB tmpfs, mounted in a private mount namespace (unshare -rm needs no root),
  // else directly when root; the frames fill it after a few dozen. Whatever ends up on
  // it is copied out before the namespace goes away.
  TempDir dir;
  const std::string scene = dir.write(
      "noisy.yaml",
      "animation: {duration: 10, fps: 20}\noutput: {width: 160, height: 120, samples: 2}\n"
      "background: {top: [0.9, 0.4, 0.1], bottom: [0.1, 0.3, 0.9]}\n"
      "camera: {position: [0, 1, 6]}\n"
      "materials: {m: {color: [1, 1, 1], color2: [0, 0, 0], pattern: checker, scale: 6}}\n"
      "nodes: [{shape: sphere, material: m, animate: {spin: {axis: [1, 1, 0], speed: 40}}}]\n");
  const std::string mount = dir.file("disk"), kept = dir.file("kept");
  fs::create_directories(mount), fs::create_directories(kept);
  const std::string inside = "mount -t tmpfs -o size=256k tmpfs " + mount + " && \"" +
                             std::string(QUATRAY_BINARY) + "\" animate " + scene + " -o " + mount +
                             "/f_####.png >/dev/null 2>" + dir.file("err") + "; echo $? >" +
                             dir.file("status") + "; cp -a " + mount + "/. " + kept + "/";
  if (!quatray::test::run_with_tmpfs(dir, mount, inside)) {
    WARN("no tmpfs could be mounted here (no user namespaces, not root): skipped");
    return;
  }
  CHECK(std::stoi(slurp(dir.file("status"))) == 1);
  const std::string err = slurp(dir.file("err"));
  INFO(err);
  CHECK(err.find("No space left on device") != std::string::npos);
  const auto frames = files_in(kept);
  CHECK(frames.size() >= 2);
  CHECK(frames.size() < 200);  // it did stop
  for (const auto& name : frames) {
    INFO(name);
    CHECK(name.find(".tmp") == std::string::npos);  // the failed frame's temporary is gone
    auto in = OIIO::ImageInput::open(kept + "/" + name);
    REQUIRE(in);
    std::vector<unsigned char> pixels(160 * 120 * 3);
    CHECK(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));  // complete
  }
}
