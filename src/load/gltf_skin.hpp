#pragma once
// glTF skins (glTF 2.0, "Skins" and "Skinned Mesh Attributes"): a skinned primitive's
// joints and weights per vertex (JOINTS_n / WEIGHTS_n, four influences per set, as many
// sets as the primitive has), and a skin's inverse bind matrices, read through the
// checked accessors of gltf_document.hpp.
//
// Weights are normalised as the spec says a client may: each vertex's divided by their
// sum (floats should sum to 1; normalized integers must sum to 255 or 65535). A vertex
// whose stored weights do not is counted, so that the importer can warn once.
//
// Used by the importer (checks, warnings) and by the geometry stage (the data).

#include <cstdint>
#include <vector>

#include "load/gltf_document.hpp"

namespace quatray::gltf {

/// |sum − 1| beyond this, for float weights, counts a vertex as unnormalised (a float
/// rounds each of four weights by 6e-8: exporters that normalise are far within it).
constexpr double kWeightSumTolerance = 1e-3;

struct Influences {
  int count = 0;                      ///< per vertex: 4 per JOINTS_n/WEIGHTS_n set; 0: none
  std::vector<std::uint16_t> joints;  ///< count per vertex: indices into the skin's joints
  std::vector<float> weights;         ///< count per vertex, each vertex's summing to 1
  std::size_t unnormalised = 0;       ///< vertices whose stored weights did not sum to 1
  std::size_t first_unnormalised = 0;
  double first_sum = 0;  ///< that vertex's sum (as fractions of 1)
};

/// meshes[mesh].primitives[prim]'s influences (count 0 when it has no JOINTS_0). Fails,
/// naming the primitive, the attribute and the vertex, on a JOINTS_n without its
/// WEIGHTS_n (or the other way), a count that is not POSITION's, a joint index not
/// below `joint_count`, a negative or non-finite weight, or a vertex whose weights are
/// all zero (it would follow no joint).
Influences read_influences(const Document& doc, int mesh, std::size_t prim,
                           std::size_t joint_count);

/// skins[skin]'s inverse bind matrices, one per joint (identity when the skin has
/// none). Fails on fewer than the skin's joints, a matrix that is not affine or is
/// singular, or a non-finite value.
std::vector<glm::dmat4> inverse_bind_matrices(const Document& doc, int skin);

}  // namespace quatray::gltf
