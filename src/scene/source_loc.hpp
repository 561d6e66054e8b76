#pragma once

namespace quatray {

/// A position in a source file: 1-based line and column (0 = unknown).
struct SourceLoc {
  int line = 0;
  int column = 0;
};

}  // namespace quatray
