#pragma once
// JSON's two scalar forms, for the commands that print JSON (explain --json).

#include <string>
#include <string_view>

namespace quatray {

/// `text` as a JSON string literal, quotes included: " and \ escaped, \n, \t, \r, \b and
/// \f by name and the other control characters as \u00XX; UTF-8 passes through (a byte
/// that is not part of well-formed UTF-8 becomes U+FFFD, so the result is always JSON).
std::string json_string(std::string_view text);

/// `x` with 17 significant digits (%.17g: parsed back, the same double), 0 for −0.
/// Throws std::runtime_error for a value that is not finite (JSON has no NaN or infinity).
std::string json_number(double x);

}  // namespace quatray
