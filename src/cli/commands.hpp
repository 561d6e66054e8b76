#pragma once
// One function per subcommand; each returns the process exit status.

#include <functional>
#include <string>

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
/// 0 same (or only warnings), 1 different, 2 unreadable.
int exit_status_for(Verdict verdict);
const char* verdict_word(Verdict verdict);

}  // namespace quatray
