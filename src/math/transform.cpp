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

}  // namespace quatray
