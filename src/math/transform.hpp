#pragma once
// Affine transforms built from translation, rotation and scale (TRS), the way scene
// nodes and skeletal bones keep them. Matrices are named by the frames they map,
// e.g. parent_from_child, and act on column vectors.

#include "math/rotation.hpp"

namespace quatray {

/// M = T · R · S: scale first, then rotate, then translate.
struct Trs {
  Vec3 translation{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  Vec3 scale{1.0};
};

/// The 4x4 matrix T · R · S of a TRS (parent_from_child for a node).
Mat4 matrix_from_trs(const Trs& trs);

/// A 3x3 linear map split as L = R · U: R a rotation, U upper triangular (scale and
/// skew), by Gram-Schmidt on L's columns. A reflection (det L < 0) goes into U's
/// last diagonal entry, so R stays proper. L must be invertible.
struct RotationScaleSplit {
  Quat rotation;
  Mat3 upper;  ///< GLM layout: upper[col][row], zero below the diagonal
};
RotationScaleSplit split_rotation_scale(const Mat3& linear);

/// The image of a point (w = 1) under an affine matrix.
inline Vec3 transform_point(const Mat4& m, const Vec3& p) {
  return Vec3(m * glm::dvec4(p, 1.0));
}
/// The image of a direction (w = 0) under an affine matrix.
inline Vec3 transform_vector(const Mat4& m, const Vec3& v) {
  return Vec3(m * glm::dvec4(v, 0.0));
}

}  // namespace quatray
