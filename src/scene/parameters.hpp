#pragma once
// A scene's parameters (`params:`) and its compiled expressions ("=2*phi", "=sind(90*t)").
// Every expression of a scene is compiled once, when the scene loads, against the same
// names: slot 0 is t (seconds, the moment drawn), 1 frame (t · fps), 2 fps, then the
// scene's number parameters in the order written. Vector parameters only stand in for
// whole values (`axis: $axis`) and are not names of expressions.

#include <optional>
#include <string>
#include <vector>

#include "math/expression.hpp"
#include "scene/source_loc.hpp"

namespace quatray {

struct Param {
  std::string name;
  std::vector<double> value;  ///< one number, or a vector's components
  bool vector = false;        ///< written as a list (even of one number)
  std::optional<double> min, max, step;
  std::string label;  ///< how the explorer names it (UTF-8); empty: the name
  SourceLoc loc;      ///< the name
};

/// One expression of the scene, as written, and where: for messages about its value.
struct SceneExpression {
  expr::Expression program;
  std::string text;  ///< as written, with the leading '='
  std::string key;   ///< what it gives, e.g. nodes[0].translate[0]
  SourceLoc loc;
};

enum ExpressionSlot { kSlotTime = 0, kSlotFrame = 1, kSlotFps = 2, kFirstParamSlot = 3 };

/// The names scene expressions may use, each with its slot (see above).
expr::Names expression_names(const std::vector<Param>& params);

/// The slot values at `time` seconds for these parameters and fps.
std::vector<double> expression_slots(const std::vector<Param>& params, double fps, double time);

}  // namespace quatray
