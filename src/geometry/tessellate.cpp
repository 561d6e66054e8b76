// Tessellation of the built-in shapes, finely enough for smooth silhouettes at 1080p
// (the chord error of the default torus is under 1e-3 of its major radius).
#include <cmath>

#include <filesystem>

#include "geometry/shape_geometry.hpp"
#include "geometry/stop.hpp"

namespace quatray {

namespace {

constexpr int kDefaultAround = 128;
constexpr int kDefaultTorusAcross = 64;
constexpr int kDefaultArrowAround = 64;
constexpr float kTwoPi = 6.28318530717958647692f;

/// A point of a profile in the (radius, y) half-plane, with its normal there.
struct ProfilePoint {
  float r, y, nr, ny;
};

uint32_t add_vertex(TriangleMesh& m, glm::vec3 p, glm::vec3 n) {
  m.positions.push_back(p);
  m.normals.push_back(glm::normalize(n));
  return static_cast<uint32_t>(m.positions.size() - 1);
}

void add_triangle(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c) {
  if (m.positions[a] == m.positions[b] || m.positions[b] == m.positions[c] ||
      m.positions[a] == m.positions[c])
    return;  // degenerate where a profile touches the axis
  m.triangles.push_back({a, b, c});
}

/// Sweeps a profile once around +Y (a surface of revolution).
void add_lathe(TriangleMesh& m, const std::vector<ProfilePoint>& profile, int around) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (const ProfilePoint& p : profile) {
    throw_if_stopped();  // a ring at a time: a 4096 x 4096 torus takes most of a minute
    for (int k = 0; k <= around; ++k) {
      const float phi = kTwoPi * static_cast<float>(k % around) / static_cast<float>(around);
      const float c = std::cos(phi), s = std::sin(phi);
      add_vertex(m, {p.r * c, p.y, -p.r * s}, {p.nr * c, p.ny, -p.nr * s});
    }
  }
  const uint32_t ring = static_cast<uint32_t>(around + 1);
  for (uint32_t i = 0; i + 1 < profile.size(); ++i) {
    throw_if_stopped();
    for (uint32_t k = 0; k < static_cast<uint32_t>(around); ++k) {
      const uint32_t a = base + i * ring + k, b = a + 1, c = a + ring, d = c + 1;
      add_triangle(m, a, b, d);
      add_triangle(m, a, d, c);
    }
  }
}

/// A flat disc of radius r at height y facing +Y (up) or −Y.
void add_disc(TriangleMesh& m, float r, float y, bool up, int around) {
  add_lathe(m, {{0, y, 0, up ? 1.f : -1.f}, {r, y, 0, up ? 1.f : -1.f}}, around);
}

/// `bands` rings of quads along the height: one draws the same, more give a skin
/// vertices to bend and twist.
TriangleMesh cylinder(float radius, float height, int around, int bands) {
  TriangleMesh m;
  const float h = height / 2;
  std::vector<ProfilePoint> side;
  for (int i = 0; i < bands; ++i)
    side.push_back({radius, -h + height * static_cast<float>(i) / static_cast<float>(bands), 1, 0});
  side.push_back({radius, h, 1, 0});  // exactly: one band is the cylinder it always was
  add_lathe(m, side, around);
  add_disc(m, radius, h, true, around);
  add_disc(m, radius, -h, false, around);
  return m;
}

/// A cone from a base disc at y0 to its apex at y1.
void add_cone(TriangleMesh& m, float radius, float y0, float y1, int around) {
  const glm::vec2 n = glm::normalize(glm::vec2(y1 - y0, radius));
  add_lathe(m, {{radius, y0, n.x, n.y}, {0, y1, n.x, n.y}}, around);
  add_disc(m, radius, y0, false, around);
}

TriangleMesh torus(float major, float minor, int around, int across) {
  std::vector<ProfilePoint> circle;
  for (int j = 0; j <= across; ++j) {
    const float theta = kTwoPi * static_cast<float>(j % across) / static_cast<float>(across);
    const float c = std::cos(theta), s = std::sin(theta);
    circle.push_back({major + minor * c, minor * s, c, s});
  }
  TriangleMesh m;
  add_lathe(m, circle, around);
  return m;
}

TriangleMesh box(glm::vec3 size) {
  TriangleMesh m;
  const glm::vec3 h = size * 0.5f;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.f, 1.f}) {
      glm::vec3 n(0), u(0), v(0);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, v);  // keep u × v = n, counter-clockwise seen from outside
      const glm::vec3 c = n * h;
      const glm::vec3 du = u * h, dv = v * h;
      const uint32_t a = add_vertex(m, c - du - dv, n), b = add_vertex(m, c + du - dv, n),
                     d = add_vertex(m, c + du + dv, n), e = add_vertex(m, c - du + dv, n);
      add_triangle(m, a, b, d);
      add_triangle(m, a, d, e);
    }
  }
  return m;
}

TriangleMesh plane(float size_x, float size_z) {
  TriangleMesh m;
  const float x = size_x / 2, z = size_z / 2;
  const glm::vec3 up(0, 1, 0);
  const uint32_t a = add_vertex(m, {-x, 0, z}, up), b = add_vertex(m, {x, 0, z}, up),
                 c = add_vertex(m, {x, 0, -z}, up), d = add_vertex(m, {-x, 0, -z}, up);
  add_triangle(m, a, b, c);
  add_triangle(m, a, c, d);
  return m;
}

/// An arrow along +Y from the origin: a shaft and a conical head whose size follows the
/// shaft's radius, so arrows of different lengths look alike.
TriangleMesh arrow(float length, float radius, int around) {
  const float head_length = std::min(0.3f * length, 6.0f * radius);
  const float head_radius = 2.5f * radius;
  const float shaft_top = length - head_length;
  TriangleMesh m;
  add_lathe(m, {{radius, 0, 1, 0}, {radius, shaft_top, 1, 0}}, around);
  add_disc(m, radius, 0, false, around);
  add_cone(m, head_radius, shaft_top, length, around);
  return m;
}

TriangleMesh rotated(TriangleMesh m, const Quat& q) {
  const glm::quat qf(q);
  for (auto& p : m.positions) p = qf * p;
  for (auto& n : m.normals) n = qf * n;
  return m;
}

ShapeGeometry axes(float length, float radius, int around) {
  const TriangleMesh y = arrow(length, radius, around);
  ShapeGeometry g;
  const Quat to_x = quat_from_axis_angle({0, 0, 1}, -kPi / 2);
  const Quat to_z = quat_from_axis_angle({1, 0, 0}, kPi / 2);
  for (const auto& [mesh, color] :
       {std::pair{rotated(y, to_x), Color(0.85, 0.1, 0.1)}, std::pair{y, Color(0.1, 0.75, 0.1)},
        std::pair{rotated(y, to_z), Color(0.1, 0.25, 0.9)}}) {
    ShapePart& part = g.parts.emplace_back();
    part.mesh = mesh;
    part.fixed_color = color;
  }
  return g;
}

float or_default(double value, double fallback) {
  return static_cast<float>(value > 0 ? value : fallback);
}

/// Flat faces shade with their geometric normal: no per-vertex normals to interpolate.
TriangleMesh flat(TriangleMesh mesh) {
  mesh.normals.clear();
  return mesh;
}

ShapeGeometry single(TriangleMesh mesh) {
  ShapeGeometry g;
  g.parts.emplace_back().mesh = std::move(mesh);
  return g;
}

}  // namespace

TriangleMesh sphere_mesh(float radius, int around, int across) {
  std::vector<ProfilePoint> meridian;
  for (int j = 0; j <= across; ++j) {
    const double theta = kPi * (static_cast<double>(j) / across - 0.5);
    // Exactly on the axis at the poles, so add_triangle drops the polar slivers.
    const bool pole = j == 0 || j == across;
    const float c = pole ? 0.0f : static_cast<float>(std::cos(theta));
    const float s = pole ? (j == 0 ? -1.0f : 1.0f) : static_cast<float>(std::sin(theta));
    meridian.push_back({radius * c, radius * s, c, s});
  }
  TriangleMesh m;
  add_lathe(m, meridian, around);
  return m;
}

namespace {
std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

ShapeGeometry mesh_from_file(const ShapeDesc& s) {
  const std::string ext = lowercase_extension(s.file);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(s.file, s.gltf_mesh, s.gltf_skinned);
  return single(ext == ".ply"   ? load_ply(s.file)
                : ext == ".stl" ? load_stl(s.file)
                                : load_obj(s.file));
}
}  // namespace

ShapeGeometry build_shape(const ShapeDesc& s) {
  const int around = s.segments[0] > 0 ? s.segments[0] : kDefaultAround;
  switch (s.type) {
    case ShapeType::Sphere: {
      ShapeGeometry g;
      ShapePart& sphere = g.parts.emplace_back();
      sphere.kind = ShapePart::Kind::Sphere;
      sphere.sphere_radius = or_default(s.radius, 1.0);
      return g;
    }
    case ShapeType::Box:
      return single(flat(box(s.size.x > 0 ? glm::vec3(s.size) : glm::vec3(1.0f))));
    case ShapeType::Cylinder:
      return single(cylinder(or_default(s.radius, 0.5), or_default(s.height, 1.0), around,
                             s.segments[1] > 0 ? s.segments[1] : 1));
    case ShapeType::Cone: {
      TriangleMesh m;
      const float h = or_default(s.height, 1.0);
      add_cone(m, or_default(s.radius, 0.5), -h / 2, h / 2, around);
      return single(std::move(m));
    }
    case ShapeType::Torus:
      return single(torus(or_default(s.major, 1.0), or_default(s.minor, 0.25), around,
                          s.segments[1] > 0 ? s.segments[1] : kDefaultTorusAcross));
    case ShapeType::Plane:
      return single(flat(plane(or_default(s.size.x, 10.0), or_default(s.size.z, 10.0))));
    case ShapeType::Arrow:
      return single(arrow(or_default(s.length, 1.0), or_default(s.radius, 0.04),
                          s.segments[0] > 0 ? s.segments[0] : kDefaultArrowAround));
    case ShapeType::Axes:
      return axes(or_default(s.length, 1.0), or_default(s.radius, 0.04),
                  s.segments[0] > 0 ? s.segments[0] : kDefaultArrowAround);
    case ShapeType::Mesh:
      return mesh_from_file(s);
  }
  throw GeometryError("unknown shape type");
}

}  // namespace quatray
