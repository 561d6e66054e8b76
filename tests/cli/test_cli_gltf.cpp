// glTF 2.0 through the command line: the quick look at a model, and bad files (each
// names the file and the element, exits 2 and writes nothing), hostile JSON, strict
// trees, required extensions, integer keys out of range, buffers outside the folders a
// scene may read.
#include <fstream>
#include <iterator>

#include "cli_support.hpp"
#include "geometry/shape_geometry.hpp"
#include "gltf_support.hpp"
#include "loader_support.hpp"

using namespace quatray;
using test::cube_mesh;
using test::GltfBuilder;
using test::importing;
using test::quatray_cli;
using test::TempDir;

TEST_CASE("quatray explain/render model.gltf: the quick look", "[gltf][cli]") {
  TempDir dir;
  GltfBuilder b;
  const std::string mesh = cube_mesh(b);
  const int times = b.floats({0, 2}, "SCALAR");
  const int turn = b.floats({0, 0, 0, 1, 0, 0.7071068f, 0, 0.7071068f}, "VEC4");
  b.write(dir.file(""), "box",
          "\"nodes\": [{\"name\": \"box\", \"mesh\": 0}], \"meshes\": [" + mesh +
              "], \"animations\": [{\"samplers\": [{\"input\": " + std::to_string(times) +
              ", \"output\": " + std::to_string(turn) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"rotation\"}}]}]");
  const auto r = quatray_cli("explain " + dir.file("box.gltf") + " --time 1", dir);
  REQUIRE(r.status == 0);
  // Halfway through the animation: 45° about y.
  CHECK(r.out.find("box/box\n  local q = [0.923880, 0.000000, 0.382683, 0.000000]") !=
        std::string::npos);
  const auto still = quatray_cli(
      "render " + dir.file("box.gltf") + " -o " + dir.file("box.png") + " --width 96 --height 54",
      dir);
  CHECK(still.status == 0);
  CHECK(std::filesystem::exists(dir.file("box.png")));
  const auto moving = quatray_cli("animate " + dir.file("box.gltf") + " -o " +
                                      dir.file("f/f_##.png") + " --width 32 --height 18 --fps 2",
                                  dir);
  CHECK(moving.status == 0);
  CHECK(std::filesystem::exists(dir.file("f/f_03.png")));  // 2 s at 2 fps: frames 0-3
  CHECK_FALSE(std::filesystem::exists(dir.file("f/f_04.png")));
}

TEST_CASE("Bad glTF files name the file and the element, exit 2, write nothing", "[gltf][errors]") {
  TempDir dir;
  const auto fails_with = [&](const std::string& model, const std::string& text) {
    const auto r = quatray_cli("render " + model + " -o " + dir.file("out.png"), dir);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(text) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
  };
  {  // the .bin shorter than its buffer views
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    b.write(dir.file(""), "short", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]", 40);
    fails_with(dir.file("short.gltf"), "short.gltf: error: File size mismatch");
    fails_with(dir.file("short.gltf"), "short.bin, requestedBytes 168, but got 40");
  }
  {  // an index past the vertices
    GltfBuilder b;
    const int position = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int index = b.indices({0, 1, 7});
    b.write(dir.file(""), "index",
            "\"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": "
            "{\"POSITION\": " +
                std::to_string(position) + "}, \"indices\": " + std::to_string(index) + "}]}]");
    fails_with(dir.file("index.gltf"),
               "index.gltf: error: meshes[0].primitives[0] indices: index 7 is out of range "
               "(the primitive has 3 vertices)");
  }
  {  // an accessor of the wrong type for positions
    GltfBuilder b;
    const int position = b.floats({0, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
    b.write(dir.file(""), "type",
            "\"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": "
            "{\"POSITION\": " +
                std::to_string(position) + "}}]}]");
    fails_with(dir.file("type.gltf"),
               "type.gltf: error: accessors[0] (meshes[0].primitives[0] "
               "POSITION) must be of 3 components per element, but is VEC4");
  }
  {  // the .bin missing
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "lost", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    std::filesystem::remove(dir.file("lost.bin"));
    fails_with(path, "lost.gltf: error: ");
    fails_with(path, "lost.bin");
  }
  {  // in a scene's import: the glTF problem, then where the scene imports it
    dir.write("scene.yaml", "camera: {}\nnodes:\n  - {name: m, import: lost.gltf}\n");
    fails_with(dir.file("scene.yaml"), "scene.yaml:3:23: note: imported by node \"m\" here");
  }
}

namespace {

/// `quatray render FILE` fails with exit 2 and `text` in its messages, writing nothing.
void refused(const TempDir& dir, const std::string& file, const std::string& text) {
  const auto r = quatray_cli("render " + file + " -o " + dir.file("out.png"), dir);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(text) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("out.png")));
}

/// `json` as a .glb holding only its JSON chunk.
std::string write_glb(const TempDir& dir, const std::string& name, std::string json) {
  while (json.size() % 4) json += ' ';
  const auto u32 = [](std::size_t v) {
    const uint32_t x = uint32_t(v);
    return std::string(reinterpret_cast<const char*>(&x), 4);
  };
  return dir.write(name,
                   "glTF" + u32(2) + u32(20 + json.size()) + u32(json.size()) + "JSON" + json);
}

void replace_in(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  std::ofstream(path) << text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("glTF JSON nested past 256 levels is refused before the parser recurses",
          "[gltf][errors]") {
  TempDir dir;
  const std::string head = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ";
  const std::string json = head + std::string(100000, '[') + std::string(100000, ']') + "}";
  const std::string expected =
      "deeper than 256 levels (line 1, column " + std::to_string(head.size() + 256) + ")";
  dir.write("deep.gltf", json);
  refused(dir, dir.file("deep.gltf"),
          "deep.gltf: error: the JSON nests arrays and objects " + expected);  // the quick look
  dir.write("import.yaml", "camera: {}\nnodes:\n  - {name: m, import: deep.gltf}\n");
  refused(dir, dir.file("import.yaml"), expected);
  dir.write("shape.yaml",
            "camera: {}\nshapes:\n  deep: {type: mesh, file: deep.gltf}\nnodes:\n"
            "  - {name: m, shape: deep}\n");
  refused(dir, dir.file("shape.yaml"), expected);
  write_glb(dir, "deep.glb", json);
  refused(dir, dir.file("deep.glb"), "deep.glb: error: the JSON nests arrays and objects");
  // Brackets inside strings (escaped quotes too) are not nesting.
  GltfBuilder b;
  b.write(dir.file(""), "strings",
          "\"nodes\": [{\"name\": \"\\\"" + std::string(300, '[') + "\"}], \"extras\": [[[1]]]");
  CHECK(
      test::node_named(importing(dir, "strings.gltf"), "model/\"" + std::string(300, '[')).parent >=
      0);
}

TEST_CASE("glTF nodes form strict trees: a second parent or a repeated root is an error",
          "[gltf][errors]") {
  TempDir dir;
  const auto file = [&](const std::string& name, const std::string& body) {
    return GltfBuilder().write(dir.file(""), name, body);
  };
  // Each node listing the next twice: 2^depth copies if read per path.
  refused(dir, file("twice", "\"nodes\": [{\"children\": [1, 1]}, {\"children\": [2, 2]}, {}]"),
          "twice.gltf: error: nodes[0] lists nodes[1] twice as a child");
  refused(dir,
          file("two",
               "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"children\": [2]}, "
               "{\"children\": [2]}, {}]"),
          "two.gltf: error: nodes[2] has two parents, nodes[0] and nodes[1]");
  refused(dir, file("roots", "\"scenes\": [{\"nodes\": [0, 1, 0]}], \"nodes\": [{}, {}]"),
          "roots.gltf: error: scenes[0] lists nodes[0] twice among its roots");
  refused(dir,
          file("inner", "\"scenes\": [{\"nodes\": [0, 1]}], \"nodes\": [{\"children\": [1]}, {}]"),
          "inner.gltf: error: scenes[0] lists nodes[1] as a root, but it is a child of nodes[0]");
  refused(dir, file("far", "\"nodes\": [{\"children\": [7]}]"),
          "far.gltf: error: nodes[0].children refers to nodes[7], but the file has 1 nodes");
}

TEST_CASE("A glTF animation channel targeting a missing node is an error", "[gltf][errors]") {
  TempDir dir;
  GltfBuilder b;
  const int times = b.floats({0, 1}, "SCALAR");
  const int up = b.floats({0, 0, 0, 0, 1, 0}, "VEC3");
  b.write(dir.file(""), "lost",
          "\"nodes\": [{\"name\": \"n\"}], \"animations\": [{\"name\": \"rise\", \"samplers\": "
          "[{\"input\": " +
              std::to_string(times) + ", \"output\": " + std::to_string(up) +
              "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": "
              "\"translation\"}}, {\"sampler\": 0, \"target\": {\"node\": 5, \"path\": "
              "\"translation\"}}]}]");
  refused(dir, dir.file("lost.gltf"),
          "lost.gltf: error: animations[0].channels[1] (\"rise\") targets nodes[5], but the "
          "file has 1 nodes");
}

TEST_CASE("extensionsRequired: an extension quatray does not read is an error naming it",
          "[gltf][errors]") {
  TempDir dir;
  const auto requiring = [&](const std::string& extension) {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    return b.write(dir.file(""), "needs",
                   "\"extensionsUsed\": [\"" + extension + "\"], \"extensionsRequired\": [\"" +
                       extension + "\"], \"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
  };
  refused(dir, requiring("KHR_draco_mesh_compression"),
          "needs.gltf: error: the file requires the extension KHR_draco_mesh_compression "
          "(Draco-compressed meshes), which quatray does not read");
  refused(dir, requiring("EXT_meshopt_compression"),
          "the file requires the extension EXT_meshopt_compression (meshoptimizer-compressed "
          "buffers), which quatray does not read");
  refused(dir, requiring("EXT_made_up"),
          "the file requires the extension EXT_made_up, which quatray does not read");
  requiring("KHR_mesh_quantization");
  CHECK(load_gltf(dir.file("needs.gltf"), -1).parts.size() == 1);
}

TEST_CASE("A huge accessor count and a buffer uri naming a folder are located errors",
          "[gltf][errors]") {
  TempDir dir;
  {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "count", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    replace_in(path, "\"count\": 8", "\"count\": 4611686018427387904");  // 2^62
    refused(dir, path,
            "count.gltf: error: accessors[0] (meshes[0].primitives[0] POSITION) has count "
            "4611686018427387904, which needs more than 2^64 bytes of bufferViews[0], which "
            "has 96");
  }
  {
    GltfBuilder b;
    const std::string mesh = cube_mesh(b);
    const std::string path =
        b.write(dir.file(""), "dot", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
    replace_in(path, "\"uri\": \"dot.bin\"", "\"uri\": \".\"");
    refused(dir, path, "dot.gltf: error: buffers[0]: its uri names ");
    refused(dir, path, ": it is a folder, not a regular file");
  }
}

TEST_CASE("glTF rotation keys as normalized integers: the spec's conversions",
          "[gltf][animation]") {
  TempDir dir;
  GltfBuilder b;
  const int times = b.floats({0, 1}, "SCALAR");
  // From no turn to 90° about z, and (signed) to −90° about z with the clamped −128.
  const int bytes = b.integers({0, 0, 0, 127, 0, 0, -128, 127}, 5120, "VEC4", true);
  const int ubytes = b.integers({0, 0, 0, 255, 0, 0, 255, 255}, 5121, "VEC4", true);
  const int shorts = b.integers({0, 0, 0, 32767, 0, 0, -32768, 32767}, 5122, "VEC4", true);
  const int ushorts = b.integers({0, 0, 0, 65535, 0, 0, 65535, 65535}, 5123, "VEC4", true);
  const int plain = b.integers({0, 0, 0, 1, 0, 0, 1, 1}, 5120, "VEC4", false);
  std::string samplers, channels, nodes;
  int i = 0;
  for (int output : {bytes, ubytes, shorts, ushorts, plain}) {
    samplers += std::string(i ? ", " : "") + "{\"input\": " + std::to_string(times) +
                ", \"output\": " + std::to_string(output) + "}";
    channels += std::string(i ? ", " : "") + "{\"sampler\": " + std::to_string(i) +
                ", \"target\": {\"node\": " + std::to_string(i) + ", \"path\": \"rotation\"}}";
    nodes += std::string(i ? ", " : "") + "{\"name\": \"n" + std::to_string(i) + "\"}";
    ++i;
  }
  const std::string body = "\"nodes\": [" + nodes + "], \"animations\": [{\"samplers\": [" +
                           samplers + "], \"channels\": [" + channels + "]}]";
  b.write(dir.file(""), "packed", body);
  // Not normalized: glTF 2.0 has no plain integers for rotations.
  refused(dir, dir.file("packed.gltf"),
          "packed.gltf: error: accessors[5] (animations[0].samplers[4] output) must hold floats "
          "or normalized bytes or shorts, got componentType 5120");
  replace_in(dir.file("packed.gltf"),
             ", {\"sampler\": 4, \"target\": {\"node\": 4, \"path\": "
             "\"rotation\"}}",
             "");
  const Scene s = importing(dir, "packed.gltf");
  const auto at = [&](double t, int n) {
    return local_pose(s, test::node_named(s, "model/n" + std::to_string(n)), t).local_rotation;
  };
  for (int n = 0; n < 4; ++n) {
    INFO("node " << n);
    CHECK(test::same_rotation(at(0, n), Quat(1, 0, 0, 0), 1e-7));
    const double sign = n % 2 ? 1 : -1;  // the signed types go to −90°
    CHECK(test::same_rotation(at(1, n), quat_from_axis_angle({0, 0, sign}, kPi / 2), 1e-7));
    CHECK(test::same_rotation(at(0.5, n), quat_from_axis_angle({0, 0, sign}, kPi / 4), 1e-7));
  }
}

TEST_CASE("A glTF file's buffers are read only where the scene may read", "[gltf][input][errors]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("scene"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  GltfBuilder b;
  const std::string mesh = cube_mesh(b);
  const std::string path =
      b.write(dir.file("scene"), "cube", "\"nodes\": [{\"mesh\": 0}], \"meshes\": [" + mesh + "]");
  std::filesystem::rename(dir.file("scene/cube.bin"), dir.file("elsewhere/cube.bin"));
  replace_in(path, "\"uri\": \"cube.bin\"", "\"uri\": \"../elsewhere/cube.bin\"");
  const std::string imported =
      dir.write("scene/import.yaml", "camera: {}\nnodes: [{import: cube.gltf}]\n");
  const std::string shaped =
      dir.write("scene/shape.yaml",
                "camera: {}\nshapes: {c: {type: mesh, file: cube.gltf}}\nnodes: [{shape: c}]\n");
  for (const std::string& scene : {imported, shaped}) {
    const quatray::test::Run r = quatray::test::quatray_cli("explain " + scene, dir);
    CHECK(r.status == 2);
    CHECK(r.err.find("buffers[0]: its uri names ") != std::string::npos);
    CHECK(r.err.find("it is outside the folders a scene may read") != std::string::npos);
    CHECK(quatray::test::quatray_cli("explain " + scene + " --allow-path " + dir.file("elsewhere"),
                                     dir)
              .status == 0);
  }
}
