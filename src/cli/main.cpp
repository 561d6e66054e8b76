#include "cli/commands.hpp"

int main(int argc, char** argv) {
  quatray::Options options;
  if (auto stop = quatray::parse_options(argc, argv, options)) return *stop;
  switch (options.command) {
    case quatray::Command::Render:
      return quatray::run_render(options);
    case quatray::Command::Animate:
      return quatray::run_animate(options);
    case quatray::Command::Assemble:
      return quatray::run_assemble(options);
    case quatray::Command::Compare:
      return quatray::run_compare(options);
    case quatray::Command::Check:
      return quatray::run_check(options);
    case quatray::Command::Serve:
      return quatray::run_serve(options);
    case quatray::Command::Explain:
      return quatray::run_explain(options);
    case quatray::Command::Export:
      return quatray::run_export(options);
    case quatray::Command::None:
      break;
  }
  return quatray::kExitUsage;
}
