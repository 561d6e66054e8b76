#pragma once
#include <string>
#include <vector>

namespace quatray::bench {

/// Prints, for each scene file, the time to evaluate it at one moment (bench --moment).
int run_moments(const std::vector<std::string>& scenes);

}  // namespace quatray::bench
