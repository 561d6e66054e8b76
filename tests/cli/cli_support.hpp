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

/// Runs the shell commands `inside` where `mount` is a small tmpfs they mount themselves
/// (in a user and mount namespace, or as root with an unmount after): a full disk.
/// False when no tmpfs can be mounted here (no user namespaces, not root).
inline bool run_with_tmpfs(const TempDir& dir, const std::string& mount,
                           const std::string& inside) {
  const std::string script =
      dir.write("full.sh", "unshare -rm sh -c '" + inside +
                               "' 2>/dev/null || { [ \"$(id -u)\" = 0 ] && sh -c '" + inside +
                               "; umount " + mount + "'; }\n");
  std::system(("bash " + script).c_str());
  return std::filesystem::exists(dir.file("status"));
}

/// A bash fragment that waits until process $pid has used `seconds` of CPU (read from
/// /proc; where /proc cannot be read, as in a bare chroot, that many seconds of wall time):
/// a signal sent after it lands well past start-up, whatever the machine's load.
inline std::string wait_for_cpu_seconds(int seconds) {
  return "ticks=$(getconf CLK_TCK)\n"
         "for i in $(seq 1 6000); do\n"
         "  read -r -a stat < /proc/$pid/stat 2>/dev/null || { sleep " +
         std::to_string(seconds) +
         "; break; }\n"
         "  [ $(( (stat[13] + stat[14]) / ticks )) -ge " +
         std::to_string(seconds) +
         " ] && break\n"
         "  sleep 0.01\ndone\n";
}

}  // namespace quatray::test
