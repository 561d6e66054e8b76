# libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz,
# then fuzz/run.sh. The project's own code is built with coverage and ASan + UBSan;
# Debian's libraries are not instrumented, but a crash in them is still caught.
foreach(target fuzz_scene fuzz_gltf fuzz_mesh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE quatray_geometry)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
