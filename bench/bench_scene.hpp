#pragma once
// The benchmark's scene: N tori (major 1, minor 0.25, 48 x 24 segments) with uniformly
// random orientations, at random positions in a box of side 3·∛N (spacing 3), on a
// grey floor, lit by a directional and a point light with shadows, checkered in
// object space. 1280x720, 4 samples per pixel.

#include <string>

namespace quatray::bench {

/// The scene as YAML with one `scatter` node (seed 42).
std::string scatter_scene(long count, bool spinning = false, int samples = 4);
/// The same kind of scene written out node by node, as a generator script would.
std::string node_scene(long count);
/// Writes DIR/tori.csv (the scatter's instances), DIR/quatray.yaml (the same scene
/// reading the CSV), DIR/native.pov and DIR/mesh.pov (POV-Ray, native torus and a
/// shared mesh2 of the same tessellation). Returns 0 on success.
int write_instance_files(long count, const std::string& dir);

/// Writes text to a temporary file and returns its path.
std::string temporary_file(const std::string& stem, const std::string& text);

}  // namespace quatray::bench
