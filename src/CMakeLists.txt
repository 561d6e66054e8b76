# One static library per stage; each links only the stages upstream of it, so an
# include that points the wrong way fails to link.
add_library(quatray_math STATIC math/rotation.cpp math/transform.cpp math/interpolation.cpp
  math/expression.cpp)
target_include_directories(quatray_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatray_math PUBLIC glm::glm)

add_library(quatray_scene STATIC
  scene/diagnostics.cpp scene/machine.cpp scene/scatter.cpp scene/copies.cpp scene/pose.cpp
  scene/parameters.cpp scene/moment.cpp scene/skin_weights.cpp scene/node_report.cpp
  scene/label_template.cpp scene/label_text.cpp)
target_link_libraries(quatray_scene PUBLIC quatray_math)

# Reading files into the scene description (load/loader.hpp has the map of its stages).
add_library(quatray_load STATIC
  load/yaml_events.cpp load/value_reader.cpp
  load/load_settings.cpp load/load_library.cpp load/load_nodes.cpp load/load_rotation.cpp
  load/load_motion.cpp
  load/load_many.cpp load/load_labels.cpp load/load_import.cpp
  load/gltf_document.cpp load/gltf_accessors.cpp load/gltf_skin.cpp load/gltf_json_integers.cpp
  load/model_scene.cpp load/input_file.cpp load/instances_csv.cpp
  load/load_params.cpp load/includes.cpp load/loader.cpp load/load_skin.cpp)
target_link_libraries(quatray_load PUBLIC quatray_scene TinyGLTF::TinyGLTF PRIVATE PkgConfig::YAML)

add_library(quatray_geometry STATIC geometry/tessellate.cpp geometry/mesh_file.cpp
  geometry/gltf_mesh.cpp geometry/ply_stl.cpp geometry/stop.cpp geometry/scene_shape.cpp
  geometry/world_mesh.cpp geometry/mesh_writer.cpp geometry/skinning.cpp geometry/skinned_shape.cpp)
target_link_libraries(quatray_geometry PUBLIC quatray_load PRIVATE tinyobjloader::tinyobjloader TBB::tbb)

add_library(quatray_accel STATIC accel/device.cpp accel/prototypes.cpp accel/prototype_cache.cpp
  accel/instances.cpp accel/motion.cpp)
target_link_libraries(quatray_accel PUBLIC quatray_geometry embree)

add_library(quatray_render STATIC render/camera.cpp render/sampler.cpp render/tracer.cpp
  render/shading.cpp render/renderer.cpp render/pick.cpp)
target_link_libraries(quatray_render PUBLIC quatray_accel TBB::tbb)

add_library(quatray_overlay STATIC overlay/labels.cpp overlay/vector_page.cpp overlay/label_check.cpp
  overlay/pango_text.cpp overlay/text_colors.cpp)
target_link_libraries(quatray_overlay PUBLIC quatray_render PRIVATE PkgConfig::PANGOCAIRO
  PkgConfig::PANGOFT2)

add_library(quatray_image STATIC image/image_file.cpp image/png_file.cpp image/palette.cpp
  image/gif_writer.cpp image/frame_writer.cpp image/compare.cpp image/video_writer.cpp
  image/oiio_loader.cpp image/output_file.cpp)
target_link_libraries(quatray_image PUBLIC quatray_render PRIVATE GIF::GIF PNG::PNG ZLIB::ZLIB TBB::tbb
  ${CMAKE_DL_LIBS})

# OpenImageIO in a module of its own, loaded only by the commands that need it (formats
# other than PNG, image comparison): linked into the program it cost every run 0.25 s
# and 120 MiB (image/oiio_module.hpp). Built beside the quatray program, where it is found.
if(QUATRAY_SANITIZE OR QUATRAY_FUZZ)
  # Under the sanitizers it is linked in instead: GCC 12's LeakSanitizer crashes at exit
  # in a process that dlopen()ed libraries with thread-local storage (while it walks the
  # thread's DTV, which glibc resized), so a dlopen()ed OpenImageIO fails every test.
  add_library(quatray_oiio STATIC image/oiio_module.cpp)
  target_link_libraries(quatray_oiio PUBLIC PkgConfig::OIIO glm::glm)
  target_link_libraries(quatray_image PRIVATE quatray_oiio)
  target_compile_definitions(quatray_image PRIVATE QUATRAY_OIIO_LINKED)
else()
  add_library(quatray_oiio MODULE image/oiio_module.cpp)
  target_link_libraries(quatray_oiio PRIVATE PkgConfig::OIIO glm::glm)
  set_target_properties(quatray_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  add_dependencies(quatray_image quatray_oiio)
  target_compile_definitions(quatray_image PRIVATE
    QUATRAY_OIIO_MODULE_PATH="$<TARGET_FILE:quatray_oiio>")
endif()
target_include_directories(quatray_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# serve's HTTP side: routes, queries, file watching, the page compiled in (serve/server.hpp).
file(GLOB ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/ui/*)
list(SORT ui_sources)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/ui_files.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/serve/ui
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/ui_files.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${ui_sources} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Compiling the explorer page in")
add_library(quatray_serve STATIC serve/query.cpp serve/watch.cpp serve/server.cpp serve/peer.cpp
  serve/render_queue.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/ui_files.cpp)
target_include_directories(quatray_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatray_serve PRIVATE PkgConfig::HTTPLIB Threads::Threads)

# What every front end calls (the command line, serve, the Python module), so that each
# makes the same pixels and numbers (app/moment.hpp).
add_library(quatray_app STATIC app/moment.cpp app/kept_scene.cpp app/explain_json.cpp
  app/json_text.cpp)
target_link_libraries(quatray_app PUBLIC quatray_image quatray_overlay)

add_library(quatray_cli STATIC cli/options.cpp cli/render_setup.cpp cli/frame_plan.cpp cli/animation_plan.cpp
  cli/assemble_command.cpp
  cli/render_command.cpp cli/animate_command.cpp cli/explain_command.cpp
  cli/progress.cpp cli/compare_command.cpp cli/check_command.cpp cli/export_command.cpp
  cli/interrupt.cpp cli/version.cpp cli/serve_command.cpp cli/served_scene.cpp)
target_link_libraries(quatray_cli PUBLIC quatray_app quatray_serve CLI11::CLI11
  PRIVATE embree TBB::tbb PkgConfig::YAML PkgConfig::PANGOCAIRO)
target_compile_definitions(quatray_cli PRIVATE QUATRAY_VERSION="${PROJECT_VERSION}")
# The commit `--version` names, refreshed at every build (cmake/git_commit.cmake).
add_custom_target(quatray_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/quatray_git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/quatray_git_commit.hpp)
add_dependencies(quatray_cli quatray_git_commit)
target_include_directories(quatray_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(quatray cli/main.cpp)
target_link_libraries(quatray PRIVATE quatray_cli)

# The program again with the renderer's lane loops in their baseline copy only
# (render/wide_lanes.hpp), for the test that both copies make the same pixels. The
# renderer's objects are linked in directly, so the library's are never pulled in.
if(NOT QUATRAY_SANITIZE AND NOT QUATRAY_FUZZ)
  add_executable(quatray_baseline cli/main.cpp render/camera.cpp render/sampler.cpp
    render/tracer.cpp render/shading.cpp render/renderer.cpp)
  target_compile_definitions(quatray_baseline PRIVATE QUATRAY_NO_WIDE_LANES)
  target_link_libraries(quatray_baseline PRIVATE quatray_cli)
endif()
