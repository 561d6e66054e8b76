#pragma once
// What the loader reads before the rest of a scene file: its parameters, and its fps
// (which expressions may use), so that an expression can name a parameter declared
// further down.

#include <optional>
#include <string>
#include <vector>

#include "scene/diagnostics.hpp"
#include "scene/parameters.hpp"

namespace quatray::loading {

struct Preamble {
  std::vector<Param> params;
  std::optional<double> fps;  ///< animation.fps, when written
};

/// Reads the top level's `params` and `animation.fps` from `text`, skipping the rest;
/// problems with params go to diag (a syntax error is left to the main pass).
Preamble read_preamble(const std::string& text, Diagnostics& diag);

/// Applies --set NAME=VALUE options in order. Throws UsageError naming the option for an
/// unknown name (suggesting the closest), a value of another kind, or one out of range.
void apply_sets(std::vector<Param>& params, const std::vector<std::string>& sets);

}  // namespace quatray::loading
