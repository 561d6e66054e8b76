// Issue 18, the runtime part: finite values that Embree, Cairo or the frame list could
// not take; goldens, inputs and frames that must not be lost; numbers on the command line.
#include <filesystem>

#include "test_support.hpp"

#include "cli/frame_plan.hpp"
#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using quatray::test::quatray_cli;
using quatray::test::Run;
using quatray::test::TempDir;

const std::string kSmall = "output: {width: 24, height: 16, samples: 1}\n";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

Run render(const TempDir& dir, const std::string& scene, const std::string& args = "") {
  return quatray_cli(
      "render " + dir.write("s.yaml", kSmall + scene) + " -o " + dir.file("s.png") + " " + args,
      dir);
}

}  // namespace

TEST_CASE("zero-size instances are not drawn, and Embree never sees them", "[h18][embree]") {
  TempDir dir;
  dir.write("c.csv", "x,y,z,qw,qx,qy,qz,s\n0,0,0,1,0,0,0,1e-18\n1,0,0,1,0,0,0,1\n");
  const std::string keys =
      "    animate:\n      interpolation: matrix\n      keys:\n"
      "        - {time: 0, rotate: {axis: [0, 1, 0], angle: 0}}\n"
      "        - {time: 2, rotate: {axis: [0, 1, 0], angle: 180}}\n";
  for (const std::string& scene : std::vector<std::string>{
           "camera: {position: [0, 0, 6]}\nnodes: [{shape: box, scale: 1e-18}]\n",
           "camera: {position: [0, 0, 6]}\nnodes: [{shape: box, instances: {file: c.csv}}]\n",
           "camera: {position: [0, 0, 6]}\nnodes:\n  - shape: box\n" + keys,
           "camera: {position: [0, 0, 6], shutter: 0.5}\nnodes:\n  - shape: box\n" + keys,
           // A uniform scale keyed through 0: exactly 0 at t = 1 (24 fps lands there).
           "camera: {position: [0, 0, 6]}\nnodes:\n  - shape: sphere\n    animate:\n"
           "      keys: [{time: 0, scale: 1}, {time: 2, scale: -1}]\n",
           "camera: {position: [0, 0, 6]}\nnodes:\n  - shape: box\n    animate:\n"
           "      keys: [{time: 0, scale: 1}, {time: 2, scale: -1}]\n"}) {
    INFO(scene);
    const Run r = render(dir, scene, "--time 1");
    CHECK(r.status == 0);
    CHECK(r.err.find("error") == std::string::npos);
  }
}

TEST_CASE("positions and sizes beyond single precision are located scene errors", "[h18][embree]") {
  TempDir dir;
  struct Case {
    std::string scene, where;
  };
  for (const Case& c : std::vector<Case>{
           {"camera: {position: [0, 0, 1e20]}\nnodes: [{shape: box}]\n", ":2:9: error: the camera"},
           {"camera: {projection: orthographic, height: 1e39}\nnodes: [{shape: box}]\n",
            ":2:9: error: the camera"},
           {"camera: {}\nnodes: [{shape: box, translate: [1e20, 0, 0]}]\n", ":3:9: error: node"},
           {"camera: {}\nnodes: [{shape: box, scale: 1e30}]\n", ":3:9: error: node"}}) {
    INFO(c.scene);
    const Run r = render(dir, c.scene);
    CHECK(r.status == 2);
    CHECK(has(r.err, dir.file("s.yaml") + c.where));
    CHECK(!fs::exists(dir.file("s.png")));
  }
}

TEST_CASE("labels larger than Cairo's surfaces are clipped to the image or refused",
          "[h18][labels]") {
  TempDir dir;
  const std::string camera = "camera: {}\nnodes: [{shape: box}]\n";
  Run r = render(
      dir, camera + "labels: [{text: \"" + std::string(4000, 'W') + "\", size: 20, at: [0, 0]}]\n");
  CHECK(r.status == 0);
  r = render(dir, camera + "labels: [{text: \"<span size='100000000'>W</span>\", at: [0, 0]}]\n");
  CHECK(r.status == 0);
  r = render(dir, camera + "labels: [{text: W, size: 40000, at: [-100, -100]}]\n");
  CHECK(r.status == 0);
  r = render(dir, camera + "labels: [{text: W, size: 1e12, at: [0, 0]}]\n");
  CHECK(r.status == 2);
  CHECK(has(r.err, dir.file("s.yaml") + ":4:10: error: labels[0] cannot be drawn"));
}

TEST_CASE("check --update keeps the old golden when it cannot write the new one", "[h18][check]") {
  TempDir dir;
  const std::string scene = dir.write("g.yaml", kSmall + "camera: {}\nnodes: [{shape: box}]\n");
  // A golden "folder" that is a file cannot be written: not CREATED, exit 1.
  dir.write("not-a-folder", "x");
  Run r = quatray_cli("check " + scene + " --update --golden " + dir.file("not-a-folder") +
                          " --out " + dir.file("out"),
                      dir);
  CHECK(r.status == 1);
  CHECK(!has(r.out, "CREATED"));
  CHECK(has(r.out, "FAIL"));

  // A full disk on another file system than --out (so the rename fails, and the copy it
  // fell back to left a truncated golden): a 64 KiB tmpfs in a private mount namespace
  // (unshare -rm needs no root), else directly when root, filled before the update.
  const std::string mount = dir.file("disk"), kept = dir.file("kept.png");
  fs::create_directories(mount);
  const std::string inside = "mount -t tmpfs -o size=64k tmpfs " + mount + " && echo old >" +
                             mount + "/g.png && (cat /dev/zero >" + mount +
                             "/filler 2>/dev/null; true) && \"" + quatray::test::quatray_binary() +
                             "\" check " + scene + " --update --golden " + mount + " --out " +
                             dir.file("out") + " >" + dir.file("out.txt") + " 2>&1; echo $? >" +
                             dir.file("status") + "; cp " + mount + "/g.png " + kept;
  if (!quatray::test::run_with_tmpfs(dir, mount, inside)) {
    WARN("no tmpfs could be mounted here (no user namespaces, not root): skipped");
    return;
  }
  const std::string out = quatray::test::slurp(dir.file("out.txt"));
  INFO(out);
  CHECK(std::stoi(quatray::test::slurp(dir.file("status"))) == 1);
  CHECK(!has(out, "UPDATED"));
  CHECK(quatray::test::slurp(kept) == "old\n");
}

TEST_CASE("frame ranges are computed, not stored", "[h18][frames]") {
  const quatray::FrameList all({0, 999999999}, {3, 7});
  CHECK(all.size() == 142857143);
  CHECK(all.front() == 3);
  CHECK(all[1] == 10);
  CHECK(all.contains(999999997));
  CHECK(!all.contains(999999998));
  CHECK(quatray::FrameList({5, 6}, {0, 7}).empty());
  CHECK(!quatray::frame_count(6442450943.0, 24));

  TempDir dir;
  const std::string scene = dir.write("a.yaml", quatray::test::spinner_scene(1));
  // Frame 0 starts at once (the huge range is not built first); a full GIF is refused
  // at once as well, so stop there: the range must parse and plan quickly.
  Run r = quatray_cli("animate " + scene + " --frames 0-999999999 --shard 0/1 -o " +
                          dir.file("f_####.png") + " --gif " + dir.file("f_0000.png"),
                      dir);
  CHECK(r.status == 2);
  r = quatray_cli("animate " + dir.write("d.yaml", "animation: {duration: 6442450943}\n" + kSmall +
                                                       "camera: {}\nnodes: []\n"),
                  dir);
  CHECK(r.status == 2);
  CHECK(has(r.err, dir.file("d.yaml") + ":1:23: error: \"duration\" in animation"));
  r = quatray_cli("animate " + scene + " --duration 1e300 -o " + dir.file("f_####.png"), dir);
  CHECK(r.status == 2);
}

TEST_CASE("a torus tessellated beyond the memory budget is refused at its segments",
          "[h18][limits]") {
  TempDir dir;
  const std::string scene =
      dir.write("t.yaml",
                "camera: {}\nshapes:\n  fine: {type: torus, segments: [4096, 4096]}\n"
                "nodes: [{shape: fine}]\n");
  const Run r = quatray_cli("render " + scene + " -o " + dir.file("t.png"), dir,
                            "QUATRAY_MEMORY_BYTES=4000000000");
  CHECK(r.status == 2);
  CHECK(has(r.err, scene + ":3:33: error: \"segments\" in shape \"fine\" makes a mesh"));
}

TEST_CASE("each skinned copy of a shape counts against the memory budget", "[h18][limits]") {
  TempDir dir;
  // One sphere of 1024 x 1024 segments as a mesh is some 0.3 GiB: one skin fits in
  // 1 GB, five do not (each skinned node deforms a copy of its own).
  auto scene = [&](int skins) {
    std::string nodes = "nodes:\n  - {name: j0}\n";
    for (int k = 0; k < skins; ++k)
      nodes += "  - {name: s" + std::to_string(k) + ", shape: ball, skin: {joints: [j0]}}\n";
    return dir.write("k.yaml",
                     "camera: {}\nshapes:\n  ball: {type: sphere, segments: [1024, "
                     "1024]}\n" +
                         nodes);
  };
  const std::string env = "QUATRAY_MEMORY_BYTES=1400000000";
  Run r = quatray_cli("explain " + scene(5), dir, env);
  CHECK(r.status == 2);
  CHECK(has(r.err, dir.file("k.yaml") + ":3:34: error: the shapes the nodes use, the largest "
                                        "\"ball\", makes a mesh"));
  r = quatray_cli("explain " + scene(1), dir, env);
  CHECK(r.status == 0);
}

TEST_CASE("outputs that name an input are refused, and nothing is written", "[h18][inputs]") {
  TempDir dir;
  const std::string scene = dir.write("a.yaml", quatray::test::spinner_scene(1));
  const std::string frame = dir.file("f_0002.png");
  std::ofstream(frame) << "frame two";
  // compare --diff naming an input
  Run r = quatray_cli("compare " + frame + " " + frame + " --diff " + frame, dir);
  CHECK(r.status == 2);
  CHECK(quatray::test::slurp(frame) == "frame two");
  // a GIF naming a frame, for animate and assemble
  r = quatray_cli(
      "animate " + scene + " --skip-existing -o " + dir.file("f_####.png") + " --gif " + frame,
      dir);
  CHECK(r.status == 2);
  r = quatray_cli(
      "assemble " + scene + " -o " + dir.file("f_####.png") + " --gif " + dir.file("./f_0002.png"),
      dir);
  CHECK(r.status == 2);
  CHECK(quatray::test::slurp(frame) == "frame two");
  // a pattern so wide that every frame would have been one file
  r = quatray_cli("animate " + scene + " -o " + dir.file("w_%032d.png"), dir);
  CHECK(r.status == 2);
  CHECK(!fs::exists(dir.file("w_" + std::string(31, '0') + "0.png")));
}

TEST_CASE("a frame pattern too wide for a number is a usage error naming it", "[h18][frames]") {
  TempDir dir;
  const std::string scene = dir.write("a.yaml", quatray::test::spinner_scene(1));
  Run r = quatray_cli("animate " + scene + " -o " + dir.file("f_%99999999999d.png"), dir);
  CHECK(r.status == 2);
  CHECK(has(r.err, "-o: frame pattern"));
  CHECK(!has(r.err, "stoi"));
  r = quatray_cli(
      "animate " + dir.write("b.yaml",
                             "animation: {duration: 1}\ncamera: {}\n"
                             "output: {width: 8, frames: \"x_%99999999999d.png\"}\nnodes: []\n"),
      dir);
  CHECK(r.status == 2);
  CHECK(has(r.err, dir.file("b.yaml") + ":3:28: error: \"frames\" in output: frame pattern"));
}

TEST_CASE("numeric options must be finite numbers in range", "[h18][cli]") {
  TempDir dir;
  const std::string scene = dir.write("a.yaml", quatray::test::spinner_scene(1));
  const std::string png = dir.file("a.png"), ref = dir.file("ref.png");
  REQUIRE(quatray_cli("render " + scene + " -o " + ref, dir).status == 0);
  for (const std::string& args :
       {"render " + scene + " -o " + png + " --time nan",
        "render " + scene + " -o " + png + " --time inf",
        "render " + scene + " -o " + png + " --frame 1 --fps nan",
        "animate " + scene + " -o " + dir.file("f_#.png") + " --fps nan",
        "animate " + scene + " -o " + dir.file("f_#.png") + " --duration nan",
        "compare " + ref + " " + ref + " --fail nan",
        "compare " + ref + " " + ref + " --warn-percent -inf"}) {
    INFO(args);
    const Run r = quatray_cli(args, dir);
    CHECK(r.status == 2);
    CHECK(!fs::exists(png));
  }
  // Finite and in range each, but the frame's time (or the shutter's end) is not.
  for (const std::string& args :
       {"explain " + scene + " --frame 5 --fps 1e-310",
        "render " + scene + " -o " + png + " --frame 2000000000 --fps 1e-300"}) {
    INFO(args);
    const Run r = quatray_cli(args, dir);
    CHECK(r.status == 2);
    CHECK(has(r.err, "quatray: error: --frame "));
    CHECK(!has(r.err, "nan"));
    CHECK(!fs::exists(png));
  }
}

TEST_CASE("errors come stage by stage, as docs/scene-format.md lists them", "[h18][errors]") {
  TempDir dir;
  dir.write("bad1.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  dir.write("bad2.obj", "v 0 0 0\nv 1 0 0\nf 1 2 x\n");
  const std::string meshes =
      "camera: {}\nshapes: {m1: {type: mesh, file: bad1.obj}, m2: {type: mesh, file: bad2.obj}}\n"
      "nodes: [{shape: m1}, {shape: m2}, {shape: box, translate: [1e20, 0, 0]}]\n";
  const std::string labels =
      "labels: [{text: \"<b>x\", at: [0, 0]}, {text: \"<i>y\", at: [0, 0]}]\n";
  // 2 before 3: both labels' markup, and no mesh yet; explain skips labels and geometry.
  Run r = render(dir, meshes + labels);
  CHECK(r.status == 2);
  CHECK(has(r.err, "s.yaml:5:17: error: bad markup"));
  CHECK(has(r.err, "s.yaml:5:45: error: bad markup"));
  CHECK(!has(r.err, "bad1.obj"));
  CHECK(quatray_cli("explain " + dir.file("s.yaml"), dir).status == 0);
  // 3 stops at its first problem: the first mesh, not the second, nor the transform.
  r = render(dir, meshes);
  CHECK(r.status == 2);
  CHECK(has(r.err, "bad1.obj: a face refers to vertex 9 of 2"));
  CHECK(!has(r.err, "bad2.obj"));
  CHECK(!has(r.err, "single precision"));
  CHECK(!fs::exists(dir.file("s.png")));
}
