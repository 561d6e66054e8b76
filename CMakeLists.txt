cmake_minimum_required(VERSION 3.25)
project(quatray VERSION 0.1.0 DESCRIPTION "Quaternion rotations, ray traced" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Pixels must not depend on how the project was configured: no -march=native,
# no -ffast-math, and no contraction of a*b+c into FMA (GCC contracts by default).
# -fno-math-errno changes no value: sqrt just stops branching to libm to set errno.
# -fno-trapping-math changes none either (nothing here reads floating-point exception
# flags): it lets GCC turn a lane loop's `c ? x : y` into a select and vectorise it.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno -fno-trapping-math)

option(QUATRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATRAY_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(QUATRAY_FUZZ)
  # Coverage for libFuzzer in every object of ours, plus the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(QUATRAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
# pangoft2 + fontconfig: labels ask which face fontconfig picked, to refuse faked ones.
pkg_check_modules(PANGOFT2 REQUIRED IMPORTED_TARGET pangoft2 fontconfig)
# OpenImageIO through its pkg-config file, not its CMake config: Debian's
# OpenImageIOTargets.cmake imports the programs of openimageio-tools (iconvert, idiff...)
# and aborts when that package is absent, and lists /usr/include/opencv4 even when OpenCV
# is not installed. We link the library only; OpenImageIO.pc says just that.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
find_package(GIF REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # PNG files are deflated in parallel pieces (image/png_file.cpp)
find_package(TinyGLTF REQUIRED)
# serve's HTTP server. Debian builds cpp-httplib as a library (libcpp-httplib.so.0.11,
# with OpenSSL, zlib and brotli); its .pc file gives the defines that match that build.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)
find_package(Threads REQUIRED)
include(cmake/python.cmake)  # decides QUATRAY_PYTHON_MODULE, before the libraries exist
add_subdirectory(src)

include(CTest)
if(QUATRAY_PYTHON_MODULE)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(QUATRAY_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/install.cmake)
