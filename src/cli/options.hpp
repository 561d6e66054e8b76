#pragma once
// The command line: subcommands and their options, parsed into one struct.
// Exit status: 0 success, 1 render or I/O failure, 2 usage or scene error.

#include <optional>
#include <string>

namespace quatray {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

enum class Command { None, Render, Explain };

struct Options {
  Command command = Command::None;
  std::string scene;
  std::string output;  ///< empty: the scene's output.file, else out/<name>.png
  std::optional<int> width, height, samples, max_depth, threads;
  std::optional<bool> alpha;
  double time = 0.0;  ///< seconds
  std::string isa;    ///< force an Embree code path: sse2, sse4.2, avx, avx2, avx512
};

/// Parses argv. Returns an exit code when the program should stop at once (after
/// --help, --version or a usage error, whose message is already printed).
std::optional<int> parse_options(int argc, char** argv, Options& options);

}  // namespace quatray
