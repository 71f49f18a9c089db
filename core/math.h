// SPDX-License-Identifier: Apache-2.0
// Linear algebra conventions of the thesis (3.2.3): points are row vectors in homogeneous
// coordinates, transformed as [x y z 1] * M, so matrices compose left to right in the
// order they apply. Eigen holds the numbers.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace clay {

using Vec3 = Eigen::Vector3d;
using Mat4 = Eigen::Matrix4d;

/// Degrees to radians.
double radians(double degrees);

/// M_Rx, M_Ry, M_Rz exactly as printed in thesis 3.2.3 (row-vector convention);
/// angles in degrees.
Mat4 rotationX(double degrees);
Mat4 rotationY(double degrees);
Mat4 rotationZ(double degrees);

/// M_R = M_Rx * M_Ry * M_Rz for a rotation vector (ax, ay, az) in degrees.
Mat4 rotationMatrix(const Vec3& anglesDegrees);

/// The translation matrix with `t` in its bottom row.
Mat4 translationMatrix(const Vec3& t);

/// [p 1] * m, for an affine m (last column 0 0 0 1).
inline Vec3 transformPoint(const Vec3& p, const Mat4& m) {
  return Vec3(p.x() * m(0, 0) + p.y() * m(1, 0) + p.z() * m(2, 0) + m(3, 0),
              p.x() * m(0, 1) + p.y() * m(1, 1) + p.z() * m(2, 1) + m(3, 1),
              p.x() * m(0, 2) + p.y() * m(1, 2) + p.z() * m(2, 2) + m(3, 2));
}

/// True if every coordinate is finite.
inline bool isFinite(const Vec3& v) {
  return v.allFinite();
}

/// A floor: the plane n . p = offset (world), above it the side n points to. The
/// animation keeps primitives above it (anim/coherence.h), `clay render --floor` draws it.
struct FloorPlane {
  Vec3 normal = Vec3::UnitY();  ///< Unit length.
  double offset = 0.0;
};

/// An axis-aligned box; empty when min > max on some axis.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  bool overlaps(const Aabb& b) const {
    return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
  }
};

}  // namespace clay
