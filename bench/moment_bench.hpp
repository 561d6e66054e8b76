#pragma once
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray::bench {

/// The scene at `path`, or nothing after printing its messages to stderr.
std::optional<Scene> load_or_report(const std::string& path);

/// Prints, for each scene file, the time to evaluate it at one moment (bench --moment).
int run_moments(const std::vector<std::string>& scenes);

}  // namespace quatray::bench
