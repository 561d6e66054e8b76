// Reading the named libraries a scene draws on: materials and shape prototypes.
#include <algorithm>
#include <cstdio>

#include "load/gltf_document.hpp"
#include "load/loader_context.hpp"
#include "scene/machine.hpp"

namespace quatray::loading {

namespace {

void read_material(Context& cx, Material& m) {
  const std::string where = "material " + in_quotes(m.name);
  const std::vector<std::string> keys = {"color",   "emission", "diffuse", "specular", "shininess",
                                         "reflect", "pattern",  "color2",  "scale"};
  cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in " + where;
    if (key == "color") {
      if (auto v = cx.in.color(what)) m.color = *v;
    } else if (key == "emission") {
      if (auto v = cx.in.color(what)) m.emission = *v;
    } else if (key == "color2") {
      if (auto v = cx.in.color(what)) m.color2 = *v;
    } else if (key == "diffuse") {
      if (auto v = cx.in.non_negative(what)) m.diffuse = *v;
    } else if (key == "specular") {
      if (auto v = cx.in.non_negative(what)) m.specular = *v;
    } else if (key == "shininess") {
      if (auto v = cx.in.positive(what)) m.shininess = *v;
    } else if (key == "reflect") {
      const SourceLoc at = cx.in.loc();
      if (auto v = cx.in.number(what)) {
        if (*v >= 0 && *v <= 1)
          m.reflect = *v;
        else
          cx.diag.error(at, what + " must be between 0 and 1");
      }
    } else if (key == "pattern") {
      if (auto v = cx.in.choice<Pattern>(what, {{"none", Pattern::None},
                                                {"checker", Pattern::Checker},
                                                {"stripes", Pattern::Stripes}}))
        m.pattern = *v;
    } else if (key == "scale") {
      if (auto v = cx.in.positive(what)) m.pattern_scale = *v;
    } else {
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
}

/// The built-in shape types, in ShapeType's order, each with the size keys it takes
/// besides "type".
struct ShapeTypeInfo {
  ShapeType type;
  const char* name;
  std::vector<std::string> keys;
};
const ShapeTypeInfo kShapeTypes[] = {
    // segments: for export, which writes spheres as meshes
    {ShapeType::Sphere, "sphere", {"radius", "segments"}},
    {ShapeType::Box, "box", {"size"}},
    {ShapeType::Cylinder, "cylinder", {"radius", "height", "segments"}},
    {ShapeType::Cone, "cone", {"radius", "height", "segments"}},
    {ShapeType::Torus, "torus", {"major", "minor", "segments"}},
    {ShapeType::Plane, "plane", {"size"}},
    {ShapeType::Arrow, "arrow", {"length", "radius", "segments"}},
    {ShapeType::Axes, "axes", {"length", "radius", "segments"}},
    {ShapeType::Mesh, "mesh", {"file"}},
};

std::optional<ShapeType> find_type(Context& cx, const std::string& what) {
  std::vector<std::pair<std::string, ShapeType>> types;
  for (const auto& t : kShapeTypes) types.emplace_back(t.name, t.type);
  return cx.in.choice(what, types);
}

void read_segments(Context& cx, ShapeDesc& s, const std::string& what) {
  if (!cx.in.at_sequence()) {
    if (auto v = cx.in.integer(what, 3, 4096)) s.segments = {*v, 0};
    return;
  }
  std::size_t count = 0;
  cx.in.sequence(what, [&](std::size_t i) {
    auto v = cx.in.integer(Phrase(what).element(i), 3, 4096);
    if (v && i < 2) s.segments[i] = *v;
    count = i + 1;
  });
  if (count < 1 || count > 2) cx.diag.error(s.loc, what + " must be [around] or [around, across]");
}

void read_size(Context& cx, ShapeDesc& s, const std::string& what) {
  const SourceLoc at = cx.in.loc();
  if (!cx.in.at_sequence()) {
    if (auto v = cx.in.positive(what)) s.size = Vec3(*v);
    return;
  }
  const std::size_t count = s.type == ShapeType::Plane ? 2 : 3;
  auto v = cx.in.numbers(what, count);
  if (!v) return;
  for (double x : *v)
    if (!(x > 0)) cx.diag.error(at, what + " must have sizes greater than 0");
  s.size = count == 2 ? Vec3((*v)[0], 0.0, (*v)[1]) : Vec3((*v)[0], (*v)[1], (*v)[2]);
}

void read_shape_key(Context& cx, ShapeDesc& s, const std::string& key, const std::string& where) {
  const std::string what = in_quotes(key) + " in " + where;
  if (key == "radius") {
    if (auto v = cx.in.positive(what)) s.radius = *v;
  } else if (key == "height") {
    if (auto v = cx.in.positive(what)) s.height = *v;
  } else if (key == "major") {
    if (auto v = cx.in.positive(what)) s.major = *v;
  } else if (key == "minor") {
    if (auto v = cx.in.positive(what)) s.minor = *v;
  } else if (key == "length") {
    if (auto v = cx.in.positive(what)) s.length = *v;
  } else if (key == "size") {
    read_size(cx, s, what);
  } else if (key == "segments") {
    s.segments_loc = cx.in.loc();
    read_segments(cx, s, what);
  } else if (key == "file") {
    s.file_loc = cx.in.loc();
    if (auto v = cx.in.string(what)) {
      s.file = *v;
      if (v->empty()) s.file_loc = SourceLoc{};  // names no file: "needs a file" says so
    }
  }
}

void check_mesh_file(Context& cx, ShapeDesc& s, const std::string& where) {
  if (s.file.empty()) {
    if (s.file_loc.line == 0)  // else given but bad, and reported
      cx.diag.error(s.loc, where + " of type mesh needs a " + in_quotes("file"));
    return;
  }
  const auto path = readable_path(cx, s.file, s.file_loc, "mesh file", where);
  if (!path) return;
  s.file = *path;
  cx.scene.input_files.push_back(s.file);
  // A glTF file's buffers are more files the scene reads: opened once here, where the
  // scene's read access is known (geometry/ opens it again to build the mesh).
  if (gltf::is_gltf_path(s.file)) try {
      const gltf::Document doc(s.file, cx.access);
    } catch (const gltf::GltfError& e) {
      cx.diag.error(s.file_loc,
                    "mesh file " + in_quotes(s.file) + " of " + where + ": " + e.problem);
    }
}

void read_shape(Context& cx, ShapeDesc& s) {
  const std::string where = "shape " + in_quotes(s.name);
  // "type" may come after the sizes, so keys are checked against the type afterwards.
  struct Seen {
    std::string key;
    SourceLoc loc;
  };
  std::vector<Seen> seen;
  bool has_type = false, type_given = false;  // given, even when bad: one error, not two
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    if (key == "type") {
      type_given = true;
      if (auto t = find_type(cx, in_quotes("type") + " in " + where)) s.type = *t, has_type = true;
      return;
    }
    static const std::vector<std::string> all = {"radius", "size",   "height",   "major",
                                                 "minor",  "length", "segments", "file"};
    if (std::find(all.begin(), all.end(), key) == all.end()) {
      std::vector<std::string> known = all;
      known.push_back("type");
      cx.in.unknown_key(key, loc, where, known);
      return;
    }
    seen.push_back({key, loc});
    read_shape_key(cx, s, key, where);
  });
  if (!ok) return;
  if (!has_type) {
    if (!type_given) cx.diag.error(s.loc, where + " needs a " + in_quotes("type"));
    return;
  }
  const ShapeTypeInfo& type = kShapeTypes[static_cast<int>(s.type)];
  for (const auto& k : seen) {
    if (std::find(type.keys.begin(), type.keys.end(), k.key) == type.keys.end()) {
      std::string list;
      for (const auto& a : type.keys) list += (list.empty() ? "" : ", ") + a;
      cx.diag.error(k.loc, "key " + in_quotes(k.key) + " does not apply to " + where + " (a " +
                               type.name + " takes " + list + ")");
    }
  }
  if (s.type == ShapeType::Mesh) check_mesh_file(cx, s, where);
  if (const std::string problem = tessellation_memory_problem(tessellation_bytes(s));
      !problem.empty())
    cx.diag.error(s.segments_loc, in_quotes("segments") + " in " + where + problem);
}

}  // namespace

double tessellation_bytes(const ShapeDesc& s, bool sphere_as_mesh) {
  // Triangles the tessellation makes (geometry/tessellate.cpp), over-counted a little.
  const double around = s.segments[0] > 0 ? s.segments[0] : 128;
  const double across = s.segments[1] > 0 ? s.segments[1] : 64;
  double triangles = 0;
  switch (s.type) {
    case ShapeType::Sphere:
      if (sphere_as_mesh) triangles = 2 * around * across;
      break;
    case ShapeType::Torus:
      triangles = 2 * around * across;
      break;
    case ShapeType::Cylinder:  // `across`: bands along the height (default 1)
      triangles = 2 * around * (s.segments[1] > 0 ? s.segments[1] : 1) + 2 * around;
      break;
    case ShapeType::Cone:
    case ShapeType::Arrow:
      triangles = 4 * around;
      break;
    case ShapeType::Axes:
      triangles = 12 * around;
      break;
    default:
      break;
  }
  // Measured: a torus of 4096 x 4096 segments (33.5 M triangles) peaks at 5.4 GB, with
  // its vertices, normals and Embree's BVH.
  constexpr double kBytesPerTriangle = 160;
  return triangles * kBytesPerTriangle;
}

std::string tessellation_memory_problem(double bytes) {
  const double spare = spare_memory();
  if (bytes <= spare) return "";
  char text[160];
  std::snprintf(text, sizeof text,
                " makes a mesh of about %.1f GiB, more than this machine can spare (%.1f GiB): "
                "use fewer segments",
                bytes / 1073741824.0, spare / 1073741824.0);
  return text;
}

void add_builtin_shapes(Scene& scene) {
  for (const auto& t : kShapeTypes) {
    if (t.type == ShapeType::Mesh) continue;
    ShapeDesc s;
    s.name = t.name;
    s.type = t.type;
    scene.shapes.push_back(s);
  }
}

namespace {
/// A library (materials, shapes): each entry read into a fresh item by read_item, which
/// then replaces the built-in of its name (a scene may redefine "default") or joins them.
template <typename T, typename ReadItem>
void read_library(Context& cx, const char* section, std::vector<T>& list, ReadItem read_item) {
  // The mapping refuses duplicate keys, so a name can only meet a built-in: searching
  // just those keeps a long mapping linear.
  const std::size_t builtins = list.size();
  cx.in.mapping(section, [&](const std::string& name, SourceLoc loc) {
    const auto end = list.begin() + static_cast<std::ptrdiff_t>(builtins);
    auto found = std::find_if(list.begin(), end, [&](const T& item) { return item.name == name; });
    T item;
    item.name = name;
    item.loc = loc;
    read_item(item);
    if (found != end)
      *found = std::move(item);
    else
      list.push_back(std::move(item));
  });
}
}  // namespace

void read_materials(Context& cx) {
  read_library(cx, "materials", cx.scene.materials, [&](Material& m) { read_material(cx, m); });
}

void read_shapes(Context& cx) {
  read_library(cx, "shapes", cx.scene.shapes, [&](ShapeDesc& s) {
    if (cx.diag.file() != cx.scene.source_path) s.defined_in = cx.diag.file();
    read_shape(cx, s);
  });
}

}  // namespace quatray::loading
