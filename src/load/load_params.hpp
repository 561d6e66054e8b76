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
  /// animation.fps as written (a number, $NAME or "=EXPR"), and where: worked out by
  /// written_fps once the parameters are known.
  std::optional<std::string> fps_text;
  SourceLoc fps_loc;
  std::vector<IncludeRef> includes;
};

/// Reads the top level's `params`, `include` and `animation.fps` from `text`, skipping
/// the rest;
/// problems with params go to diag (a syntax error is left to the main pass).
Preamble read_preamble(const std::string& text, Diagnostics& diag);

/// The fps that expressions read while the file loads (`fps` in them): animation.fps as
/// written, with `params` (those of --set applied); nothing when it is not written or not
/// a positive number (the main pass reports that). An expression of it may not use fps
/// itself: an error in `diag`.
std::optional<double> written_fps(const Preamble& preamble, const std::vector<Param>& params,
                                  Diagnostics& diag);

/// Applies --set NAME=VALUE options in order. Throws UsageError naming the option for an
/// unknown name (suggesting the closest), a value of another kind, or one out of range.
void apply_sets(std::vector<Param>& params, const std::vector<std::string>& sets);

/// `later`'s parameters replace `params`' of the same name, the others join them.
void merge_params(std::vector<Param>& params, const std::vector<Param>& later);

}  // namespace quatray::loading
