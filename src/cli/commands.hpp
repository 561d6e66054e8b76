#pragma once
// One function per subcommand; each returns the process exit status, and main
// (cli/main.cpp) turns what it throws into messages.

#include "cli/options.hpp"
#include "image/compare.hpp"
#include "scene/scene.hpp"

namespace quatray {

int run_render(const Options& options);
int run_explain(const Options& options);
int run_animate(const Options& options);
int run_assemble(const Options& options);
int run_compare(const Options& options);
int run_check(const Options& options);
int run_export(const Options& options);
int run_serve(const Options& options);

/// Thresholds: the command line, then the scene's `check` block, then the defaults.
CompareThresholds thresholds_for(const Options& options, const CheckSettings* scene);

}  // namespace quatray
