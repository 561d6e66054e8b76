#include <map>

#include "cli/commands.hpp"
#include "cli/render_setup.hpp"

int main(int argc, char** argv) {
  using namespace quatray;
  const std::map<std::string, int (*)(const Options&)> commands = {
      {"render", run_render},   {"animate", run_animate}, {"assemble", run_assemble},
      {"explain", run_explain}, {"export", run_export},   {"compare", run_compare},
      {"check", run_check},     {"serve", run_serve}};
  Options options;
  if (auto stop = parse_options(argc, argv, options)) return *stop;
  const auto limit = thread_limit(options);  // --threads, for the whole command
  const auto run = commands.at(options.command);
  return exit_status_of([&] { return run(options); });
}
