#pragma once
// A label's text at a moment: its template (scene/label_template.hpp) with every value
// filled in, from the scene posed at that moment and the expression slots at it. What
// the overlay draws and `explain` prints. Depends on the scene and its pose only.
//
// Numbers are fixed notation with the piece's decimals and an ASCII '-'; a value that
// rounds to zero prints without a sign (0.000, never -0.000, which is only noise on a
// slide). Vectors print as [a, b, c]; matrix() as three rows [a, b, c] on three lines,
// every number padded to the same width so that the columns line up in a monospace font.
// q, axis and angle are what explain prints (scene/node_report.hpp), sign included.

#include <string>
#include <vector>

#include "scene/pose.hpp"

namespace quatray {

/// What to do with a value that is not finite ("{1/t}" at t = 0).
enum class NonFinite {
  Throw,  ///< throw NonFiniteValue
  Write,  ///< write "nan" or "inf" (checking the markup, not drawing)
};

/// A value of a label that is not finite at the moment asked for.
struct NonFiniteValue {
  const LabelPiece* piece;
};

/// `t` with every value filled in: `posed` is the scene posed at the moment, `slots` the
/// expression slots at it (scene/parameters.hpp, expression_slots).
std::string resolve(const LabelTemplate& t, const Scene& scene, const std::vector<PosedNode>& posed,
                    const std::vector<double>& slots, NonFinite non_finite = NonFinite::Throw);

/// Every label's text at `time` seconds, `posed` being the scene posed then and `fps` the
/// frames per second `frame` counts. A text without braces comes back as written. Throws
/// SceneError, at the label's text, for a value that is not finite then.
std::vector<std::string> label_texts(const Scene& scene, const std::vector<PosedNode>& posed,
                                     double time, double fps);

/// `x` with `decimals` decimals, fixed notation, without the sign of a negative zero.
std::string fixed(double x, int decimals);

}  // namespace quatray
