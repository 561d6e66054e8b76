// quatray animate as a user and a render farm meet it.
#include <OpenImageIO/imageio.h>

#include "cli_support.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;
using quatray::test::slurp;
using quatray::test::TempDir;
namespace fs = std::filesystem;

namespace {

const char* kSpinner =
    "animation: {duration: 1, fps: 4}\n"
    "output: {width: 24, height: 16, samples: 2}\n"
    "camera: {position: [0, 0, 6]}\n"
    "nodes:\n"
    "  - {name: bar, shape: box, scale: [2, 0.3, 0.3], animate: {spin: {axis: [0, 0, 1], speed: "
    "90}}}\n";

std::vector<std::string> files_in(const std::string& folder) {
  std::vector<std::string> names;
  if (!fs::exists(folder)) return names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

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

TEST_CASE("animate: SIGINT stops cleanly, keeps finished frames, and a rerun finishes the rest",
          "[cli][animate][signal]") {
  TempDir dir;
  const std::string scene = dir.write(
      "long.yaml",
      "animation: {duration: 10, fps: 6}\noutput: {width: 200, height: 150, samples: 16}\n"
      "camera: {position: [0, 1, 6]}\n"
      "nodes: [{shape: torus, animate: {spin: {axis: [1, 1, 0], speed: 30}}}]\n");
  const std::string frames = dir.file("seq");
  const std::string script = dir.write("run.sh", "\"" + std::string(QUATRAY_BINARY) +
                                                     "\" animate " + scene + " -o " + frames +
                                                     "/f_####.png 2>/dev/null &\n"
                                                     "pid=$!\n"
                                                     "for i in $(seq 1 2000); do [ -e " +
                                                     frames +
                                                     "/f_0002.png ] && break; sleep 0.01; done\n"
                                                     "kill -INT $pid\nwait $pid\necho $? > " +
                                                     dir.file("status") + "\n");
  REQUIRE(std::system(("bash " + script).c_str()) == 0);
  CHECK(std::stoi(slurp(dir.file("status"))) == 130);
  const auto kept = files_in(frames);
  CHECK(kept.size() >= 3);
  CHECK(kept.size() < 60);
  for (const auto& name : kept) {
    INFO(name);
    CHECK(name.find(".tmp") == std::string::npos);  // no temporary left behind
    auto in = OIIO::ImageInput::open(frames + "/" + name);
    CHECK(in);  // every frame that exists is complete
  }
  const Run rerun =
      quatray_cli("animate " + scene + " --skip-existing -o " + frames + "/f_####.png", dir);
  CHECK(rerun.status == 0);
  CHECK(rerun.err.find(std::to_string(kept.size()) + " kept") != std::string::npos);
  CHECK(files_in(frames).size() == 60);
}
