// quatray: parses the command line and runs the subcommand it names, turning what the
// command throws into stderr messages and an exit status.
#include <tbb/global_control.h>

#include <iostream>
#include <map>
#include <memory>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "geometry/stop.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

/// 2 for scene and usage errors, 1 for render and I/O failures, 128 + the signal for a
/// clean stop.
int exit_status_of(int (*command)(const Options&), const Options& options) {
  try {
    return command(options);
  } catch (const Interrupted&) {  // a render between tiles, or a build
    std::cerr << stop_message();
    return 128 + (interrupt_signal() ? interrupt_signal() : 2);
  } catch (const UsageError& e) {
    std::cerr << "quatray: error: " << e.message << '\n';
    return kExitUsage;
  } catch (const SceneError& e) {
    for (const auto& line : e.messages) std::cerr << line << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "quatray: error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace

}  // namespace quatray

int main(int argc, char** argv) {
  using namespace quatray;
  const std::map<std::string, int (*)(const Options&)> commands = {
      {"render", run_render},   {"animate", run_animate}, {"assemble", run_assemble},
      {"explain", run_explain}, {"export", run_export},   {"compare", run_compare},
      {"check", run_check},     {"serve", run_serve}};
  Options options;
  if (auto stop = parse_options(argc, argv, options)) return *stop;
  // --threads limits TBB, and so Embree and the renderer, while the command runs.
  std::unique_ptr<tbb::global_control> limit;
  if (options.threads)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(*options.threads));
  return exit_status_of(commands.at(options.command), options);
}
