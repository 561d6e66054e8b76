#pragma once
// One function per subcommand; each returns the process exit status.

#include "cli/options.hpp"

namespace quatray {

int run_render(const Options& options);
int run_explain(const Options& options);
int run_animate(const Options& options);

}  // namespace quatray
