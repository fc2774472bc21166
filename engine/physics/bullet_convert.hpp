// Eigen <-> Bullet conversions. Bullet's world is used as the NED frame directly (gravity is off, so
// any right-handed frame works), hence these are plain copies with no axis changes.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "model/types.hpp"

namespace divesim::physics {

inline btVector3 bt_vector(const model::Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}

inline model::Vec3 eigen_vector(const btVector3& v) {
  return model::Vec3(v.x(), v.y(), v.z());
}

inline btMatrix3x3 bt_matrix(const model::Mat3& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

inline model::Mat3 eigen_matrix(const btMatrix3x3& m) {
  model::Mat3 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m[i][j];
  }
  return out;
}

}  // namespace divesim::physics
