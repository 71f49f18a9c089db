// SPDX-License-Identifier: Apache-2.0
#include "core/math.h"

#include <cmath>

namespace clay {

double radians(double degrees) {
  return degrees * (M_PI / 180.0);
}

Mat4 rotationX(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  Mat4 m = Mat4::Identity();
  m(1, 1) = c;
  m(1, 2) = s;
  m(2, 1) = -s;
  m(2, 2) = c;
  return m;
}

Mat4 rotationY(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  Mat4 m = Mat4::Identity();
  m(0, 0) = c;
  m(0, 2) = -s;
  m(2, 0) = s;
  m(2, 2) = c;
  return m;
}

Mat4 rotationZ(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  Mat4 m = Mat4::Identity();
  m(0, 0) = c;
  m(0, 1) = s;
  m(1, 0) = -s;
  m(1, 1) = c;
  return m;
}

Mat4 rotationMatrix(const Vec3& a) {
  return rotationX(a.x()) * rotationY(a.y()) * rotationZ(a.z());
}

Mat4 translationMatrix(const Vec3& t) {
  Mat4 m = Mat4::Identity();
  m(3, 0) = t.x();
  m(3, 1) = t.y();
  m(3, 2) = t.z();
  return m;
}

}  // namespace clay
