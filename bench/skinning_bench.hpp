#pragma once

namespace quatray::bench {

/// Prints ms per frame for skinning `vertices` vertices with 4 influences each, linear
/// blend and dual quaternion, on the machine's cores (bench --skinning N).
int run_skinning(long vertices);

}  // namespace quatray::bench
