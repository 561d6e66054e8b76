// quatray export: the scene at one moment as one triangle mesh in world space (PLY or
// OBJ), for other programs: scene file → posed instances → world triangles → file.
#include <chrono>
#include <cstdio>
#include <optional>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/render_setup.hpp"
#include "geometry/mesh_writer.hpp"
#include "geometry/world_mesh.hpp"
#include "image/output_file.hpp"

namespace quatray {

namespace {

std::string comment_for(const Scene& scene, double t) {
  char at[48];
  std::snprintf(at, sizeof at, " at t = %.9g s", t);
  return "quatray export of " + scene.source_path + at;
}

}  // namespace

int run_export(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  // Before the scene is read: a wrong name is a slip of the user's, whatever the scene.
  const std::optional<MeshFormat> format = mesh_format_of(o.output);
  if (!format)
    throw UsageError{"cannot export to " + o.output +
                     ": the file name must end in .ply or .obj (the format)"};
  std::optional<StopAtOnce> preparing(std::in_place);  // until the file is opened
  const Scene scene = load_scene_or_model(o.scene, o);
  check_not_an_input(scene, o.output);
  check_folder_writable(o.output);
  const double t = time_for(scene, o);
  const WorldMesh mesh(scene, t);
  if (*format == MeshFormat::Ply && mesh.vertex_count() > kMaxPlyVertices)
    throw UsageError{"cannot export to " + o.output + ": " + std::to_string(mesh.vertex_count()) +
                     " vertices are more than a PLY file's int indices reach (" +
                     std::to_string(kMaxPlyVertices) + "); write .obj"};
  const std::string comment = comment_for(scene, t);
  check_free_space(o.output, minimum_file_bytes(mesh, *format, comment));
  preparing.reset();
  OutputFile file(o.output);
  write_mesh(mesh, *format, comment,
             [&](const char* data, std::size_t size) { file.write(data, size); });
  file.commit();
  std::fprintf(stderr, "quatray: wrote %s: %llu instances, %llu vertices, %llu triangles, %.2f s\n",
               o.output.c_str(), static_cast<unsigned long long>(mesh.instance_count()),
               static_cast<unsigned long long>(mesh.vertex_count()),
               static_cast<unsigned long long>(mesh.triangle_count()), seconds_since(start));
  return kExitOk;
}

}  // namespace quatray
