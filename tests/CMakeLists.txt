include(Catch)

# One binary, two folders: tests/unit holds the in-process tests, tests/cli those that
# run the quatray binary (its options, messages, exit codes, files written, serve over
# HTTP). One binary so that the README's and CI's commands and every CTest name stay.
add_executable(unit_tests
  unit/main.cpp
  unit/test_quaternion_algebra.cpp
  unit/test_rotation_forms.cpp
  unit/test_loader.cpp
  unit/test_loader_errors.cpp
  unit/test_params.cpp
  unit/test_includes.cpp
  unit/test_loader_hardening.cpp
  unit/test_render.cpp
  unit/test_shapes.cpp
  unit/test_many.cpp
  unit/test_motion_blur.cpp
  unit/test_interpolation.cpp
  unit/test_animation.cpp
  unit/test_frames.cpp
  unit/test_image_file.cpp
  unit/test_labels.cpp
  unit/test_label_colors.cpp
  unit/test_label_values.cpp
  unit/test_label_languages.cpp
  unit/test_lecture_captions.cpp
  unit/test_gltf.cpp
  unit/test_gltf_skin.cpp
  unit/test_yaml_events.cpp
  unit/test_expression.cpp
  unit/test_skin.cpp
  unit/test_render_queue.cpp
  unit/test_prototype_cache.cpp
  cli/test_slides.cpp
  cli/test_cli.cpp
  cli/test_cli_output.cpp
  cli/test_cli_animate.cpp
  cli/test_cli_assemble.cpp
  cli/test_cli_gltf.cpp
  cli/test_cli_messages.cpp
  cli/test_serve.cpp
  cli/test_serve_pick.cpp
  cli/test_serve_load.cpp
  cli/test_compare.cpp
  cli/test_explain.cpp
  cli/test_explain_copies.cpp
  cli/test_export.cpp
  cli/test_input_files.cpp
  cli/test_limits.cpp
  cli/test_runtime_limits.cpp
  cli/test_cli_labels.cpp
  cli/test_cli_label_values.cpp
  cli/test_cli_gltf_skin.cpp)
target_link_libraries(unit_tests PRIVATE quatray_cli Catch2::Catch2 GIF::GIF PNG::PNG
  ZLIB::ZLIB PkgConfig::OIIO)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit
                                             ${CMAKE_CURRENT_SOURCE_DIR}/cli)
if(QUATRAY_SANITIZE OR QUATRAY_FUZZ)
  target_compile_definitions(unit_tests PRIVATE QUATRAY_OIIO_LINKED)
endif()
target_compile_definitions(unit_tests PRIVATE
  QUATRAY_BINARY="$<TARGET_FILE:quatray>"
  QUATRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(unit_tests quatray)
catch_discover_tests(unit_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit)

# The golden suite: every scene the project ships, rendered small and compared with
# its reference in tests/golden (thresholds and how they were chosen: golden/README.md).
file(GLOB shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.yaml)
foreach(scene IN LISTS shipped_scenes)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME golden.${name}
           COMMAND quatray check ${scene} --golden ${PROJECT_SOURCE_DIR}/tests/golden
                   --out ${CMAKE_CURRENT_BINARY_DIR}/check/${name})
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endforeach()

# The lecture scenes (scenes/lectures) have theirs in tests/golden/lectures: some
# share a name with a scene above.
file(GLOB lecture_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/lectures/*.yaml)
foreach(scene IN LISTS lecture_scenes)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME golden.lectures.${name}
           COMMAND quatray check ${scene} --golden ${PROJECT_SOURCE_DIR}/tests/golden/lectures
                   --out ${CMAKE_CURRENT_BINARY_DIR}/check-lectures/${name})
  set_tests_properties(golden.lectures.${name} PROPERTIES LABELS golden)
  # The same figure in Ukrainian (--lang uk), 320 wide: under half the English
  # checks' pixels; what differs is the labels' text.
  add_test(NAME golden.lectures.uk.${name}
           COMMAND quatray check ${scene} --lang uk --width 320
                   --golden ${PROJECT_SOURCE_DIR}/tests/golden/lectures/uk
                   --out ${CMAKE_CURRENT_BINARY_DIR}/check-lectures-uk/${name})
  set_tests_properties(golden.lectures.uk.${name} PROPERTIES LABELS golden)
endforeach()

# The same goldens through Embree's other code paths (this machine picks AVX-512 by
# default; a user's may not): catches packet bugs that only narrower paths show, and
# keeps the measured ISA differences inside the thresholds.
foreach(isa avx2 sse4.2)
  add_test(NAME golden.isa.${isa}
           COMMAND quatray check --isa ${isa} --golden ${PROJECT_SOURCE_DIR}/tests/golden
                   --out ${CMAKE_CURRENT_BINARY_DIR}/check-${isa}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden.isa.${isa} PROPERTIES LABELS "golden;isa")
  add_test(NAME golden.lectures.isa.${isa}
           COMMAND quatray check --isa ${isa} ${lecture_scenes}
                   --golden ${PROJECT_SOURCE_DIR}/tests/golden/lectures
                   --out ${CMAKE_CURRENT_BINARY_DIR}/check-lectures-${isa})
  set_tests_properties(golden.lectures.isa.${isa} PROPERTIES LABELS "golden;isa")
endforeach()

# The unit tests once more through Embree's SSE4.2 path (packets, motion blur, CLI).
add_test(NAME unit_tests.isa.sse4.2 COMMAND unit_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(unit_tests.isa.sse4.2 PROPERTIES LABELS isa
                     ENVIRONMENT "QUATRAY_EMBREE_CONFIG=isa=sse4.2")

# The render farm on a real single-node Slurm cluster (root, slurm-wlm, munge, ffmpeg:
# scripts/install-deps.sh --tests). Serial: its timing (a task cancelled mid-way)
# should not compete with other tests for the two cores.
add_test(NAME farm.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_farm_test.sh $<TARGET_FILE:quatray>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(farm.slurm PROPERTIES LABELS slurm RUN_SERIAL TRUE SKIP_RETURN_CODE 77
  TIMEOUT 900)

# Both copies of the renderer's lane loops (src/render/wide_lanes.hpp) make the same
# pixels: quatray against quatray_baseline, byte for byte.
if(TARGET quatray_baseline)
  add_test(NAME pixels.wide_lanes_same
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pixels/same_pixels_test.sh $<TARGET_FILE:quatray>
            $<TARGET_FILE:quatray_baseline> ${PROJECT_SOURCE_DIR})
endif()

# quatray installed into a temporary prefix works with the build tree out of reach.
add_test(NAME install.prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
                                      ${PROJECT_BINARY_DIR})
set_tests_properties(install.prefix PROPERTIES LABELS install SKIP_RETURN_CODE 77)
add_test(NAME install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh
                                   ${PROJECT_BINARY_DIR})
set_tests_properties(install.deb PROPERTIES LABELS install SKIP_RETURN_CODE 77)

# The explorer page in headless Chromium, driven over WebDriver by Python's standard
# library: skipped (with a message) where chromium, chromium-driver or python3 is missing.
# Screenshots go to out/serve-test/.
add_test(NAME browser.explorer
  COMMAND bash -c "command -v python3 >/dev/null || { echo 'browser.explorer: skipped: no python3'; exit 77; }; exec python3 \"$@\""
          explorer_test ${CMAKE_CURRENT_SOURCE_DIR}/browser/explorer_test.py $<TARGET_FILE:quatray>
          ${CMAKE_CURRENT_SOURCE_DIR}/browser/explorer.yaml ${PROJECT_SOURCE_DIR}/out/serve-test)
set_tests_properties(browser.explorer PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
