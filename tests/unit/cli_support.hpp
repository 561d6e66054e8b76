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

/// Runs quatray with `args`; `environment` ("NAME=value ...") is set for it alone.
inline Run quatray_cli(const std::string& args, const TempDir& dir,
                       const std::string& environment = "") {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = (environment.empty() ? "" : "env " + environment + " ") +
                              std::string(QUATRAY_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace quatray::test
