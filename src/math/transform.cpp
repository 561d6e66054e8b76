#include "math/transform.hpp"

namespace quatray {

Mat4 matrix_from_trs(const Trs& trs) {
  const Mat3 rs = rotation_matrix(trs.rotation) * Mat3(glm::dvec3(trs.scale.x, 0, 0),
                                                       glm::dvec3(0, trs.scale.y, 0),
                                                       glm::dvec3(0, 0, trs.scale.z));
  Mat4 m(rs);
  m[3] = glm::dvec4(trs.translation, 1.0);
  return m;
}

RotationScaleSplit split_rotation_scale(const Mat3& l) {
  // Columns of R: Gram-Schmidt on the columns of L; U = Rᵀ L is then upper triangular.
  Vec3 r0 = glm::normalize(l[0]);
  Vec3 r1 = glm::normalize(l[1] - glm::dot(l[1], r0) * r0);
  Vec3 r2 = glm::cross(r0, r1);
  Mat3 r(r0, r1, r2);
  Mat3 u = glm::transpose(r) * l;
  for (int c = 0; c < 3; ++c)
    for (int row = c + 1; row < 3; ++row) u[c][row] = 0.0;  // exact zeros below the diagonal
  return {quat_from_rotation_matrix(r), u};
}

}  // namespace quatray
