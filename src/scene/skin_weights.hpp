#pragma once
// The weights a scene skin gives a vertex (spec: Skins): the vertex is projected onto
// the chain of bones between the joints' origins in the bind pose, and its arc-length
// parameter along that chain says which joint it follows and, near an inner joint,
// how it blends between two.
//
// "Projected onto the chain": the nearest point of the polyline p_0 … p_{n−1} (the
// joints' origins), over all its segments; of equally near segments the first wins.
// The parameter s is the arc length from p_0 to that point, extended beyond the ends:
// on bone 0 a point before p_0 has s = t · L_0 < 0 (t the segment parameter, < 0),
// and on the last bone a point beyond p_{n−1} has s > the chain's length.
//
// Depends on math/ only; plain functions of positions.

#include <array>
#include <vector>

#include "math/transform.hpp"

namespace quatray {

/// At most two joints influence a vertex of a scene skin.
struct ChainWeights {
  std::array<int, 2> joint{0, 0};  ///< indices into the chain (not scene nodes)
  std::array<double, 2> weight{1.0, 0.0};
  int count = 1;
};

/// The arc-length parameter s of `p` on the chain through `origins` (see above);
/// 0 for a chain of one joint.
double chain_parameter(const std::vector<Vec3>& origins, const Vec3& p);

/// The weights of `p`, at its arc-length parameter s = chain_parameter(origins, p): on bone k (s_k
/// ≤ s ≤ s_{k+1}) joint k, before the first joint (s < 0) joint 0, past the last (s > s_{n−1})
/// joint n−1; within ± blend · L / 2 of an inner joint j (L the shorter of bones j−1 and j) the
/// weight goes linearly from joint j−1 (1 at s_j − h) to joint j (1 at s_j + h).
/// `origins` must have no two consecutive points equal.
ChainWeights chain_weights(const std::vector<Vec3>& origins, double blend, const Vec3& p);

}  // namespace quatray
