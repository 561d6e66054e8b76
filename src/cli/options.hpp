#pragma once
// The command line: subcommands and their options, parsed into one struct.
// Exit status: 0 success, 1 render or I/O failure, 2 usage or scene error.

#include <optional>
#include <string>
#include <vector>

namespace quatray {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

struct Options {
  std::string command;  ///< the subcommand given: "render", "animate", ...
  std::string scene;
  std::string output;  ///< render: the image; animate: the frame pattern; export: the mesh
  std::optional<int> width, height, samples, max_depth, threads;
  std::optional<bool> alpha;
  bool no_labels = false;      ///< leave the scene's labels off the image
  std::string labels_only;     ///< render: write the label layer alone to this .pdf/.svg
  std::optional<double> time;  ///< seconds (render, explain, export)
  std::optional<int> frame;    ///< render/explain the moment frame / fps
  std::string isa;             ///< force an Embree code path: sse2, sse4.2, avx, avx2, avx512
  std::vector<std::string> allow_paths;  ///< folders besides its own a scene may read
  std::vector<std::string> sets;         ///< --set NAME=VALUE, in order
  std::string animation;  ///< --animation NAME: the one a model file's quick look plays
  /// The labels' language (--lang); empty: the scene's output.lang, else each label's first.
  std::string lang;
  bool json = false;  ///< explain: one JSON object instead of the text layout
  // animate
  std::string frames;  ///< "A-B" or "A"
  std::optional<double> fps, duration;
  std::string shard;  ///< "I/N"
  bool skip_existing = false;
  std::string gif;
  // assemble
  std::string mp4;
  bool check_only = false;
  std::optional<int> shards;  ///< name the shard of each missing frame
  // compare and check
  std::vector<std::string> inputs;  ///< compare: the two images; check: scenes
  std::optional<double> fail, fail_percent, hard_fail, warn, warn_percent;
  std::string diff;  ///< compare: difference image to write
  std::string golden = "tests/golden";
  std::string check_out = "out/check";
  bool update = false;
  // serve
  int port = 8642;                 ///< 0: any free port (the URL printed names it)
  std::string host = "127.0.0.1";  ///< loopback unless asked
};

/// Parses argv. Returns an exit code when the program should stop at once (after
/// --help, --version or a usage error, whose message is already printed).
std::optional<int> parse_options(int argc, char** argv, Options& options);

}  // namespace quatray
