#pragma once
// quatray_bench --labels SCENE...: how long filling in every label's values takes.

#include <string>
#include <vector>

namespace quatray::bench {

/// For each scene: its labels' texts at output.time (best of many rounds), then the same
/// with a label asking every node query of its first node added. Prints a table.
int run_labels(const std::vector<std::string>& scenes);

}  // namespace quatray::bench
