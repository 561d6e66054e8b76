#pragma once
// Running the quatray binary from tests.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "test_support.hpp"

namespace quatray::test {

struct Run {
  int status;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The binary under test: QUATRAY_TEST_BINARY, when set, stands in for the one built
/// here (to see a test fail against an older build).
inline std::string quatray_binary() {
  const char* other = std::getenv("QUATRAY_TEST_BINARY");
  return other && *other ? other : QUATRAY_BINARY;
}

/// Runs quatray with `args`; `environment` ("NAME=value ...") is set for it alone.
inline Run quatray_cli(const std::string& args, const TempDir& dir,
                       const std::string& environment = "") {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = (environment.empty() ? "" : "env " + environment + " ") +
                              quatray_binary() + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

/// A bar spinning 90° a second about z, at 4 fps, 24x16 pixels: the animation the
/// CLI tests render (4 frames a second of `seconds`).
inline std::string spinner_scene(int seconds) {
  return "animation: {duration: " + std::to_string(seconds) +
         ", fps: 4}\n"
         "output: {width: 24, height: 16, samples: 2}\n"
         "camera: {position: [0, 0, 6]}\n"
         "nodes:\n"
         "  - {name: bar, shape: box, scale: [2, 0.3, 0.3], animate: {spin: {axis: [0, 0, 1], "
         "speed: 90}}}\n";
}

}  // namespace quatray::test
