// SPDX-License-Identifier: Apache-2.0
// Plane sections of the scene, the thesis's 2D cross-sections (Figs 3.3a, 3.7, 3.10-3.21):
// a plane with in-plane axes, and where it cuts a primitive's area of influence.
#pragma once

#include <Eigen/Geometry>  // cross products
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/primitive.h"

namespace clay {

/// A plane with orthonormal in-plane axes: the point origin + a u + b v has plane
/// coordinates (a, b) (world units). Pictures show u to the right and v up.
struct SlicePlane {
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX();
  Vec3 v = Vec3::UnitY();

  Vec3 normal() const { return u.cross(v); }
  /// The world point at plane coordinates (a, b).
  Vec3 point(double a, double b) const { return origin + a * u + b * v; }
  /// The plane coordinates of the projection of p.
  Eigen::Vector2d coordinates(const Vec3& p) const {
    return {(p - origin).dot(u), (p - origin).dot(v)};
  }
  /// Signed distance of p from the plane, along normal() (world units).
  double signedDistance(const Vec3& p) const { return (p - origin).dot(normal()); }
};

/// The plane `axis` = `at` (axis 0, 1, 2 for x, y, z) with plane coordinates equal to world
/// coordinates: x-planes show (z, y), y-planes (x, z), z-planes (x, y), so axes can be
/// labelled with world values. Precondition: axis in [0, 2].
SlicePlane axisPlane(int axis, double at);

/// The plane through `point` with `normal` (need not be unit); u is the world axis most
/// perpendicular to the normal made orthogonal to it, v = normal x u. Origin at `point`.
/// Throws ModelError for a zero or non-finite normal or a non-finite point.
SlicePlane planeThrough(const Vec3& point, const Vec3& normal);

/// Parses "x", "y" or "z" (any case) into 0, 1, 2; nullopt otherwise.
std::optional<int> axisFromName(const std::string& name);

/// Where `plane` cuts the area of influence of `p` (points closer than R to the generator):
/// a convex region whose boundary is returned as `samples` points in plane coordinates,
/// counter-clockwise; empty when the plane misses the area. Each boundary point is exact to
/// 1e-12 R (bisection along rays from an interior point, which works because the region is
/// convex). Precondition: samples >= 3.
std::vector<Eigen::Vector2d> influenceSection(const Primitive& p, const SlicePlane& plane,
                                              int samples = 96);

}  // namespace clay
