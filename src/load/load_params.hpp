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

/// A file named by `include`, as written.
struct IncludeRef {
  std::string path;
  SourceLoc loc;
};

struct Preamble {
  std::vector<Param> params;
  std::optional<double> fps;  ///< animation.fps, when written
  std::vector<IncludeRef> includes;
};

/// Reads the top level's `params`, `include` and `animation.fps` from `text`, skipping
/// the rest;
/// problems with params go to diag (a syntax error is left to the main pass).
Preamble read_preamble(const std::string& text, Diagnostics& diag);

/// Applies --set NAME=VALUE options in order. Throws UsageError naming the option for an
/// unknown name (suggesting the closest), a value of another kind, or one out of range.
void apply_sets(std::vector<Param>& params, const std::vector<std::string>& sets);

/// `later`'s parameters replace `params`' of the same name, the others join them.
void merge_params(std::vector<Param>& params, const std::vector<Param>& later);

}  // namespace quatray::loading
