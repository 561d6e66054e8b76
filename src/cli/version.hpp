#pragma once
// `quatray --version`: what a bug report needs to carry.

#include <string>

namespace quatray {

/// The version, the git commit built from, and the versions of the libraries quatray runs
/// on as they report themselves at run time, one item a line.
std::string version_report();

}  // namespace quatray
