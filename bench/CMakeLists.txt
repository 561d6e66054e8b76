add_executable(quatray_bench quatray_bench.cpp bench_scene.cpp bare_loop.cpp moment_bench.cpp
  skinning_bench.cpp label_bench.cpp model_bench.cpp)
target_link_libraries(quatray_bench PRIVATE quatray_image PkgConfig::YAML TBB::tbb)
target_compile_definitions(quatray_bench PRIVATE QUATRAY_BINARY="$<TARGET_FILE:quatray>")
add_dependencies(quatray_bench quatray)
