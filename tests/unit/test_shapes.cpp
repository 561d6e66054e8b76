// Built-in shapes at their documented sizes, meshes from OBJ files, and the
// perspective camera's geometry, checked by which pixels an object covers.
#include "render_support.hpp"

using namespace quatray;
using test::covered;
using test::render_scene;

namespace {
/// An orthographic view showing [−2, 2]² on a 200x200 image: along −Z (front), or
/// down −Y with +X right and +Z down (top).
Image view(const std::string& node, bool top = false, const std::string& extra = "") {
  const std::string camera =
      top ? "camera: {position: [0, 10, 0], up: [0, 0, -1], projection: orthographic, height: 4}\n"
          : "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n";
  return render_scene("output: {width: 200, height: 200, samples: 1, alpha: true}\n" + camera +
                      extra + "nodes:\n  - " + node + "\n");
}
/// Whether world point (a, b) of the view plane is covered: (x, y) front, (x, z) top.
bool at(const Image& image, double a, double b, bool top = false) {
  const int x = static_cast<int>((a + 2) / 4 * 200);
  const int y = static_cast<int>((top ? b + 2 : 2 - b) / 4 * 200);
  return covered(image, x, y);
}
}  // namespace

TEST_CASE("sphere: radius 1, and the radius key", "[shapes]") {
  const Image unit = view("{shape: sphere}");
  CHECK(at(unit, 0.97, 0));
  CHECK_FALSE(at(unit, 1.03, 0));
  CHECK(at(unit, 0, -0.97));
  const Image half = view("{shape: ball}", false, "shapes: {ball: {type: sphere, radius: 0.5}}\n");
  CHECK(at(half, 0.47, 0));
  CHECK_FALSE(at(half, 0.53, 0));
}

TEST_CASE("box: edges 1, centred; size [x, y, z]", "[shapes]") {
  const Image unit = view("{shape: box}");
  CHECK(at(unit, 0.48, 0.48));
  CHECK_FALSE(at(unit, 0.52, 0));
  CHECK_FALSE(at(unit, 0, -0.52));
  const Image slab =
      view("{shape: slab}", false, "shapes: {slab: {type: box, size: [3, 0.5, 1]}}\n");
  CHECK(at(slab, 1.48, 0.23));
  CHECK_FALSE(at(slab, 0, 0.27));
}

TEST_CASE("cylinder: radius 0.5, height 1, axis +Y", "[shapes]") {
  const Image side = view("{shape: cylinder}");
  CHECK(at(side, 0.48, 0.48));
  CHECK_FALSE(at(side, 0.52, 0));
  CHECK_FALSE(at(side, 0, 0.52));
  const Image top = view("{shape: cylinder}", true);
  CHECK(at(top, 0.34, 0.34, true));  // inside the circle of radius 0.5
  CHECK_FALSE(at(top, 0.37, 0.37, true));
}

TEST_CASE("cone: base radius 0.5 at y = −0.5, apex at +0.5", "[shapes]") {
  const Image side = view("{shape: cone}");
  CHECK(at(side, 0.45, -0.48));
  CHECK(at(side, 0, 0.48));
  CHECK_FALSE(at(side, 0.1, 0.4));  // radius there is 0.05
  CHECK(at(side, 0.2, 0.0));        // radius there is 0.25
  CHECK_FALSE(at(side, 0.3, 0.0));
}

TEST_CASE("torus: major 1, minor 0.25, in the XZ plane", "[shapes]") {
  const Image top = view("{shape: torus}", true);
  CHECK(at(top, 1.0, 0, true));
  CHECK(at(top, 0, 1.2, true));
  CHECK_FALSE(at(top, 0, 0, true));
  CHECK_FALSE(at(top, 0.7, 0, true));
  CHECK_FALSE(at(top, 1.3, 0, true));
  const Image side = view("{shape: torus}");
  CHECK(at(side, 1.0, 0.23));
  CHECK_FALSE(at(side, 1.0, 0.27));
}

TEST_CASE("plane: 10 x 10 in the XZ plane, normal +Y", "[shapes]") {
  const Image top = view("{shape: plane, scale: 0.1}", true);
  CHECK(at(top, 0.48, -0.48, true));
  CHECK_FALSE(at(top, 0.52, 0, true));
  const Image edge_on = view("{shape: plane}");  // seen edge-on it covers nothing
  int any = 0;
  for (const auto& p : edge_on.pixels) any += p.a > 0;
  CHECK(any == 0);
}

TEST_CASE("arrow: from the origin along +Y, length 1; axes: red +X, green +Y, blue +Z",
          "[shapes]") {
  const Image arrow = view("{shape: arrow}");
  CHECK(at(arrow, 0, 0.03));
  CHECK(at(arrow, 0, 0.97));
  CHECK_FALSE(at(arrow, 0, 1.03));
  CHECK_FALSE(at(arrow, 0, -0.03));
  const Image axes = view("{shape: axes}", false, "ambient: 1\nlights: []\n");
  auto colour = [&](double a, double b) {
    return axes.at(static_cast<int>((a + 2) / 4 * 200), static_cast<int>((2 - b) / 4 * 200));
  };
  const glm::vec4 x = colour(0.8, 0), y = colour(0, 0.8);
  CHECK(x.r > 4 * x.g);
  CHECK(y.g > 4 * y.r);
  const Image from_top = view("{shape: axes}", true, "ambient: 1\nlights: []\n");
  const glm::vec4 z = from_top.at(100, static_cast<int>((0.8 + 2) / 4 * 200));
  CHECK(z.b > 4 * z.r);
}

TEST_CASE("Perspective: vertical fov, horizontal field from the aspect ratio", "[shapes][camera]") {
  // fov 90 at distance 10: the image's top edge is 10 units up. A small sphere at
  // x = 5 lands at 2x/W − 1 = 5 / (10 · aspect) with aspect 2, i.e. x = 0.625 W.
  const Image image = render_scene(
      "output: {width: 400, height: 200, samples: 1, alpha: true}\n"
      "camera: {position: [0, 0, 10], fov: 90}\n"
      "shapes: {dot: {type: sphere, radius: 0.2}}\n"
      "nodes: [{shape: dot, translate: [5, 0, 0]}, {shape: dot, translate: [0, 9.7, 0]}]\n");
  CHECK(covered(image, 250, 100));
  CHECK_FALSE(covered(image, 262, 100));
  CHECK_FALSE(covered(image, 238, 100));
  CHECK(covered(image, 200, 2));  // 9.7 of 10 units up: 1.5 px below the top edge
  CHECK_FALSE(covered(image, 200, 12));
}

TEST_CASE("OBJ meshes load, instance and turn like any shape", "[shapes][mesh]") {
  test::TempDir dir;
  // A unit square in the XY plane made of two triangles, with normals.
  dir.write("square.obj",
            "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nvn 0 0 1\n"
            "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n");
  const std::string scene = dir.write(
      "s.yaml",
      "output: {width: 200, height: 200, samples: 1, alpha: true}\n"
      "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n"
      "shapes: {square: {type: mesh, file: square.obj}}\n"
      "nodes:\n  - {shape: square, translate: [-1, 0, 0]}\n"
      "  - {shape: square, translate: [1, 0, 0], rotate: {axis: [0, 0, 1], angle: 45}}\n");
  const Scene s = load_scene(scene);
  Device device;
  InstancedScene instances(device, s);
  CHECK(instances.instance_count() == 2);
  RenderSettings settings{200, 200, 1, 0, true, 0};
  RenderStats stats;
  const Image image = render(s, instances, settings, stats);
  auto at_world = [&](double a, double b) {
    return covered(image, static_cast<int>((a + 2) / 4 * 200), static_cast<int>((2 - b) / 4 * 200));
  };
  CHECK(at_world(-1.45, 0.45));  // the plain square's corner
  CHECK_FALSE(at_world(-1.55, 0));
  CHECK(at_world(1 + 0.68, 0));  // the turned one reaches √2/2 along x
  CHECK_FALSE(at_world(1 + 0.45, 0.45));
}

TEST_CASE("A broken OBJ file is a located scene error", "[shapes][mesh][errors]") {
  test::TempDir dir;
  dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const std::string scene = dir.write(
      "s.yaml", "camera: {}\nshapes:\n  bad: {type: mesh, file: bad.obj}\nnodes: [{shape: bad}]\n");
  const Scene s = load_scene(scene);
  Device device;
  try {
    InstancedScene instances(device, s);
    FAIL("expected a SceneError");
  } catch (const SceneError& e) {
    REQUIRE(e.messages.size() == 1);
    INFO(e.messages[0]);
    CHECK(e.messages[0].rfind(scene + ":3:27: error: ", 0) == 0);
    CHECK(e.messages[0].find("bad.obj") != std::string::npos);
    CHECK(e.messages[0].find("(shape \"bad\")") != std::string::npos);
  }
}

TEST_CASE("PLY (with normals: smooth) and STL meshes load like OBJ", "[shapes][mesh]") {
  test::TempDir dir;
  // The same unit square as above, as ASCII PLY with vertex normals and as binary STL.
  dir.write("square.ply",
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "-0.5 -0.5 0 0 0 1\n0.5 -0.5 0 0 0 1\n0.5 0.5 0 0 0 1\n-0.5 0.5 0 0 0 1\n"
            "4 0 1 2 3\n");
  {
    std::ofstream stl(dir.file("square.stl"), std::ios::binary);
    const char header[80] = "binary STL written by quatray's tests";
    stl.write(header, 80);
    const uint32_t count = 2;
    stl.write(reinterpret_cast<const char*>(&count), 4);
    const float tris[2][12] = {{0, 0, 1, -0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0},
                               {0, 0, 1, -0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0}};
    for (const auto& t : tris) {
      stl.write(reinterpret_cast<const char*>(t), sizeof t);
      const uint16_t attributes = 0;
      stl.write(reinterpret_cast<const char*>(&attributes), 2);
    }
  }
  for (const char* file : {"square.ply", "square.stl"}) {
    INFO(file);
    ShapeDesc shape;
    shape.type = ShapeType::Mesh;
    shape.file = dir.file(file);
    const ShapeGeometry g = build_shape(shape);
    REQUIRE(g.parts.size() == 1);
    CHECK(g.parts[0].mesh.triangles.size() == 2);  // the PLY quad, triangulated
    glm::vec3 low(1e9f), high(-1e9f);
    for (const auto& p : g.parts[0].mesh.positions)
      low = glm::min(low, p), high = glm::max(high, p);
    CHECK(low == glm::vec3(-0.5f, -0.5f, 0));
    CHECK(high == glm::vec3(0.5f, 0.5f, 0));
    if (std::string(file) == "square.ply") {
      REQUIRE(g.parts[0].mesh.normals.size() == 4);  // the file's normals, for smooth shading
      CHECK(g.parts[0].mesh.normals[2] == glm::vec3(0, 0, 1));
    } else {
      CHECK(g.parts[0].mesh.normals.empty());  // STL's face normals: the geometric ones
    }
  }
  // A face past the vertices is an error naming the file, never a read out of bounds.
  dir.write("bad.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  ShapeDesc bad;
  bad.type = ShapeType::Mesh;
  bad.file = dir.file("bad.ply");
  try {
    build_shape(bad);
    FAIL("a face past the vertices loaded");
  } catch (const GeometryError& e) {
    CHECK(std::string(e.what()).find("bad.ply") != std::string::npos);
  }
}

TEST_CASE("Fuzz findings stay fixed: each kept input loads or fails cleanly",
          "[shapes][mesh][fuzz]") {
  // fuzz/regressions: inputs that once hung, aborted or leaked (see its README).
  test::TempDir dir;
  const std::string folder = std::string(QUATRAY_SOURCE_DIR) + "/fuzz/regressions";
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("mesh-", 0) != 0) continue;
    INFO(name);
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    REQUIRE_FALSE(bytes.empty());
    static const char* const kExtensions[] = {".obj", ".ply", ".stl"};
    ShapeDesc shape;
    shape.type = ShapeType::Mesh;
    shape.file =
        dir.write(name + kExtensions[static_cast<unsigned char>(bytes[0]) % 3], bytes.substr(1));
    try {
      build_shape(shape);
    } catch (const GeometryError& e) {
      CHECK(std::string(e.what()).find(shape.file) != std::string::npos);
    }
    ++seen;
  }
  CHECK(seen >= 3);
}
