// quatray export: the scene at a moment as one mesh in world space, checked against
// what the renderer builds (its prototypes' triangles, Embree's bounds of the posed
// scene) and against the shapes' own vertices moved by hand.
#include <embree3/rtcore.h>

#include <cstring>
#include <filesystem>

#include "accel/instances.hpp"
#include "cli_support.hpp"
#include "geometry/shape_geometry.hpp"
#include "loader_support.hpp"

using namespace quatray;
using test::quatray_cli;
using test::Run;
using test::TempDir;

namespace {

const std::string kCamera = "camera: {position: [0, 0, 10]}\n";

/// What an exported file holds: the vertices, the faces (0-based) and, for OBJ, the
/// object names and where each object's vertices start.
struct Exported {
  std::vector<glm::vec3> vertices;
  std::vector<glm::uvec3> faces;
  std::vector<std::string> names;
  std::vector<std::size_t> first_vertex;
};

Exported read_obj(const std::string& path) {
  Exported e;
  std::istringstream in(test::slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "o") {
      e.names.push_back(line.substr(2));
      e.first_vertex.push_back(e.vertices.size());
    } else if (kind == "v") {
      glm::vec3 v;
      words >> v.x >> v.y >> v.z;
      e.vertices.push_back(v);
    } else if (kind == "f") {
      glm::uvec3 f;
      words >> f.x >> f.y >> f.z;
      e.faces.push_back(f - 1u);
      std::string more;
      CHECK_FALSE(words >> more);  // triangles only
    } else {
      CHECK(kind == "#");
    }
  }
  return e;
}

/// Reads the binary PLY the export writes, checking its header line by line.
Exported read_ply(const std::string& path) {
  const std::string bytes = test::slurp(path);
  const std::size_t end = bytes.find("end_header\n");
  REQUIRE(end != std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::vector<std::string> lines;
  for (std::string l; std::getline(header, l);) lines.push_back(l);
  REQUIRE(lines.size() == 9);
  CHECK(lines[0] == "ply");
  CHECK(lines[1] == "format binary_little_endian 1.0");
  CHECK(lines[2].rfind("comment quatray export of ", 0) == 0);
  CHECK(lines[4] == "property float x");
  CHECK(lines[5] == "property float y");
  CHECK(lines[6] == "property float z");
  CHECK(lines[8] == "property list uchar int vertex_indices");
  REQUIRE(lines[3].rfind("element vertex ", 0) == 0);
  REQUIRE(lines[7].rfind("element face ", 0) == 0);
  const std::size_t vertices = std::stoul(lines[3].substr(15));
  const std::size_t faces = std::stoul(lines[7].substr(13));
  std::size_t at = end + 11;
  REQUIRE(bytes.size() == at + 12 * vertices + 13 * faces);
  Exported e;
  for (std::size_t i = 0; i < vertices; ++i, at += 12) {
    glm::vec3 v;
    std::memcpy(&v[0], bytes.data() + at, 12);
    e.vertices.push_back(v);
  }
  for (std::size_t i = 0; i < faces; ++i, at += 13) {
    CHECK(bytes[at] == 3);
    std::int32_t f[3];
    std::memcpy(f, bytes.data() + at + 1, 12);
    e.faces.emplace_back(f[0], f[1], f[2]);
  }
  return e;
}

/// Exports `yaml` (written to the folder as scene.yaml, with a camera when it has none)
/// to `output` in the folder, with more options.
Run export_scene(const TempDir& dir, const std::string& yaml, const std::string& output,
                 const std::string& options = "") {
  const bool camera = yaml.find("camera:") != std::string::npos;
  const std::string scene = dir.write("scene.yaml", (camera ? "" : kCamera) + yaml);
  return quatray_cli("export " + scene + " -o " + dir.file(output) + " " + options, dir);
}

glm::vec3 normal_of(const Exported& e, std::size_t f) {
  const glm::uvec3 t = e.faces[f];
  return glm::cross(e.vertices[t.y] - e.vertices[t.x], e.vertices[t.z] - e.vertices[t.x]);
}

glm::vec3 centroid_of(const Exported& e, std::size_t f) {
  const glm::uvec3 t = e.faces[f];
  return (e.vertices[t.x] + e.vertices[t.y] + e.vertices[t.z]) / 3.0f;
}

/// How many faces of a convex object about `centre` face away from it.
std::size_t outward_faces(const Exported& e, glm::vec3 centre) {
  std::size_t out = 0;
  for (std::size_t f = 0; f < e.faces.size(); ++f)
    out += glm::dot(normal_of(e, f), centroid_of(e, f) - centre) > 0;
  return out;
}

}  // namespace

TEST_CASE("export: a turned and moved box is its corners turned and moved", "[export]") {
  TempDir dir;
  const Run r = export_scene(dir,
                             "shapes: {slab: {type: box, size: [2, 1, 0.5]}}\n"
                             "nodes:\n"
                             "  - {name: b, shape: slab, translate: [1, 2, 3],\n"
                             "     rotate: {axis: [0, 1, 0], angle: 90}}\n",
                             "box.obj");
  REQUIRE(r.status == 0);
  const Exported e = read_obj(dir.file("box.obj"));
  ShapeDesc slab;
  slab.type = ShapeType::Box;
  slab.size = Vec3(2, 1, 0.5);
  const TriangleMesh box = build_shape(slab).parts.at(0).mesh;
  REQUIRE(e.vertices.size() == box.positions.size());
  REQUIRE(e.faces.size() == box.triangles.size());
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    // 90° about +y: (x, y, z) → (z, y, −x), then the move.
    const glm::vec3 p = box.positions[i];
    const glm::vec3 expected(p.z + 1, p.y + 2, -p.x + 3);
    CHECK(glm::length(e.vertices[i] - expected) < 1e-6f);
  }
  for (std::size_t f = 0; f < box.triangles.size(); ++f) CHECK(e.faces[f] == box.triangles[f]);
  CHECK(e.names == std::vector<std::string>{"b"});
  CHECK(r.err.rfind(
            "quatray: wrote " + dir.file("box.obj") + ": 1 instances, 24 vertices, 12 triangles, ",
            0) == 0);
  CHECK(r.err.find(" s\n") != std::string::npos);
}

TEST_CASE("export: the triangles are the renderer's, a scatter's copies each", "[export]") {
  TempDir dir;
  const std::string yaml =
      "shapes: {ring: {type: torus, segments: [24, 12]}}\n"
      "nodes:\n"
      "  - {name: group, translate: [0, 1, 0], children: [{name: axes, shape: axes}]}\n"
      "  - {name: can, shape: cylinder}\n"
      "  - {name: rings, shape: ring, scatter: {count: 3, within: [[-1, -1, -1], [1, 1, 1]]}}\n"
      "  - {name: arrow, shape: arrow}\n";
  const Run r = export_scene(dir, yaml, "all.obj");
  REQUIRE(r.status == 0);
  const Exported e = read_obj(dir.file("all.obj"));
  // The renderer's prototypes, one instance per node or copy.
  const Scene scene = test::load(kCamera + yaml);
  Device device;
  InstancedScene instances(device, scene);
  std::size_t triangles = 0;
  for (std::size_t id = 0; id < instances.instance_count(); ++id)
    triangles += instances.prototype(instances.instance(id).prototype).triangle_count();
  CHECK(e.faces.size() == triangles);
  CHECK(instances.instance_count() == 6);
  // Explain's order: nodes in scene order, copies after their node; groups give nothing.
  CHECK(e.names ==
        std::vector<std::string>{"axes", "can", "rings[0]", "rings[1]", "rings[2]", "arrow"});
  const std::size_t ring = e.first_vertex[3] - e.first_vertex[2];
  CHECK(e.first_vertex[4] - e.first_vertex[3] == ring);
  CHECK(e.first_vertex[5] - e.first_vertex[4] == ring);
  CHECK(ring == build_shape(scene.shapes[test::node_named(scene, "rings").shape])
                    .parts[0]
                    .mesh.positions.size());
  CHECK(r.err.find(": 6 instances, ") != std::string::npos);
  for (const glm::uvec3& f : e.faces)
    CHECK(glm::all(glm::lessThan(f, glm::uvec3(e.vertices.size()))));
}

TEST_CASE("export: the bounds are those of the posed scene", "[export]") {
  TempDir dir;
  // Right-angle turns only, so Embree's bounds of each instance are exact too.
  const std::string yaml =
      "shapes: {ball: {type: sphere, radius: 0.5}, ring: {type: torus, major: 2, minor: 0.5}}\n"
      "nodes:\n"
      "  - {name: arm, translate: [1, 0, 0], rotate: {axis: [0, 0, 1], angle: 90},\n"
      "     children: [{name: ball, shape: ball, translate: [3, 0, 0], scale: [1, 2, 1]}]}\n"
      "  - {name: ring, shape: ring, translate: [0, 0, -4], rotate: {axis: [1, 0, 0], angle: "
      "90}}\n"
      "  - {name: slab, shape: box, scale: [-3, 1, 1], translate: [-5, 0, 0]}\n";
  REQUIRE(export_scene(dir, yaml, "b.ply").status == 0);
  const Exported e = read_ply(dir.file("b.ply"));
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& v : e.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);

  const Scene scene = test::load(kCamera + yaml);
  Device device;
  InstancedScene instances(device, scene);
  RTCBounds b;
  rtcGetSceneBounds(instances.scene(), &b);
  CHECK(glm::length(lo - glm::vec3(b.lower_x, b.lower_y, b.lower_z)) < 1e-5f);
  CHECK(glm::length(hi - glm::vec3(b.upper_x, b.upper_y, b.upper_z)) < 1e-5f);
  // And by hand: the ball's centre is at (1, 3, 0), its half-sizes (1, 0.5, 0.5) after
  // the arm's turn; the ring stands in the xy plane around (0, 0, −4); the slab spans x
  // from −6.5 to −3.5.
  CHECK(glm::length(lo - glm::vec3(-6.5f, -2.5f, -4.5f)) < 1e-5f);
  CHECK(glm::length(hi - glm::vec3(2.5f, 3.5f, 0.5f)) < 1e-5f);
}

TEST_CASE("export: OBJ and PLY hold the same vertices and faces", "[export]") {
  TempDir dir;
  const std::string yaml =
      "nodes:\n"
      "  - {name: spin, shape: torus, rotate: {axis: [1, 2, 3], angle: 37}, scale: 0.7,\n"
      "     animate: {spin: {axis: [0, 1, 0], speed: 45}}}\n"
      "  - {name: flip, shape: cone, scale: [1, -1, 1]}\n"
      "  - {name: many, shape: sphere, scatter: {count: 2, seed: 7, within: [[0, 0, 0], [1, 1, "
      "1]]}}\n";
  REQUIRE(export_scene(dir, yaml, "m.obj", "--time 0.3").status == 0);
  REQUIRE(export_scene(dir, yaml, "m.ply", "--time 0.3").status == 0);
  const Exported obj = read_obj(dir.file("m.obj"));
  const Exported ply = read_ply(dir.file("m.ply"));
  CHECK(obj.vertices == ply.vertices);  // %.9g reads back as the very float
  CHECK(obj.faces == ply.faces);
  // quatray's own PLY reader takes the file as a mesh.
  const TriangleMesh back = load_ply(dir.file("m.ply"));
  CHECK(back.positions == ply.vertices);
  CHECK(back.triangles == ply.faces);
}

TEST_CASE("export: spheres become 64 x 32 UV spheres, or their segments", "[export]") {
  TempDir dir;
  Run r = export_scene(dir, "nodes: [{name: s, shape: sphere, translate: [0, 1, 0]}]\n", "s.obj");
  REQUIRE(r.status == 0);
  Exported e = read_obj(dir.file("s.obj"));
  CHECK(e.vertices.size() == 33 * 65);
  CHECK(e.faces.size() == 2 * 64 * 31);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& v : e.vertices) {
    CHECK(std::abs(glm::length(v - glm::vec3(0, 1, 0)) - 1.0f) < 1e-6f);
    lo = glm::min(lo, v), hi = glm::max(hi, v);
  }
  CHECK(glm::length(lo - glm::vec3(-1, 0, -1)) < 1e-6f);
  CHECK(glm::length(hi - glm::vec3(1, 2, 1)) < 1e-6f);
  CHECK(outward_faces(e, glm::vec3(0, 1, 0)) == e.faces.size());
  r = export_scene(dir,
                   "shapes: {ball: {type: sphere, segments: [16, 8]}}\n"
                   "nodes: [{shape: ball}]\n",
                   "s.obj");
  REQUIRE(r.status == 0);
  e = read_obj(dir.file("s.obj"));
  CHECK(e.faces.size() == 2 * 16 * 7);
  CHECK(e.names == std::vector<std::string>{"nodes[0]"});
}

TEST_CASE("export: a mirroring scale keeps faces facing outwards", "[export]") {
  TempDir dir;
  for (const char* scale : {"[1, 1, 1]", "[-1, 1, 1]", "[2, -1, 0.5]", "[-1, -1, -1]"}) {
    for (const char* shape : {"box", "sphere"}) {
      INFO(shape << " scaled " << scale);
      const Run r = export_scene(dir,
                                 std::string("nodes: [{shape: ") + shape +
                                     ", translate: [3, 0, 0], scale: " + scale + "}]\n",
                                 "m.ply");
      REQUIRE(r.status == 0);
      const Exported e = read_ply(dir.file("m.ply"));
      CHECK(outward_faces(e, glm::vec3(3, 0, 0)) == e.faces.size());
    }
  }
  // A copy of a scatter under a mirrored parent, too.
  const Run r = export_scene(dir,
                             "nodes: [{scale: [1, 1, -1], children: [{name: c, shape: box,\n"
                             "  scatter: {count: 1, within: [[0, 0, 2], [0, 0, 2]]}}]}]\n",
                             "m.ply");
  REQUIRE(r.status == 0);
  const Exported e = read_ply(dir.file("m.ply"));
  CHECK(outward_faces(e, glm::vec3(0, 0, -2)) == e.faces.size());
}

TEST_CASE("export: --time and --frame pose a spinning node", "[export]") {
  TempDir dir;
  const std::string yaml = test::spinner_scene(2);  // a 2 x 0.3 x 0.3 bar, 90°/s about z
  REQUIRE(export_scene(dir, yaml, "t0.obj").status == 0);
  REQUIRE(export_scene(dir, yaml, "t1.obj", "--time 1").status == 0);
  REQUIRE(export_scene(dir, yaml, "f4.obj", "--frame 4").status == 0);  // 4 fps: t = 1
  const Exported a = read_obj(dir.file("t0.obj")), b = read_obj(dir.file("t1.obj"));
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const glm::vec3 p = a.vertices[i];
    CHECK(glm::length(b.vertices[i] - glm::vec3(-p.y, p.x, p.z)) < 1e-6f);
  }
  CHECK(a.vertices != b.vertices);
  CHECK(test::slurp(dir.file("f4.obj")) == test::slurp(dir.file("t1.obj")));
}

TEST_CASE("export: wrong names and inputs are refused, and nothing is written", "[export]") {
  TempDir dir;
  const std::string yaml = "nodes: [{name: b, shape: box}]\n";
  for (const char* name : {"x.stl", "x.png", "x", "x.ply.txt"}) {
    const Run r = export_scene(dir, yaml, name);
    CHECK(r.status == 2);
    CHECK(r.err.find(".ply or .obj") != std::string::npos);
  }
  const std::string scene = dir.file("scene.yaml");
  Run r = quatray_cli("export " + scene, dir);  // no -o
  CHECK(r.status == 2);
  // Over the scene file itself, or a mesh it reads.
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  dir.write("m.yaml",
            kCamera + "shapes: {tri: {type: mesh, file: tri.obj}}\nnodes: [{shape: tri}]\n");
  r = quatray_cli("export " + dir.file("m.yaml") + " -o " + dir.file("tri.obj"), dir);
  CHECK(r.status == 2);
  INFO(r.err);
  CHECK(r.err.find("refusing to overwrite it") != std::string::npos);
  CHECK(test::slurp(dir.file("tri.obj")) == "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  // A scene error: exit 2, no file.
  r = export_scene(dir, "nodes: [{shape: nosuch}]\n", "bad.ply");
  CHECK(r.status == 2);
  CHECK(r.err.rfind(dir.file("scene.yaml") + ":2:", 0) == 0);
  // A folder that cannot be made: exit 1.
  dir.write("file", "not a folder");
  r = export_scene(dir, yaml, "file/x.ply");
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot write") != std::string::npos);
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("")))
    left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"file", "m.yaml", "scene.yaml", "stderr.txt", "stdout.txt",
                                         "tri.obj"});
}

TEST_CASE("export: parent folders are made and the mesh is written whole", "[export]") {
  TempDir dir;
  const Run r = export_scene(dir, "nodes: [{name: \"a b\", shape: plane}]\n", "sub/dir/p.obj");
  REQUIRE(r.status == 0);
  const Exported e = read_obj(dir.file("sub/dir/p.obj"));
  CHECK(e.names == std::vector<std::string>{"a b"});
  CHECK(e.vertices.size() == 4);
  CHECK(e.faces.size() == 2);
  CHECK(outward_faces(e, glm::vec3(0, -1, 0)) == 2);  // the plane faces +y
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("sub/dir")))
    files += entry.is_regular_file();
  CHECK(files == 1);  // no temporary left beside it
}

TEST_CASE("export: more vertices than PLY indices reach are refused before writing", "[export]") {
  TempDir dir;
  // 1.1 M spheres of 2145 vertices: 2.36e9, past 2^31 − 1 (the copies are never made).
  const Run r = export_scene(dir,
                             "nodes: [{name: s, shape: sphere, scatter: {count: 1100000,\n"
                             "  within: [[0, 0, 0], [1, 1, 1]]}}]\n",
                             "huge.ply");
  CHECK(r.status == 2);
  CHECK(r.err.find("2359500000 vertices are more than a PLY file's int indices reach "
                   "(2147483647); write .obj") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("huge.ply")));
}

TEST_CASE("export: a full disk fails the export and leaves nothing", "[export]") {
  TempDir dir;
  // 128 KiB of tmpfs: too small for the PLY (refused before writing, its size is known)
  // and for the OBJ (which fails as it writes: its least size fits).
  const std::string scene = dir.write("s.yaml", kCamera +
                                                    "shapes: {ball: {type: sphere, segments: [16, "
                                                    "8]}}\n"
                                                    "nodes: [{shape: ball, scatter: {count: 30, "
                                                    "within: [[0, 0, 0], [1, 1, 1]]}}]\n");
  const std::string mount = dir.file("disk");
  std::filesystem::create_directories(mount);
  std::string inside = "mount -t tmpfs -o size=128k tmpfs " + mount;
  for (const char* name : {"m.ply", "m.obj"})
    inside += std::string(" && { \"") + test::quatray_binary() + "\" export " + scene + " -o " +
              mount + "/" + name + " 2>>" + dir.file("err.txt") + "; echo $? >>" +
              dir.file("status") + "; }";
  inside += " && ls -A " + mount + " >" + dir.file("left.txt");
  if (!test::run_with_tmpfs(dir, mount, inside)) {
    WARN("no tmpfs could be mounted here (no user namespaces, not root): skipped");
    return;
  }
  const std::string err = test::slurp(dir.file("err.txt"));
  INFO(err);
  CHECK(test::slurp(dir.file("status")) == "1\n1\n");
  CHECK(err.find("m.ply: it takes at least 0.1 MiB and ") != std::string::npos);
  CHECK(err.find("m.obj: No space left on device") != std::string::npos);
  CHECK(test::slurp(dir.file("left.txt")).empty());
}

TEST_CASE("export: --set and expressions of t place what is written", "[export]") {
  TempDir dir;
  // A unit box at x = 2 · d · cos(90° t): d from --set, t from --time.
  const std::string yaml =
      "params: {d: 1}\n"
      "nodes: [{name: b, shape: box, translate: [\"=2*d*cosd(90*t)\", 0, 0]}]\n";
  REQUIRE(export_scene(dir, yaml, "a.obj", "--set d=3").status == 0);
  REQUIRE(export_scene(dir, yaml, "b.obj", "--set d=3 --time 2").status == 0);
  const Exported a = read_obj(dir.file("a.obj")), b = read_obj(dir.file("b.obj"));
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const float x = a.vertices[i].x;  // the box spans 5.5 .. 6.5 at t = 0
    CHECK((std::abs(x - 5.5f) < 1e-5f || std::abs(x - 6.5f) < 1e-5f));
    CHECK(glm::length(b.vertices[i] - (a.vertices[i] - glm::vec3(12, 0, 0))) < 1e-5f);
  }
  const Run r = export_scene(dir, yaml, "c.obj", "--set e=3");
  CHECK(r.status == 2);
  CHECK(r.err.find("\"d\"") != std::string::npos);  // the closest name
  CHECK_FALSE(std::filesystem::exists(dir.file("c.obj")));
}
