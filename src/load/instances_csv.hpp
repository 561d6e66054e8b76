#pragma once
// Instances from a CSV file, read a line at a time: header x,y,z,qw,qx,qy,qz with an
// optional ,s (uniform scale). Quaternions are scalar first and normalised.

#include <optional>
#include <string>

#include "scene/diagnostics.hpp"

namespace quatray {

/// Reads the file; problems go to diag as errors in that file (FILE:LINE:COL),
/// sorted at `scene_loc`. Nothing on any error.
std::optional<InstanceSet> read_instances_csv(const std::string& path, SourceLoc scene_loc,
                                              Diagnostics& diag);

}  // namespace quatray
